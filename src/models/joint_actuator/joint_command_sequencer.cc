// Joint command sequencing per control tick (see joint_command_sequencer.h).
#include "models/joint_actuator/joint_command_sequencer.h"

#include <cmath>
#include <cstdio>

#include "common/units.h"

namespace aquasim::joint_actuator {
namespace {

std::string Printf(const char* format, double a, double b = 0.0, double c = 0.0, double d = 0.0) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, a, b, c, d);
  return buffer;
}

}  // namespace

std::string MoveTimeoutMessage(std::size_t move, const std::vector<double>& moves, double timeout,
                               double count, double motor_speed) {
  return "move " + std::to_string(move + 1) + " of " + std::to_string(moves.size()) +
         Printf(
             " (%+g rev) not complete %g s after it started "
             "(|count| = %.4g rad, |motor speed| = %.4g rad/s)",
             units::RadToRev(moves[move]), timeout, std::abs(count), std::abs(motor_speed));
}

std::string SpeedTimeoutMessage(double ordered_speed, double timeout, double joint_speed) {
  return Printf("ordered joint speed %.4g RPM not reached within %g s (joint speed %.4g RPM)",
                units::RadPerSecToRpm(ordered_speed), timeout, units::RadPerSecToRpm(joint_speed));
}

std::string SequenceProgress(std::size_t move, std::size_t moves, bool done) {
  if (done) return "all moves complete";
  return "move " + std::to_string(move + 1) + " of " + std::to_string(moves) + " in progress";
}

std::string SpeedProgress(bool reached, double ordered_speed, double joint_speed) {
  return reached ? "ordered speed reached"
                 : Printf("ordered speed %.4g RPM not reached (joint at %.4g RPM)",
                          units::RadPerSecToRpm(ordered_speed), units::RadPerSecToRpm(joint_speed));
}

CommandPlan PlanOf(const JointCommand& command) {
  CommandPlan plan;
  if (const auto* list = std::get_if<MoveListCommand>(&command)) {
    plan.kind = CommandPlan::Kind::kMoves;
    for (const double rev : list->moves_rev) plan.moves.push_back(units::RevToRad(rev));
    plan.settings = list->settings;
  } else if (const auto* repeat = std::get_if<RepeatMoveCommand>(&command)) {
    plan.kind = CommandPlan::Kind::kMoves;
    plan.moves.assign(static_cast<std::size_t>(repeat->repeat), units::RevToRad(repeat->move_rev));
    plan.settings = repeat->settings;
  } else if (const auto* speed = std::get_if<SpeedCommand>(&command)) {
    plan.kind = CommandPlan::Kind::kSpeed;
    plan.speed_order = units::RpmToRadPerSec(speed->joint_speed_rpm);
    plan.speed_tolerance = speed->speed_tolerance;
    plan.speed_timeout = speed->timeout;
  } else {
    plan.kind = CommandPlan::Kind::kOpenLoop;
    plan.open_loop_voltage = std::get<OpenLoopCommand>(command).source_voltage;
  }
  return plan;
}

JointCommandSequencer::JointCommandSequencer(const CommandPlan& plan, double control_period)
    : plan_(plan), control_period_(control_period) {
  if (plan_.kind == Kind::kMoves) StartMove(0, 0.0);
}

void JointCommandSequencer::StartMove(std::size_t index, double t) {
  move_ = index;
  phase_ = Phase::kEntering;
  move_start_ = t;
  const double delta = plan_.moves[index];
  const double step = units::RevToRad(plan_.settings.order_step_rev);
  // Whole pieces, robust to the rounding of |Δ|/step near an integer.
  pieces_left_ = static_cast<long long>(std::floor(std::abs(delta) / step + 1e-9));
  const double rest = std::max(0.0, std::abs(delta) - pieces_left_ * step);
  step_ = std::copysign(step, delta);
  remainder_ = std::copysign(rest, delta);
}

sim::TickReport JointCommandSequencer::Tick(double t, const ShaftState& shaft,
                                            PulseCounter& counter,
                                            std::vector<sim::Event>& events) {
  switch (plan_.kind) {
    case Kind::kMoves:
      return TickMoves(t, shaft, counter, events);
    case Kind::kSpeed:
      return TickSpeed(t, shaft, counter, events);
    case Kind::kOpenLoop:
      break;
  }
  return {};
}

sim::TickReport JointCommandSequencer::TickMoves(double t, const ShaftState& shaft,
                                                 PulseCounter& counter,
                                                 std::vector<sim::Event>& events) {
  sim::TickReport report;
  while (true) {
    if (phase_ == Phase::kDone) {
      report.complete = true;
      return report;
    }
    if (phase_ == Phase::kEntering) {
      if (pieces_left_ > 0) {
        counter.Enter(step_);
        --pieces_left_;
        break;
      }
      counter.Enter(remainder_);
      phase_ = Phase::kSettling;
    }
    // Settling: the completion test of the listing's second do* loop.
    const double count = counter.Count(shaft.joint_position);
    if (std::abs(count) < plan_.settings.completion_error &&
        std::abs(shaft.motor_speed) < plan_.settings.completion_motor_speed) {
      events.push_back(sim::Event::MoveComplete(t, static_cast<int>(move_), t - move_start_));
      if (move_ + 1 == plan_.moves.size()) {
        phase_ = Phase::kDone;
        events.push_back(sim::Event::CommandComplete(t));
        continue;
      }
      StartMove(move_ + 1, t);
      continue;
    }
    break;
  }
  if (t - move_start_ > plan_.settings.move_timeout) {
    report.failure = MoveTimeoutMessage(move_, plan_.moves, plan_.settings.move_timeout,
                                        counter.Count(shaft.joint_position), shaft.motor_speed);
  }
  return report;
}

sim::TickReport JointCommandSequencer::TickSpeed(double t, const ShaftState& shaft,
                                                 PulseCounter& counter,
                                                 std::vector<sim::Event>& events) {
  sim::TickReport report;
  last_joint_speed_ = shaft.joint_speed;
  if (!speed_reached_ && std::abs(plan_.speed_order - shaft.joint_speed) < plan_.speed_tolerance) {
    speed_reached_ = true;
    events.push_back(sim::Event::SpeedReached(t, shaft.joint_speed));
  }
  counter.Enter(plan_.speed_order * control_period_);
  report.complete = speed_reached_;
  if (!speed_reached_ && t > plan_.speed_timeout) {
    report.failure = SpeedTimeoutMessage(plan_.speed_order, plan_.speed_timeout, shaft.joint_speed);
  }
  return report;
}

std::string JointCommandSequencer::Progress() const {
  switch (plan_.kind) {
    case Kind::kMoves:
      return SequenceProgress(move_, plan_.moves.size(), phase_ == Phase::kDone);
    case Kind::kSpeed:
      return SpeedProgress(speed_reached_, plan_.speed_order, last_joint_speed_);
    case Kind::kOpenLoop:
      break;
  }
  return "open loop";
}

}  // namespace aquasim::joint_actuator
