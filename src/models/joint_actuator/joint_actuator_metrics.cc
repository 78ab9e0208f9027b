// Joint-actuator run metrics (see joint_actuator_metrics.h).
#include "models/joint_actuator/joint_actuator_metrics.h"

#include <cmath>
#include <limits>
#include <string_view>

#include "common/errors.h"
#include "common/units.h"
#include "sim/signal_layout.h"

namespace aquasim::joint_actuator {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::size_t kMaxHistory = 1u << 20;

int Sign(double x) { return x > 0.0 ? 1 : (x < 0.0 ? -1 : 0); }

// First time |ω| reaches `level` in a history sampled every `dt`, linearly
// interpolated; NaN if never.
double CrossingTime(const std::vector<double>& history, double dt, double level) {
  for (std::size_t k = 1; k < history.size(); ++k) {
    if (history[k] >= level) {
      const double f = (level - history[k - 1]) / (history[k] - history[k - 1]);
      return (static_cast<double>(k - 1) + f) * dt;
    }
  }
  return kNaN;
}

}  // namespace

namespace {

JointActuatorMetrics::DeclaredLayout DeclareMoveMetrics() {
  JointActuatorMetrics::DeclaredLayout declared;
  sim::MetricsLayout& layout = declared.layout;
  JointActuatorMetrics::Declared& d = declared.slots;
  d.sequence_time = layout.AddRun({"sequence_time", "s", "time at which the last move completed",
                                   "a move did not complete (or the run has no moves)"});
  d.peak_source_voltage = layout.AddRun({"peak_source_voltage", "V", "largest |V_s|"});
  d.clipped_fraction =
      layout.AddRun({"clipped_fraction", "1", "fraction of control ticks with the driver clipped",
                     "an open-loop run (no driver)"});
  d.peak_current = layout.AddRun({"peak_current", "A", "largest |I_a| just after a tick"});
  d.rms_error = layout.AddRun(
      {"rms_error", "rad", "RMS of the pulse counter's count over the run", "an open-loop run"});
  d.final_motor_speed = layout.AddRun(
      {"final_motor_speed", "rad/s", "open loop: motor speed at the end", "a closed-loop run"});
  d.time_to_63_percent =
      layout.AddRun({"time_to_63_percent", "s", "open loop: time to 63.2 % of the final speed",
                     "a closed-loop run, or the speed never reached it"});
  d.time_to_95_percent =
      layout.AddRun({"time_to_95_percent", "s", "open loop: time to 95 % of the final speed",
                     "a closed-loop run, or the speed never reached it"});
  layout.item_table = "move_metrics";
  layout.item_name = "move";
  d.size = layout.AddItem({"size", "rev", "the move, in joint revolutions"});
  d.start_time = layout.AddItem({"start_time", "s", "time the move started"});
  d.completion_time = layout.AddItem({"completion_time", "s",
                                      "time from start to the thesis's completion test passing",
                                      "the move did not complete"});
  d.overshoot = layout.AddItem({"overshoot", "rev", "largest travel beyond the target"});
  d.overshoot_percent = layout.AddItem(
      {"overshoot_percent", "%", "overshoot as a percentage of |move|", "a move of size 0"});
  d.settling_time = layout.AddItem(
      {"settling_time", "s", "time from start until the joint stays within the settling band",
       "the joint had not settled when the next move started (or the run ended)"});
  d.error_sign_changes =
      layout.AddItem({"error_sign_changes", "1", "sign changes of target - joint position"});
  layout.signals = {"joint_position", "motor_speed",   "position_error",
                    "source_voltage", "driver_demand", "armature_current"};
  return declared;
}

}  // namespace

const JointActuatorMetrics::DeclaredLayout& JointActuatorMetrics::Layout() {
  static const DeclaredLayout layout = DeclareMoveMetrics();
  return layout;
}

JointActuatorMetrics::JointActuatorMetrics(const std::vector<sim::Channel>& channels,
                                           std::vector<double> moves, bool open_loop,
                                           double voltage_limit, double settling_band,
                                           double control_period)
    : move_sizes_(std::move(moves)),
      open_loop_(open_loop),
      voltage_limit_(voltage_limit),
      settling_band_(settling_band),
      period_(control_period) {
  // The indices are the joint mechanics' own (resolved by name when this
  // is compiled); the outputs given must be laid out that way.
  const auto require = [&](const char* name, int at) {
    AQUASIM_DEMAND(sim::RequireSignal(channels, name, "the move metrics") == at);
  };
  require("joint_position", kJointPosition);
  require("motor_speed", kMotorSpeed);
  require("position_error", kError);
  require("source_voltage", kSource);
  require("driver_demand", kDemand);
  require("armature_current", kCurrent);
  if (!move_sizes_.empty()) StartMove(0, 0.0);
}

void JointActuatorMetrics::StartMove(std::size_t index, double t) {
  Move move;
  move.size = move_sizes_[index];
  target_ += move.size;
  move.target = target_;
  move.start = t;
  moves_.push_back(move);
}

void JointActuatorMetrics::OnTick(double t, const double* y, const sim::Event* events,
                                  std::size_t event_count) {
  last_time_ = t;
  ++ticks_;
  // Driver and error.
  if (!open_loop_ && std::abs(y[kDemand]) > voltage_limit_) ++clipped_ticks_;
  peak_voltage_ = std::max(peak_voltage_, std::abs(y[kSource]));
  peak_current_ = std::max(peak_current_, std::abs(y[kCurrent]));
  error_squares_ += y[kError] * y[kError];

  // The move in progress.
  if (!moves_.empty()) {
    Move& move = moves_.back();
    const double travel = (y[kJointPosition] - move.target) * Sign(move.size);
    move.overshoot = std::max(move.overshoot, travel);
    const bool outside =
        std::abs(y[kJointPosition] - move.target) > settling_band_ * std::abs(move.size);
    if (outside) move.last_outside = t;
    move.outside_at_end = outside;
    const int sign = Sign(move.target - y[kJointPosition]);
    if (sign != 0) {
      if (move.last_sign != 0 && sign != move.last_sign) ++move.sign_changes;
      move.last_sign = sign;
    }
  }
  for (std::size_t e = 0; e < event_count; ++e) {
    const sim::EventKind kind = events[e].kind;
    // At the event's own time: a tick's in the sampled form, a located
    // instant between ticks in the continuous one.
    if (kind == sim::EventKind::kMoveComplete) {
      moves_.back().completion = events[e].value;
      if (moves_.size() < move_sizes_.size()) StartMove(moves_.size(), events[e].time);
    } else if (kind == sim::EventKind::kCommandComplete) {
      sequence_time_ = events[e].time;
    }
  }

  // Open loop: the speed history for the rise times.
  if (open_loop_) {
    final_speed_ = y[kMotorSpeed];
    if ((ticks_ - 1) % stride_ == 0) speed_history_.push_back(std::abs(y[kMotorSpeed]));
    if (speed_history_.size() >= kMaxHistory) {
      for (std::size_t k = 0; 2 * k < speed_history_.size(); ++k) {
        speed_history_[k] = speed_history_[2 * k];
      }
      speed_history_.resize((speed_history_.size() + 1) / 2);
      stride_ *= 2;
    }
  }
}

sim::RunMetrics JointActuatorMetrics::Finish() {
  sim::RunMetrics metrics = sim::RunMetrics::Rows(Layout().layout, moves_.size());
  const double dt = static_cast<double>(stride_) * period_;
  const double final_speed = std::abs(final_speed_);
  const Declared& at = Layout().slots;
  const sim::SlotWriter run(metrics.run);
  run[at.sequence_time] = sequence_time_ >= 0.0 ? sequence_time_ : kNaN;
  run[at.peak_source_voltage] = peak_voltage_;
  run[at.clipped_fraction] =
      open_loop_ ? kNaN : static_cast<double>(clipped_ticks_) / static_cast<double>(ticks_);
  run[at.peak_current] = peak_current_;
  run[at.rms_error] = open_loop_ ? kNaN : std::sqrt(error_squares_ / static_cast<double>(ticks_));
  run[at.final_motor_speed] = open_loop_ ? final_speed_ : kNaN;
  run[at.time_to_63_percent] =
      open_loop_ ? CrossingTime(speed_history_, dt, (1.0 - std::exp(-1.0)) * final_speed) : kNaN;
  run[at.time_to_95_percent] =
      open_loop_ ? CrossingTime(speed_history_, dt, 0.95 * final_speed) : kNaN;
  for (std::size_t k = 0; k < moves_.size(); ++k) {
    const Move& move = moves_[k];
    const sim::SlotWriter item(metrics.items[k]);
    const double size = std::abs(move.size);
    const bool settled = !move.outside_at_end && move.last_outside >= 0.0;
    item[at.size] = units::RadToRev(move.size);
    item[at.start_time] = move.start;
    item[at.completion_time] = move.completion >= 0.0 ? move.completion : kNaN;
    item[at.overshoot] = units::RadToRev(move.overshoot);
    item[at.overshoot_percent] = size > 0.0 ? 100.0 * move.overshoot / size : kNaN;
    item[at.settling_time] = settled ? move.last_outside + period_ - move.start : kNaN;
    item[at.error_sign_changes] = static_cast<double>(move.sign_changes);
  }
  return metrics;
}

}  // namespace aquasim::joint_actuator
