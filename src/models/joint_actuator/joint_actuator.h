// The thesis's joint actuator (Chapter IV, Appendix A; MODEL.md §1):
// pulse counter → driver (clip) → brush drop → DC motor → reduction gear →
// load, with Coulomb/viscous friction and stick/slip, as a hybrid model.
//
// State (motor shaft; the load is rigid behind the gear, θ_L = θ_m/n):
//   x0 = θ_m motor position [rad], x1 = ω_m motor speed [rad/s].
// Dynamics between controller ticks, V_s held (eqs 4.6, 4.7, 4.12, 4.24,
// 4.27):
//   V_a = V_s − sgn(V_s)·V_bd,max·(1 − 0.5^(|V_s|/V_bd,half))
//   I_a = (V_a − K_b·ω_m)/R_a,  τ = K_t·I_a
//   ω̇_m = (τ − loss(ω_m, τ))/J,  θ̇_m = ω_m,  J, Fc, Fv reflected to the motor.
// Sampled controller, every T_c: the command enters orders into the pulse
// counter; V_s = clip(G_e·count − G_v·k_fv·ω_m + G_i·I_a, ±V_max) with
// I_a the armature current at the tick (held V_s, present ω_m).
// Fixed-step guard: the stick rule (friction.h). Outputs and parameters:
// joint_actuator_base.h, joint_actuator_params.h. The sampled form of
// MODEL.md §1.2, the default; the continuous one is AnalogJointActuator.
#pragma once

#include <vector>

#include "models/joint_actuator/joint_actuator_base.h"
#include "models/joint_actuator/pulse_counter.h"

namespace aquasim::joint_actuator {

class JointActuator final : public JointActuatorBase {
 public:
  JointActuator(const JointActuatorParams& params, const JointCommand& command);

  void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override;
  void AfterFixedStep(double t, const Eigen::VectorXd& before, Eigen::VectorXd& after) override;
  // Variable-step integrators: ω = 0 is a guard; at it the shaft sticks if
  // friction can hold it (|τ| ≤ Fc), else it reverses.
  int GuardCount() const override { return 1; }
  void Guards(double t, const Eigen::VectorXd& x, double* g) const override;
  bool OnGuard(int guard, double t, Eigen::VectorXd& x) override;
  sim::TickReport ControlTick(double t, const Eigen::VectorXd& x,
                              std::vector<sim::Event>& events) override;
  void Outputs(double t, const Eigen::VectorXd& x, double* y) const override;
  std::string Progress() const override { return sequencer_.Progress(); }
  // Whether the last tick changed the held V_s or the mode (on the clip and
  // at rest it often does not: a variable-step solver then continues).
  bool HeldInputsChanged() const override { return held_inputs_changed_; }

  double source_voltage() const { return source_voltage_; }
  // Armature current [A] at motor speed ω_m with the held V_s.
  double Current(double motor_speed) const;
  // Developed plus external torque at the motor [N·m] (no external torque).
  double DrivingTorque(double motor_speed) const;

 private:
  JointCommandSequencer sequencer_;
  PulseCounter counter_;
  // Holds V_s (and the armature voltage it gives) until the next tick.
  void Hold(double source_voltage, double demand);

  double source_voltage_ = 0.0;   // held V_s [V]
  double applied_voltage_ = 0.0;  // V_a for the held V_s [V]
  // Mode: direction of motion (+1, −1) or 0 at rest (stick).
  int direction_ = 0;
  // The direction of motion a shaft at `speed` under the held V_s takes.
  int DirectionAt(double speed) const;
  bool applied_voltage_valid_ = false;
  double driver_demand_ = 0.0;  // unclipped driver sum [V]
  bool held_inputs_changed_ = true;
};

}  // namespace aquasim::joint_actuator
