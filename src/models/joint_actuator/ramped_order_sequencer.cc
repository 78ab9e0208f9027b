// Ramped order entry and completion events (see ramped_order_sequencer.h).
#include "models/joint_actuator/ramped_order_sequencer.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace aquasim::joint_actuator {

RampedOrderSequencer::RampedOrderSequencer(const CommandPlan& plan, double control_period)
    : plan_(plan),
      rate_(units::RevToRad(plan.settings.entry_rate > 0.0
                                ? plan.settings.entry_rate
                                : plan.settings.order_step_rev / control_period)) {
  if (plan_.kind == CommandPlan::Kind::kMoves) {
    entry_end_ = std::abs(plan_.moves[0]) / rate_;
    Settle(0.0, ShaftState{0.0, 0.0, 0.0}, false, false);
  }
}

double RampedOrderSequencer::Ordered(double t) const {
  if (plan_.kind == CommandPlan::Kind::kSpeed) return plan_.speed_order * t;
  if (phase_ == Phase::kDone) return origin_;
  const double delta = plan_.moves[move_];
  if (phase_ == Phase::kSettling) return origin_ + delta;
  return origin_ + std::copysign(std::min(rate_ * (t - start_), std::abs(delta)), delta);
}

bool RampedOrderSequencer::Completed(double t, const ShaftState& shaft) const {
  if (plan_.kind == CommandPlan::Kind::kSpeed) {
    return std::abs(plan_.speed_order - shaft.joint_speed) < plan_.speed_tolerance;
  }
  return std::abs(Ordered(t) - shaft.joint_position) < plan_.settings.completion_error &&
         std::abs(shaft.motor_speed) < plan_.settings.completion_motor_speed;
}

double RampedOrderSequencer::GuardValue(int guard, double t, const ShaftState& shaft) const {
  if (plan_.kind == CommandPlan::Kind::kSpeed) {
    if (guard == 0 || speed_reached_) return guard == 0 ? 1.0 : -1.0;
    return plan_.speed_tolerance - std::abs(plan_.speed_order - shaft.joint_speed);
  }
  if (guard == 0) return phase_ == Phase::kEntering ? entry_end_ - t : 1.0;
  if (phase_ != Phase::kSettling) return -1.0;
  return std::min(plan_.settings.completion_error - std::abs(Ordered(t) - shaft.joint_position),
                  plan_.settings.completion_motor_speed - std::abs(shaft.motor_speed));
}

integrators::Crossing RampedOrderSequencer::GuardCrossing(int guard) {
  return guard == 0 ? integrators::Crossing::kFalling : integrators::Crossing::kRising;
}

void RampedOrderSequencer::Complete(double t) {
  pending_.push_back(sim::Event::MoveComplete(t, static_cast<int>(move_), t - start_));
  origin_ += plan_.moves[move_];
  if (move_ + 1 == plan_.moves.size()) {
    phase_ = Phase::kDone;
    pending_.push_back(sim::Event::CommandComplete(t));
    return;
  }
  ++move_;
  phase_ = Phase::kEntering;
  start_ = t;
  entry_end_ = t + std::abs(plan_.moves[move_]) / rate_;
}

bool RampedOrderSequencer::Settle(double t, const ShaftState& shaft, bool entry_ended,
                                  bool completed) {
  // Only a completion changes the order's course (a new ramp starts); the
  // end of an entry does not (Ordered is the same function either side).
  bool changed = false;
  while (phase_ != Phase::kDone) {
    if (phase_ == Phase::kEntering) {
      if (!entry_ended && t < entry_end_) break;
      phase_ = Phase::kSettling;
    }
    entry_ended = false;
    // A located completion root counts even where rounding leaves the
    // strict test a hair short of passing.
    if (!completed && !Completed(t, shaft)) break;
    completed = false;
    Complete(t);
    changed = true;
  }
  return changed;
}

bool RampedOrderSequencer::OnGuard(int guard, double t, const ShaftState& shaft) {
  if (plan_.kind == CommandPlan::Kind::kSpeed) {
    if (guard != 1 || speed_reached_) return false;
    speed_reached_ = true;
    pending_.push_back(sim::Event::SpeedReached(t, shaft.joint_speed));
    return false;  // the ramp goes on unchanged
  }
  const bool entry_ended = guard == 0 && phase_ == Phase::kEntering;
  const bool completed = guard == 1 && phase_ == Phase::kSettling;
  return Settle(t, shaft, entry_ended, completed);
}

bool RampedOrderSequencer::AfterStep(double t, const ShaftState& shaft) {
  if (plan_.kind == CommandPlan::Kind::kSpeed) {
    if (!speed_reached_ && Completed(t, shaft)) return OnGuard(1, t, shaft);
    return false;
  }
  return Settle(t, shaft, false, false);
}

sim::TickReport RampedOrderSequencer::Tick(double t, const ShaftState& shaft,
                                           std::vector<sim::Event>& events) {
  events.insert(events.end(), pending_.begin(), pending_.end());
  pending_.clear();
  sim::TickReport report;
  if (plan_.kind == CommandPlan::Kind::kSpeed) {
    last_joint_speed_ = shaft.joint_speed;
    report.complete = speed_reached_;
    if (!speed_reached_ && t > plan_.speed_timeout) {
      report.failure =
          SpeedTimeoutMessage(plan_.speed_order, plan_.speed_timeout, shaft.joint_speed);
    }
    return report;
  }
  report.complete = phase_ == Phase::kDone;
  if (!report.complete && t - start_ > plan_.settings.move_timeout) {
    report.failure = MoveTimeoutMessage(move_, plan_.moves, plan_.settings.move_timeout,
                                        Ordered(t) - shaft.joint_position, shaft.motor_speed);
  }
  return report;
}

std::string RampedOrderSequencer::Progress() const {
  if (plan_.kind == CommandPlan::Kind::kSpeed) {
    return SpeedProgress(speed_reached_, plan_.speed_order, last_joint_speed_);
  }
  return SequenceProgress(move_, plan_.moves.size(), phase_ == Phase::kDone);
}

}  // namespace aquasim::joint_actuator
