// Commands for the continuous (analog) controller form (docs/model.md,
// "Continuous controller"):
// orders reach the pulse counter as a ramp in time instead of pieces per
// control update, and completion is an event located in time.
// - move: the order ramps from the previous target to the new one at the
//   entry rate (0.015 rev per 1 ms = 15 rev/s unless set); once it is
//   entered the move completes when |count| < completion_error and
//   |ω_m| < completion_motor_speed, and the next move starts then.
// - speed: the order ramps at ω_order forever; the command completes when
//   |ω_order − ω_L| < speed_tolerance.
// Guards for a variable-step integrator: 0, the end of the entry ramp
// (falling through zero); 1, the completion test (rising through zero).
// A fixed-step integrator checks the same conditions at every step's end.
// Events are kept until the next control tick hands them to the run.
#pragma once

#include <string>
#include <vector>

#include "integrators/guard.h"
#include "models/joint_actuator/joint_command_sequencer.h"
#include "sim/hybrid_model.h"

namespace aquasim::joint_actuator {

class RampedOrderSequencer final : public sim::Command {
 public:
  static constexpr int kGuards = 2;

  // A move or speed plan (not open loop); `control_period` sets the default
  // entry rate (order_step_rev per period).
  RampedOrderSequencer(const CommandPlan& plan, double control_period);

  // The sum of the orders entered by time t [joint rad].
  double Ordered(double t) const;
  // Guard `guard` (0 entry end, 1 completion) at t, and its crossing.
  double GuardValue(int guard, double t, const ShaftState& shaft) const;
  static integrators::Crossing GuardCrossing(int guard);
  // A located root of `guard` at t: advances the command; true if the
  // order's course changed (a move completed and the next ramp starts: the
  // solver, whose step already passed t, must restart there).
  bool OnGuard(int guard, double t, const ShaftState& shaft);
  // After a fixed step ending at t: the same conditions tested directly.
  bool AfterStep(double t, const ShaftState& shaft);
  // At a control tick: hands over the events since the last tick, reports
  // completion and time-outs.
  sim::TickReport Tick(double t, const ShaftState& shaft, std::vector<sim::Event>& events);

  const std::vector<double>& moves() const { return plan_.moves; }
  std::string Progress() const override;

 private:
  enum class Phase { kEntering, kSettling, kDone };
  bool Completed(double t, const ShaftState& shaft) const;
  // Completes the move in progress at t and starts the next.
  void Complete(double t);
  // Ends entry and completes what is complete at t (several zero moves);
  // true if a move completed.
  bool Settle(double t, const ShaftState& shaft, bool entry_ended, bool completed);

  CommandPlan plan_;
  double rate_;  // entry ramp [joint rad/s]
  std::size_t move_ = 0;
  Phase phase_ = Phase::kEntering;
  double origin_ = 0.0;     // order at the move's start [rad]
  double start_ = 0.0;      // move start [s]
  double entry_end_ = 0.0;  // time the ramp reaches the target [s]
  bool speed_reached_ = false;
  double last_joint_speed_ = 0.0;
  std::vector<sim::Event> pending_;
};

}  // namespace aquasim::joint_actuator
