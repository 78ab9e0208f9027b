// Parameters of the thesis joint actuator (Chapter IV, Appendix A
// `joint.instance.cl`; docs/model.md "Joint actuator"). Immutable once validated; shared
// read-only by every run of a sweep.
//
// Defaults are the bench instance used for Figures 6.1–6.5:
//   motor   J_m 0.0005 kg·m², Fc_m 0.0075 N·m, Fv_m 4e-5 N·m·s/rad,
//           K_t 0.005 N·m/A, K_b 0.255 V·s/rad, R_a 1 Ω,
//           brush drop 2 V max, 3 V source voltage at half drop (eq 4.27)
//   gear    n = 200
//   load    J_L 5 kg·m², Fc_L 0.1 N·m, Fv_L 0.02 N·m·s/rad
//   driver  G_e 150 V/rad, G_v 5, G_i 0.5 V/A, clip ±75 V,
//           F/V converter 0.003 V per motor RPM (= 0.0286479 V·s/rad)
//   control period T_c 1 ms (the thesis took dt from the
//           wall clock; a fixed period makes runs reproducible)
// K_t ≠ K_b is the thesis's choice (physically, in SI, K_t = K_b); both are
// kept as parameters, so with the defaults electrical power K_b·ω·I_a and
// mechanical power K_t·I_a·ω differ (see tests/unit/joint_actuator_test.cc).
#pragma once

#include <string>

#include "common/units.h"

namespace aquasim::joint_actuator {

// How the load's viscous friction is reflected to the motor shaft
// (docs/model.md, "Mechanics"): physics says Fv_L/n²; the Lisp listing's
// `motor-load-viscous-friction-constant` uses Fv_L/n.
enum class ViscousReflection { kPhysical, kListing };

struct MotorParams {
  double inertia = 0.0005;               // J_m [kg·m²]
  double coulomb_friction = 0.0075;      // Fc_m [N·m]
  double viscous_friction = 0.00004;     // Fv_m [N·m·s/rad]
  double torque_constant = 0.005;        // K_t [N·m/A]
  double back_emf_constant = 0.255;      // K_b [V·s/rad]
  double armature_resistance = 1.0;      // R_a [Ω]
  double brush_drop_max = 2.0;           // V_bd,max [V]
  double brush_drop_half_voltage = 3.0;  // V_bd,half [V]

  template <class A>
  void Visit(A& a) {
    a.Number("inertia", inertia,
             {.doc = "rotor inertia J_m",
              .unit = "kg*m^2",
              .min = 0.0,
              .max = 1e3,
              .min_exclusive = true});
    a.Number(
        "coulomb_friction", coulomb_friction,
        {.doc = "Coulomb (constant) friction torque Fc_m", .unit = "N*m", .min = 0.0, .max = 1e4});
    a.Number(
        "viscous_friction", viscous_friction,
        {.doc = "viscous friction coefficient Fv_m", .unit = "N*m*s/rad", .min = 0.0, .max = 1e4});
    a.Number("torque_constant", torque_constant,
             {.doc = "torque constant K_t (eq 4.4)",
              .unit = "N*m/A",
              .min = 0.0,
              .max = 1e4,
              .min_exclusive = true});
    a.Number("back_emf_constant", back_emf_constant,
             {.doc = "back-EMF constant K_b (eq 4.5)", .unit = "V*s/rad", .min = 0.0, .max = 1e4});
    a.Number("armature_resistance", armature_resistance,
             {.doc = "armature resistance R_a (eq 4.6)",
              .unit = "ohm",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
    a.Number("brush_drop_max", brush_drop_max,
             {.doc = "brush drop approached at high source voltage, "
                     "V_bd,max (eq 4.27)",
              .unit = "V",
              .min = 0.0,
              .max = 1e3});
    a.Number("brush_drop_half_voltage", brush_drop_half_voltage,
             {.doc = "source voltage at which the brush drop is half of its "
                     "maximum, V_bd,half (eq 4.27)",
              .unit = "V",
              .min = 0.0,
              .max = 1e4,
              .min_exclusive = true});
  }
};

struct GearParams {
  double ratio = 200.0;  // n, motor turns per output turn
  ViscousReflection viscous_reflection = ViscousReflection::kPhysical;

  template <class A>
  void Visit(A& a) {
    a.Number("ratio", ratio,
             {.doc = "reduction ratio n = motor angle / joint angle "
                     "(eqs 4.15-4.18)",
              .min = 1.0,
              .max = 1e5});
    a.Choice("viscous_reflection", viscous_reflection,
             {{ViscousReflection::kPhysical, "physical"}, {ViscousReflection::kListing, "listing"}},
             {.doc = "reflection of the load's viscous friction to the motor: "
                     "physical = Fv_L/n^2; listing = Fv_L/n, as the thesis's "
                     "Lisp code did for Chapter VI"});
  }
};

struct LoadParams {
  double inertia = 5.0;            // J_L [kg·m²]
  double coulomb_friction = 0.1;   // Fc_L [N·m]
  double viscous_friction = 0.02;  // Fv_L [N·m·s/rad]

  template <class A>
  void Visit(A& a) {
    a.Number(
        "inertia", inertia,
        {.doc = "load inertia J_L at the joint shaft", .unit = "kg*m^2", .min = 0.0, .max = 1e6});
    a.Number("coulomb_friction", coulomb_friction,
             {.doc = "load Coulomb friction Fc_L at the joint shaft",
              .unit = "N*m",
              .min = 0.0,
              .max = 1e6});
    a.Number("viscous_friction", viscous_friction,
             {.doc = "load viscous friction Fv_L at the joint shaft",
              .unit = "N*m*s/rad",
              .min = 0.0,
              .max = 1e6});
  }
};

struct DriverParams {
  double error_gain = 150.0;    // G_e [V/rad of joint position error]
  double velocity_gain = 5.0;   // G_v, on the F/V converter's voltage [1]
  double current_gain = 0.5;    // G_i [V/A], regenerative current feedback
  double voltage_limit = 75.0;  // V_max, output clip ±V_max [V]
  // F/V converter, 0.003 V per motor RPM, in SI [V·s/rad].
  double fv_gain = 0.003 / units::kRadPerSecPerRpm;

  template <class A>
  void Visit(A& a) {
    a.Number("error_gain", error_gain,
             {.doc = "gain G_e on the pulse counter's position error "
                     "(eq 3.4)",
              .unit = "V/rad",
              .min = 0.0,
              .max = 1e6});
    a.Number("velocity_gain", velocity_gain,
             {.doc = "gain G_v on the F/V converter's speed voltage "
                     "(degenerative feedback)",
              .min = 0.0,
              .max = 1e4});
    a.Number("current_gain", current_gain,
             {.doc = "gain G_i on the armature current (regenerative "
                     "feedback)",
              .unit = "V/A",
              .min = 0.0,
              .max = 1e4});
    a.Number("voltage_limit", voltage_limit,
             {.doc = "driver output clip: V_s is limited to +-voltage_limit",
              .unit = "V",
              .min = 0.0,
              .max = 1e5,
              .min_exclusive = true});
    a.Number("fv_gain", fv_gain,
             {.doc = "F/V converter gain k_fv (thesis: 0.003 V per motor "
                     "RPM)",
              .unit = "V*s/rad",
              .min = 0.0,
              .max = 1e3});
  }
};

// The controller forms of docs/model.md "Joint actuator": the thesis's sampled driver, or an
// analog one (current loop solved exactly, orders entered as a ramp).
enum class ControllerForm { kSampled, kContinuous };

struct JointActuatorParams {
  MotorParams motor;
  GearParams gear;
  LoadParams load;
  DriverParams driver;
  ControllerForm controller = ControllerForm::kSampled;
  double control_period = 0.001;  // T_c [s]

  template <class A>
  void Visit(A& a) {
    a.Section("motor", motor, {.doc = "DC servo motor (eqs 4.4-4.14)"});
    a.Section("gear", gear, {.doc = "reduction gear (eqs 4.15-4.25)"});
    a.Section("load", load, {.doc = "load on the joint (output) shaft"});
    a.Section("driver", driver,
              {.doc = "motor driver: error, velocity and current feedback "
                      "summed and clipped (eq 3.4)"});
    a.Choice("controller", controller,
             {{ControllerForm::kSampled, "sampled"}, {ControllerForm::kContinuous, "continuous"}},
             {.doc = "sampled: the thesis's driver, updated once per control period from the "
                     "current of the previous update; continuous: an analog driver, its current "
                     "loop solved exactly (requires current_gain < armature_resistance), orders "
                     "entered as a ramp, move completion an event"});
    a.Number("control_period", control_period,
             {.doc = "period T_c of the sampled controller: pulse counter "
                     "entry, completion checks and driver voltage are "
                     "updated once per period (continuous controller: the "
                     "period of metrics, time-outs and the sample grid only)",
              .unit = "s",
              .min = 1e-7,
              .max = 1.0});
  }

  // Rejects parameter combinations no single range can catch; throws
  // InvalidParameter with the key path relative to this struct.
  void Validate() const;
};

// The load reflected to the motor shaft (eqs 4.22-4.24).
struct ReflectedLoad {
  double inertia;           // J = J_m + J_L/n² [kg·m²]
  double coulomb_friction;  // Fc = Fc_m + Fc_L/n [N·m]
  double viscous_friction;  // Fv = Fv_m + Fv_L/n² (or /n, listing) [N·m·s/rad]
};

ReflectedLoad ReflectToMotor(const MotorParams& motor, const GearParams& gear,
                             const LoadParams& load);

}  // namespace aquasim::joint_actuator
