// The continuous (analog) controller of the joint actuator (docs/model.md
// "Joint actuator", continuous form): the same motor, gear, load and
// friction as the sampled form, but the driver is evaluated at every
// instant,
//   count(t) = ordered(t) − θ_L,  u = G_e·count − G_v·k_fv·ω_m,
//   V_s = clip(u + G_i·I_a(V_s), ±V_max)  (solved exactly, analog_driver.h),
// orders are entered as a ramp and move completion is an event
// (ramped_order_sequencer.h). The right-hand side is continuous in time
// between events, so a variable-step integrator crosses a move in large
// steps; the control period only sets the grid of metrics and samples.
// Guards (root functions), in order:
//   stick: moving, ω_m reaches 0 (stick if friction holds |τ| ≤ Fc, else
//      reverse); at rest, |τ| reaches Fc (break-away);
//   entry_end: the entry ramp reaches the move's target;
//   completion: the completion test;
//   clip: the driver enters or leaves its clip (a kink in V_s: locating it
//      spares the solver the error-test failures of stepping over it).
// A fixed-step integrator applies the stick rule and the same tests at the
// end of every step.
#pragma once

#include "models/joint_actuator/analog_driver.h"
#include "models/joint_actuator/joint_controller.h"
#include "models/joint_actuator/ramped_order_sequencer.h"

namespace aquasim::joint_actuator {

class AnalogController {
 public:
  struct State {
    RampedOrderSequencer sequencer;
    int direction = 0;
    // The driver's last solved V_s [V]: where its next solve starts (solver
    // memory; the results are the same to rounding without it).
    double last_source_voltage = 0.0;
  };

  AnalogController(const JointMechanics& mechanics, const CommandPlan& plan);

  bool HeldOverIntervals() const { return false; }
  double Torque(double t, const Eigen::VectorXd& x);
  int direction() const { return state_.direction; }
  sim::TickReport Tick(double t, const Eigen::VectorXd& x, std::vector<sim::Event>& events);
  const std::vector<integrators::Guard*>& Guards() { return guards_.views(); }
  void AtStepEnd(double t, const Eigen::VectorXd& before, Eigen::VectorXd& after);
  DriveValues Drive(double t, const Eigen::VectorXd& x);
  const sim::Command& command() const { return state_.sequencer; }
  std::unique_ptr<sim::ModelState> SaveState() const;
  void RestoreState(const sim::ModelState& state);

  // The driver at time t and state x.
  AnalogDrive Solve(double t, const Eigen::VectorXd& x);

 private:
  bool open_loop() const { return plan_.kind == CommandPlan::Kind::kOpenLoop; }
  // The driver's loop input u [V] at time t and state x.
  double LoopInput(double t, const Eigen::VectorXd& x) const;
  // Developed torque [N·m] at time t with the shaft at position x but at rest.
  double TorqueAtRest(double t, const Eigen::VectorXd& x);
  int DirectionAt(double t, const Eigen::VectorXd& x);
  void AddGuards();

  const JointMechanics& mechanics_;
  CommandPlan plan_;
  double clip_applied_voltage_;  // V_a(V_max) [V]
  State state_;
  integrators::GuardSet guards_;
};

}  // namespace aquasim::joint_actuator
