// Runs a joint command at each control tick, exactly in the order of the
// listing's `move-joint` / `run-joint` loops (docs/model.md, "Commands"):
// - move: |Δ| is entered into the pulse counter order_step per update (the
//   last piece, the remainder, together with the first completion test);
//   the move is complete when |count| < completion_error and
//   |ω_m| < completion_motor_speed, and the next move starts at that tick.
//   Negative moves are entered in −order_step pieces (the OCR'd listing's
//   negative branch would enter them in one piece).
// - speed: ω_order·T_c is entered every update; complete once
//   |ω_order − ω_L| < speed_tolerance (tested before the update's order).
// - open loop: a constant V_s, no counter.
#pragma once

#include <string>
#include <vector>

#include "models/joint_actuator/joint_commands.h"
#include "models/joint_actuator/pulse_counter.h"
#include "sim/hybrid_model.h"

namespace aquasim::joint_actuator {

// The shaft state the sequencer looks at, at a tick.
struct ShaftState {
  double joint_position;  // θ_L [rad]
  double joint_speed;     // ω_L [rad/s]
  double motor_speed;     // ω_m [rad/s]
};

// A command reduced to what the sequencers of both controller forms run.
struct CommandPlan {
  enum class Kind { kMoves, kSpeed, kOpenLoop };
  Kind kind = Kind::kOpenLoop;
  std::vector<double> moves;  // [joint rad]
  MoveSettings settings;
  double speed_order = 0.0;  // [joint rad/s]
  double speed_tolerance = 0.0;
  double speed_timeout = 0.0;
  double open_loop_voltage = 0.0;
};
CommandPlan PlanOf(const JointCommand& command);

// Messages shared by both controller forms' sequencers.
std::string MoveTimeoutMessage(std::size_t move, const std::vector<double>& moves, double timeout,
                               double count, double motor_speed);
std::string SpeedTimeoutMessage(double ordered_speed, double timeout, double joint_speed);
std::string SequenceProgress(std::size_t move, std::size_t moves, bool done);
std::string SpeedProgress(bool reached, double ordered_speed, double joint_speed);

class JointCommandSequencer final : public sim::Command {
 public:
  JointCommandSequencer(const CommandPlan& plan, double control_period);
  JointCommandSequencer(const JointCommand& command, double control_period)
      : JointCommandSequencer(PlanOf(command), control_period) {}

  sim::TickReport Tick(double t, const ShaftState& shaft, PulseCounter& counter,
                       std::vector<sim::Event>& events);

  bool open_loop() const { return plan_.kind == Kind::kOpenLoop; }
  double open_loop_voltage() const { return plan_.open_loop_voltage; }
  // The moves in joint rad (empty unless a move command).
  const std::vector<double>& moves() const { return plan_.moves; }
  std::string Progress() const override;

 private:
  using Kind = CommandPlan::Kind;
  enum class Phase { kEntering, kSettling, kDone };

  void StartMove(std::size_t index, double t);
  sim::TickReport TickMoves(double t, const ShaftState& shaft, PulseCounter& counter,
                            std::vector<sim::Event>& events);
  sim::TickReport TickSpeed(double t, const ShaftState& shaft, PulseCounter& counter,
                            std::vector<sim::Event>& events);

  CommandPlan plan_;
  double control_period_;
  // Moves.
  std::size_t move_ = 0;
  Phase phase_ = Phase::kEntering;
  long long pieces_left_ = 0;
  double step_ = 0.0;       // signed full piece [rad]
  double remainder_ = 0.0;  // signed last piece [rad]
  double move_start_ = 0.0;
  // Speed.
  bool speed_reached_ = false;
  double last_joint_speed_ = 0.0;
};

}  // namespace aquasim::joint_actuator
