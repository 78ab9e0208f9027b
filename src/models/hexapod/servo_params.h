// Parameters of the servo-driven hexapod's joints (docs/model.md "Servos", thesis
// Chapter III and Appendix B's untested listing, built from the physics):
// each of the 18 joints is the thesis's DC-servo joint actuator — pulse
// counter (100 pulses per motor revolution, overflow at ±6144), D/A (10 V at
// 6144 pulses, clipped ±10 V), F/V converter (3 V per 1000 motor RPM,
// clipped ±10 V), driver (G_e on the D/A volts, G_v on the F/V volts, G_i
// on the armature current, clipped ±75 V), brush drop, and a motor given by
// its spec sheet at the harmonic gear's output (RA-20 161:1 at the
// shoulder; RH-25 160:1 with bevel gears 3:1 and 2:1 at the knees).
// Friction from the sheet (`init_motor`): Fc = K_t·I_start,
// Fv = (K_t·I_noload − Fc)/ω_noload, in SI (the listing divided by RPM).
// Listing slips not copied: error = ordered − actual (it fed actual −
// ordered); harmonic speed = bevel × joint speed and joint torque =
// bevel × harmonic torque (it divided the speed).
// The commands the servos follow are not the drive's (servo_joints.h).
#pragma once

#include <optional>
#include <vector>

#include "common/units.h"

namespace aquasim::hexapod {

// A gear-motor unit from its spec sheet, at the harmonic gear's output.
struct ServoMotorParams {
  double torque_constant = 32.0;         // K_t [N·m/A]
  double back_emf_rpm = 3.4;             // K_b [V per output RPM]
  double no_load_current = 0.78;         // [A]
  double no_load_speed_rpm = 25.0;       // [output RPM]
  double starting_current = 0.32;        // [A]
  double armature_resistance = 3.2;      // R_a [Ω]
  double brush_drop_max = 2.0;           // [V]
  double brush_drop_half_voltage = 3.0;  // [V]

  template <class A>
  void Visit(A& a) {
    a.Number("torque_constant", torque_constant,
             {.doc = "K_t at the harmonic gear's output (spec sheet)",
              .unit = "N*m/A",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
    a.Number("back_emf_rpm", back_emf_rpm,
             {.doc = "K_b at the harmonic gear's output, per output RPM (spec sheet)",
              .unit = "V/rpm",
              .min = 0.0,
              .max = 1e6});
    a.Number("no_load_current", no_load_current,
             {.doc = "no-load current (spec sheet)", .unit = "A", .min = 0.0, .max = 1e4});
    a.Number("no_load_speed_rpm", no_load_speed_rpm,
             {.doc = "output speed at which the no-load current is given",
              .unit = "rpm",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
    a.Number("starting_current", starting_current,
             {.doc = "starting current: Coulomb friction Fc = K_t * starting_current",
              .unit = "A",
              .min = 0.0,
              .max = 1e4});
    a.Number("armature_resistance", armature_resistance,
             {.doc = "armature resistance R_a",
              .unit = "ohm",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
    a.Number("brush_drop_max", brush_drop_max,
             {.doc = "brush drop at high voltage (eq 4.27)", .unit = "V", .min = 0.0, .max = 1e3});
    a.Number("brush_drop_half_voltage", brush_drop_half_voltage,
             {.doc = "source voltage at half the brush drop",
              .unit = "V",
              .min = 0.0,
              .max = 1e4,
              .min_exclusive = true});
  }
  // SI values derived from the sheet.
  double BackEmf() const { return back_emf_rpm / units::kRadPerSecPerRpm; }  // [V·s/rad]
  double NoLoadSpeed() const { return no_load_speed_rpm * units::kRadPerSecPerRpm; }
  double CoulombFriction() const { return torque_constant * starting_current; }
  double ViscousFriction() const {
    return (torque_constant * no_load_current - CoulombFriction()) / NoLoadSpeed();
  }
};

// One joint type: gears, motor, driver gains.
struct ServoJointParams {
  double harmonic_ratio = 161.0;  // motor turns per harmonic-output turn
  double bevel_ratio = 1.0;       // harmonic-output turns per joint turn
  ServoMotorParams motor;
  double error_gain = 150.0;      // G_e [V/V of D/A output]
  double velocity_gain = 5.0;     // G_v [V/V of F/V output]
  double current_gain = 0.5;      // G_i [V/A]
  double min_angle_deg = -180.0;  // trajectory limits
  double max_angle_deg = 180.0;

  template <class A>
  void Visit(A& a) {
    a.Number("harmonic_ratio", harmonic_ratio,
             {.doc = "harmonic gear ratio (motor turns per harmonic output turn)",
              .min = 1.0,
              .max = 1e5});
    a.Number("bevel_ratio", bevel_ratio,
             {.doc = "bevel gear ratio after the harmonic gear (1: none)", .min = 1.0, .max = 1e3});
    a.Section("motor", motor, {.doc = "gear-motor unit, spec sheet values at the harmonic output"});
    a.Number("error_gain", error_gain,
             {.doc = "driver gain G_e on the D/A converter's volts", .min = 0.0, .max = 1e6});
    a.Number("velocity_gain", velocity_gain,
             {.doc = "driver gain G_v on the F/V converter's volts", .min = 0.0, .max = 1e4});
    a.Number(
        "current_gain", current_gain,
        {.doc = "driver gain G_i on the armature current", .unit = "V/A", .min = 0.0, .max = 1e4});
  }
  double TotalRatio() const { return harmonic_ratio * bevel_ratio; }
};

// Where a rotor inertia is given: at the motor shaft, at the harmonic
// gear's output, or at the joint (after the bevel gear). It is reflected to
// the joint by the square of the ratios in between.
enum class InertiaAt { kMotor, kHarmonic, kJoint };

// The rotors' inertia of the three joint types (the rotor with the gears'
// own), given at `at`, times `scale` (rotor_inertia.h). No spec sheet of
// the Aquarobot gives it; the defaults are the NPS Aquarobot model's in the
// DynaMechs simulator (McMillan 1997, nps_aquarobot_motors.dm): 5.3 kg·m²
// at the RA-20's output and 16.5 at the RH-25's, which at the joints are
// 5.3, 148.5 (bevel 3:1) and 66 (bevel 2:1) kg·m².
struct RotorInertiaParams {
  double shoulder = 5.3;  // [kg·m²] at `at`
  double knee1 = 16.5;
  double knee2 = 16.5;
  InertiaAt at = InertiaAt::kHarmonic;
  double scale = 1.0;

  template <class A>
  void Visit(A& a) {
    const auto inertia = [&](const char* name, double& value, const char* doc) {
      a.Number(name, value,
               {.doc = doc, .unit = "kg*m^2", .min = 0.0, .max = 1e6, .min_exclusive = true});
    };
    inertia("shoulder", shoulder, "joint 1's rotor inertia at `at` (NPS model: 5.3 at the RA-20)");
    inertia("knee1", knee1, "joint 2's rotor inertia at `at` (NPS model: 16.5 at the RH-25)");
    inertia("knee2", knee2, "joint 3's rotor inertia at `at` (NPS model: 16.5 at the RH-25)");
    a.Choice("at", at,
             {{InertiaAt::kMotor, "motor"},
              {InertiaAt::kHarmonic, "harmonic"},
              {InertiaAt::kJoint, "joint"}},
             {.doc = "where the inertias are given: at the motor shaft (reflected to the "
                     "joint by (harmonic_ratio*bevel_ratio)^2), at the harmonic gear's output "
                     "(by bevel_ratio^2), or at the joint"});
    a.Number("scale", scale,
             {.doc = "factor on all three inertias (a study's one key for the inertia)",
              .min = 0.0,
              .max = 1e3,
              .min_exclusive = true});
  }
  // Joint type j's inertia reflected to the joint [kg·m²], with the scale.
  double AtJoint(int j, const ServoJointParams& joint) const;
};

// The servo drive's own parameters: the three joint types, the converters,
// the driver's clip and period, the rotors (the commands the legs follow are
// the commander's: servo_joints.h adds them under the same `joints` keys).
struct ServoDriveParams {
  // Limits: the shoulders within +-60 deg (the legs are 60 deg apart), the
  // knees within their physical fold.
  ServoJointParams shoulder{161.0, 1.0, {}, 150.0, 5.0, 0.5, -60.0, 60.0};
  ServoJointParams knee1{160.0, 3.0,  {33.0, 3.5, 0.89, 25.0, 0.48, 1.1, 2.0, 3.0}, 150.0, 5.0, 0.5,
                         -90.0, 120.0};
  ServoJointParams knee2{
      160.0, 2.0, {33.0, 3.5, 0.89, 25.0, 0.48, 1.1, 2.0, 3.0}, 150.0, 5.0, 0.5, -170.0, -10.0};
  double pulses_per_rev = 100.0;     // per motor revolution
  double counter_limit = 6144.0;     // overflow beyond ±this [pulses]
  double da_full_scale = 10.0;       // D/A volts at the counter limit (and its clip) [V]
  double fv_volts_per_krpm = 3.0;    // F/V gain [V per 1000 motor RPM]
  double fv_limit = 10.0;            // F/V clip [V]
  double voltage_limit = 75.0;       // driver clip [V]
  double control_period = 0.001;     // the drivers' sampling period [s]
  double friction_smoothing = 0.05;  // Coulomb friction regularised below this [rad/s]
  bool overflow_fails = false;
  std::optional<RotorInertiaParams> rotor_inertia;  // none: inertialess

  template <class A>
  void Visit(A& a) {
    a.Section("shoulder", shoulder, {.doc = "joint 1: RA-20 harmonic 161:1"});
    a.Section("knee1", knee1, {.doc = "joint 2: RH-25 harmonic 160:1 and bevel 3:1"});
    a.Section("knee2", knee2, {.doc = "joint 3: RH-25 harmonic 160:1 and bevel 2:1"});
    a.Number("pulses_per_rev", pulses_per_rev,
             {.doc = "pulse counter pulses per motor revolution", .min = 1.0, .max = 1e6});
    a.Number("counter_limit", counter_limit,
             {.doc = "pulse counter range: beyond +-counter_limit it overflows (an event; a "
                     "failure with overflow_fails)",
              .min = 1.0,
              .max = 1e9});
    a.Number("da_full_scale", da_full_scale,
             {.doc = "D/A output at the counter limit, and its clip",
              .unit = "V",
              .min = 0.0,
              .max = 1e3,
              .min_exclusive = true});
    a.Number("fv_volts_per_krpm", fv_volts_per_krpm,
             {.doc = "F/V converter gain per 1000 motor RPM", .unit = "V", .min = 0.0, .max = 1e3});
    a.Number(
        "fv_limit", fv_limit,
        {.doc = "F/V converter clip", .unit = "V", .min = 0.0, .max = 1e3, .min_exclusive = true});
    a.Number("voltage_limit", voltage_limit,
             {.doc = "driver clip +-voltage_limit",
              .unit = "V",
              .min = 0.0,
              .max = 1e5,
              .min_exclusive = true});
    a.Number("control_period", control_period,
             {.doc = "sampling period of the 18 drivers (the bench model's T_c); a whole "
                     "multiple of model.update_period, at which the legs' forces are updated",
              .unit = "s",
              .min = 1e-7,
              .max = 1.0});
    a.Number("friction_smoothing", friction_smoothing,
             {.doc = "harmonic-output speed below which the Coulomb friction is linear in the "
                     "speed (an inertialess rotor has no state to stick with)",
              .unit = "rad/s",
              .min = 0.0,
              .max = 1e3,
              .min_exclusive = true});
    a.Boolean("overflow_fails", overflow_fails,
              {.doc = "a pulse counter overflow ends the run as failed (otherwise it is "
                      "recorded as an event and the count saturates)"});
    a.OptionalSection("rotor_inertia", rotor_inertia,
                      {.doc = "the rotors' inertia reflected through the gears (Chapter VII.B's "
                              "added mass; docs/model.md, Rotor inertia): a pinned leg's rotors "
                              "add to the body's mass matrix, a free leg's joints turn as their "
                              "motors drive them, a touchdown is a plastic impact (default: "
                              "none, the inertialess servos; {} for the NPS model's values)"});
  }
  const ServoJointParams& Joint(int j) const {
    return j == 0 ? shoulder : (j == 1 ? knee1 : knee2);
  }
  // Joint type j's rotor inertia reflected to the joint [kg·m²] (with
  // rotor_inertia given).
  double JointRotorInertia(int j) const { return rotor_inertia->AtJoint(j, Joint(j)); }
};

inline double RotorInertiaParams::AtJoint(int j, const ServoJointParams& joint) const {
  const double given = scale * (j == 0 ? shoulder : (j == 1 ? knee1 : knee2));
  switch (at) {
    case InertiaAt::kMotor:
      return given * joint.TotalRatio() * joint.TotalRatio();
    case InertiaAt::kHarmonic:
      return given * joint.bevel_ratio * joint.bevel_ratio;
    case InertiaAt::kJoint:
      break;
  }
  return given;
}

}  // namespace aquasim::hexapod
