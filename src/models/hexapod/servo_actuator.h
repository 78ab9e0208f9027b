// One joint of the servo-driven hexapod (docs/model.md "Servos", Appendix B built from
// the physics): the thesis's joint actuator, inertialess, sampled once per
// update. At a tick, from the ordered and actual joint angle θ_o, θ and the
// joint rate θ̇:
//   count = (θ_o − θ)·n·p/(2π)  [pulses; n = harmonic × bevel, p = 100/rev]
//   (|count| > 6144: overflow — the count saturates there)
//   V_da = clip(count·10/6144, ±10),  V_fv = clip(3e-3·RPM_motor, ±10)
//   V_s = clip(G_e·V_da − G_v·V_fv + G_i·I_a,prev, ±75), held to the next tick
// and between ticks, at joint rate θ̇ (harmonic output ω_h = bevel·θ̇):
//   I_a = (V_a(V_s) − K_b·ω_h)/R_a  (brush drop eq 4.27)
//   τ_h = K_t·I_a − Fv·ω_h − Fc·sat(ω_h/ω_ε),  τ_joint = bevel·τ_h.
// Without rotor inertia there is no state to stick with, so the Coulomb term
// is linear below ω_ε (friction_smoothing); at rest it is zero, which makes
// the standing equilibrium unique (K_t·I_a carries the whole static torque).
// A free joint carries no load (the leg is massless): K_t·I_a balances the
// friction at its rate, which takes V_s; a rate whose V_s would be beyond
// the clip cannot be had, and the joint turns at its top rate: the rate at
// which K_t·(V_a(±75 V) − K_b·ω_h)/R_a equals the friction.
#pragma once

#include <Eigen/Core>
#include <array>

#include "models/hexapod/servo_params.h"
#include "models/joint_actuator/joint_actuator_params.h"

namespace aquasim::hexapod {

// What changes in one servo during a run.
struct ServoState {
  double count = 0.0;            // [pulses], saturated
  double raw_count = 0.0;        // [pulses], unsaturated
  double source_voltage = 0.0;   // held V_s [V]
  double applied_voltage = 0.0;  // V_a(V_s) [V]
  double saved_current = 0.0;    // I_a at the tick's joint rate [A]
  bool clipped = false;          // |driver sum| > V_max at the tick
};

// The servo of one joint type: parameters and constants; the state apart.
class ServoActuator {
 public:
  ServoActuator(const ServoDriveParams& servo, int joint);

  // The controller's update at a tick; true if the counter is beyond its
  // range (overflow).
  bool Tick(ServoState& s, double ordered, double theta, double rate) const;
  // The three free (unloaded) joints of a leg following their orders at
  // `rates`: the state each loop settles to when it carries no load — the
  // current that overcomes the friction alone, the V_s that gives it at
  // that speed, and the count the driver needs for that V_s. So a foot that
  // touches down keeps driving the way it moved, as a real servo does. (The
  // three brush-drop inverses run as one interleaved Newton.) A joint whose
  // V_s would be beyond the clip turns at its top rate instead (the driver
  // at ±75 V, its count the one for that V_s plus `lag`·pulses per rad, the
  // lag being ordered − actual angle [rad]). Returns the rates the joints
  // turn at.
  static Eigen::Vector3d FollowLeg(const std::array<ServoActuator, 3>& types,
                                   const std::array<ServoState*, 3>& states,
                                   const Eigen::Vector3d& rates, const Eigen::Vector3d& lag);
  // The fastest an unloaded joint turns [rad/s], in the direction of
  // `direction`'s sign: with the driver at ±V_max, the rate at which the
  // motor's torque K_t·I_a equals its friction.
  double TopRate(double direction) const;
  // Joint torque [N·m] at joint rate `rate` [rad/s] with the held V_s.
  double JointTorque(const ServoState& s, double rate) const;
  // ∂(joint torque)/∂(joint rate) [N·m·s/rad] with V_s held: the back-EMF
  // and friction reflected through the bevel gear, −b²(K_t·K_b/R_a + Fv
  // + Fc/ω_ε below ω_ε).
  double TorqueRateSlope(double rate) const;
  // Armature current [A] at joint rate `rate` with the held V_s.
  double Current(const ServoState& s, double rate) const;
  // Developed torque K_t·I_a at the harmonic output [N·m].
  double MotorTorque(const ServoState& s, double rate) const {
    return torque_constant_ * Current(s, rate);
  }
  // Pulses per joint radian.
  double pulses_per_rad() const { return pulses_per_rad_; }

 private:
  // FollowLeg's two halves: the armature voltage that drives the
  // friction's current at `rate`, and the state from the source voltage
  // giving it.
  double FollowingArmatureVoltage(double rate) const;
  void FollowFrom(ServoState& s, double rate, double source) const;
  // A free joint at its top rate in `direction` (the driver clipped), `lag`
  // behind its order [rad].
  void Saturate(ServoState& s, double direction, double lag) const;

  ServoJointParams joint_;
  double pulses_per_rad_, counter_limit_, da_gain_, da_limit_, fv_gain_, fv_limit_;
  double voltage_limit_, smoothing_;
  double torque_constant_, back_emf_, conductance_, coulomb_, viscous_;
  joint_actuator::MotorParams brush_;  // brush-drop parameters for eq 4.27
};

}  // namespace aquasim::hexapod
