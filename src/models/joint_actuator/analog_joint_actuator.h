// The joint actuator with the continuous (analog) controller of MODEL.md
// §1.2: the same motor, gear, load and friction as the sampled form
// (JointActuator), but the driver is evaluated at every instant,
//   count(t) = ordered(t) − θ_L,  u = G_e·count − G_v·k_fv·ω_m,
//   V_s = clip(u + G_i·I_a(V_s), ±V_max)  (solved exactly, analog_driver.h),
// orders are entered as a ramp and move completion is an event
// (ramped_order_sequencer.h). The right-hand side is continuous in time
// between events, so a variable-step integrator crosses a move in large
// steps; the control period only sets the grid of metrics and samples.
// Events for a variable-step integrator (root functions):
//   0: moving, ω_m reaches 0 (stick if friction holds |τ| ≤ Fc, else
//      reverse); at rest, |τ| reaches Fc (break-away);
//   1: the entry ramp reaches the move's target;  2: the completion test;
//   3: the driver enters or leaves its clip (a kink in V_s: restarting
//      there spares the solver the error-test failures of stepping over it).
// A fixed-step integrator applies the stick rule and the same tests at the
// end of every step.
#pragma once

#include "models/joint_actuator/analog_driver.h"
#include "models/joint_actuator/joint_actuator_base.h"
#include "models/joint_actuator/ramped_order_sequencer.h"

namespace aquasim::joint_actuator {

class AnalogJointActuator final : public JointActuatorBase {
 public:
  AnalogJointActuator(const JointActuatorParams& params, const JointCommand& command);

  bool HeldOverIntervals() const override { return false; }
  void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const override;
  void AfterFixedStep(double t, const Eigen::VectorXd& before, Eigen::VectorXd& after) override;
  int GuardCount() const override { return 2 + RampedOrderSequencer::kGuards; }
  void GuardDirections(int* directions) const override;
  void Guards(double t, const Eigen::VectorXd& x, double* g) const override;
  bool OnGuard(int guard, double t, Eigen::VectorXd& x) override;
  sim::TickReport ControlTick(double t, const Eigen::VectorXd& x,
                              std::vector<sim::Event>& events) override;
  void Outputs(double t, const Eigen::VectorXd& x, double* y) const override;
  std::string Progress() const override;

  // The driver's values at time t and state x.
  AnalogDrive Drive(double t, const Eigen::VectorXd& x) const;

 private:
  // The driver's loop input u [V] at time t and state x.
  double LoopInput(double t, const Eigen::VectorXd& x) const;
  // Developed torque [N·m] at time t with the shaft at position x but at rest.
  double TorqueAtRest(double t, const Eigen::VectorXd& x) const;
  // The direction of motion the shaft at x takes at time t.
  int DirectionAt(double t, const Eigen::VectorXd& x) const;

  RampedOrderSequencer sequencer_;
  // Mode: direction of motion (+1, −1) or 0 at rest (stick).
  int direction_ = 0;
  double clip_applied_voltage_;  // V_a(V_max) [V]
  // The driver's last solved V_s [V]: where its next solve starts (the
  // solver's memory, not the model's state: results are the same to
  // rounding without it).
  mutable double last_source_voltage_ = 0.0;
};

}  // namespace aquasim::joint_actuator
