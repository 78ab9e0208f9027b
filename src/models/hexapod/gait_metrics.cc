// The walking metrics (see gait_metrics.h).
#include "models/hexapod/gait_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/text_format.h"
#include "common/units.h"
#include "models/hexapod/hexapod_signals.h"

namespace aquasim::hexapod {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr const char* kTypes[3] = {"shoulder", "knee1", "knee2"};

double Wrap(double angle) { return std::remainder(angle, 2.0 * units::kPi); }

}  // namespace

double GaitMetrics::Range::Spread() const { return high >= low ? high - low : kNaN; }

void GaitMetrics::PathMeter::Add(double t, const Eigen::Vector2d& position) {
  if (!started) {
    started = true;
    first_t = last_t = t;
    last = position;
    return;
  }
  if (t - last_t < interval * (1.0 - 1e-9)) return;
  length += (position - last).norm();
  last = position;
  last_t = t;
}

void GaitMetrics::Declare(sim::MetricsLayout& layout) {
  auto& run = layout.run;
  const char* no_walk = "the run ended before the gait started";
  const char* no_steady = "the run ended before the steady state (one cycle after the ramp)";
  run.push_back({"walk_distance", "m",
                 "horizontal distance the body centre travelled, start "
                 "of the gait to the end",
                 no_walk});
  run.push_back({"planned_distance", "m", "the plan's horizontal distance over the same time"});
  run.push_back({"mean_speed", "m/s",
                 "horizontal speed in the steady state (from one cycle "
                 "after the ramp)",
                 no_steady});
  run.push_back({"commanded_speed", "m/s", "the gait's body speed"});
  run.push_back({"speed_error", "1", "mean_speed / commanded_speed - 1",
                 "no steady state, or a gait that does not go forward (commanded speed 0)"});
  run.push_back({"heading_drift", "rad", "final yaw minus the plan's", no_walk});
  run.push_back(
      {"lateral_drift", "m", "final position off the plan's, across its heading", no_walk});
  run.push_back({"heave_pp", "m",
                 "peak-to-peak of the body height less the plan's, in the steady state",
                 no_steady});
  run.push_back({"roll_pp", "rad", "peak-to-peak roll in the steady state", no_steady});
  run.push_back({"pitch_pp", "rad", "peak-to-peak pitch in the steady state", no_steady});
  run.push_back({"min_stability_margin", "m",
                 "smallest static stability margin in the walk (-inf: a moment with no foot "
                 "down)",
                 "no margin was measured in the walk"});
  run.push_back(
      {"negative_margin_time", "s", "time in the walk with a negative margin or no foot down"});
  for (const char* type : kTypes) {
    const std::string t = type;
    run.push_back({"peak_current_" + t, "A", "largest |I_a| of the " + t + " motors in the walk"});
    run.push_back(
        {"rms_current_" + t, "A", "RMS I_a of the " + t + " motors in the walk", no_walk});
    run.push_back({"peak_voltage_" + t, "V", "largest |V_s| of the " + t + " drivers in the walk"});
    run.push_back(
        {"rms_voltage_" + t, "V", "RMS V_s of the " + t + " drivers in the walk", no_walk});
  }
  run.push_back(
      {"cost_of_transport", "1", "electrical_energy / (m g walk_distance)", "no distance walked"});
  run.push_back({"lift_offs", "1", "feet the gait lifted"});
  run.push_back({"unsupported_time", "s", "time in the walk with no foot on the ground"});
  run.push_back({"early_touchdowns", "1", "touchdowns before the plan's (beyond its tolerance)"});
  run.push_back({"late_touchdowns", "1", "touchdowns after the plan's (beyond its tolerance)"});
  layout.item.push_back({"duty_factor", "1",
                         "fraction of the steady state's whole cycles the foot was pinned",
                         "the run ended before a whole cycle of the steady state"});
  layout.item.push_back({"lift_offs", "1", "times the gait lifted the foot"});
  layout.item.push_back({"early_touchdowns", "1", "touchdowns before the plan's"});
  layout.item.push_back({"late_touchdowns", "1", "touchdowns after the plan's"});
  for (const char* name :
       {"body_x", "body_y", "yaw", "height", "roll", "pitch", "stability_margin"}) {
    layout.signals.emplace_back(name);
  }
  for (int n = 0; n < kLegs; ++n) {
    layout.signals.push_back(LegSignalName(n, "contact"));
    for (int j = 1; j <= 3; ++j) {
      for (const char* what : {"current", "voltage"})
        layout.signals.push_back(LegSignalName(n, what + std::to_string(j)));
    }
  }
}

GaitMetrics::GaitMetrics(const std::vector<sim::Channel>& channels, const GaitPlan& plan,
                         const GaitCommand& command)
    : plan_(plan),
      command_(command),
      walk_start_(plan.gait().start_time),
      steady_start_(plan.gait().start_time + plan.gait().ramp_time + plan.gait().cycle_time) {
  walk_path_.interval = steady_path_.interval = plan.gait().cycle_time / 8.0;
  const auto find = [&](const std::string& name) {
    return sim::RequireSignal(channels, name, "the walking metrics");
  };
  body_x_ = find("body_x");
  body_y_ = find("body_y");
  yaw_ = find("yaw");
  height_ = find("height");
  roll_ = find("roll");
  pitch_ = find("pitch");
  margin_ = find("stability_margin");
  for (int n = 0; n < kLegs; ++n) {
    const auto leg = static_cast<std::size_t>(n);
    contact_[leg] = find(LegSignalName(n, "contact"));
    for (int j = 0; j < 3; ++j) {
      const std::string k = std::to_string(j + 1);
      current_[leg][static_cast<std::size_t>(j)] = find(LegSignalName(n, "current" + k));
      voltage_[leg][static_cast<std::size_t>(j)] = find(LegSignalName(n, "voltage" + k));
    }
  }
}

void GaitMetrics::CountEvents(const sim::Event* events, std::size_t event_count) {
  for (std::size_t e = 0; e < event_count; ++e) {
    const auto leg = static_cast<std::size_t>(events[e].leg - 1);
    if (events[e].kind == sim::EventKind::kLiftOff) ++liftoffs_[leg];
    if (events[e].kind == sim::EventKind::kTouchdownOffPlan) {
      ++(events[e].value < 0.0 ? early_ : late_)[leg];
    }
  }
}

void GaitMetrics::AddDrives(const double* y, double dt) {
  for (std::size_t n = 0; n < kLegs; ++n) {
    for (std::size_t j = 0; j < 3; ++j) {
      const double current = y[current_[n][j]];
      const double voltage = y[voltage_[n][j]];
      JointTypeLoad& load = loads_[j];
      load.peak_current = std::max(load.peak_current, std::abs(current));
      load.peak_voltage = std::max(load.peak_voltage, std::abs(voltage));
      load.current_squares += current * current * dt;
      load.voltage_squares += voltage * voltage * dt;
      electrical_ += voltage * current * dt;
    }
  }
}

void GaitMetrics::OnTick(double t, const double* y, const sim::Event* events,
                         std::size_t event_count) {
  CountEvents(events, event_count);
  const Eigen::Vector2d position(y[body_x_], y[body_y_]);
  const double yaw = y[yaw_];
  unwrapped_yaw_ += started_ ? Wrap(yaw - last_yaw_) : 0.0;
  last_yaw_ = yaw;
  last_position_ = position;
  if (!started_ || t <= walk_start_) {
    // Before the walk: where it starts.
    start_yaw_ = unwrapped_yaw_;
    started_ = true;
    last_t_ = t;
    walk_path_ = PathMeter{walk_path_.interval};
    walk_path_.Add(t, position);
    return;
  }
  // The interval since the last update, attributed to this update's values.
  const double dt = t - last_t_;
  last_t_ = t;
  walk_time_ += dt;
  walk_path_.Add(t, position);
  const double margin = y[margin_];
  // No foot down (NaN): no support at all, the margin -inf.
  min_margin_ = std::min(min_margin_, std::isnan(margin) ? -kInfinity : margin);
  if (!std::isnan(margin)) min_finite_margin_ = std::min(min_finite_margin_, margin);
  if (!(margin >= 0.0)) negative_margin_time_ += dt;
  if (std::isnan(margin)) unsupported_time_ += dt;
  AddDrives(y, dt);
  if (t < steady_start_) return;
  steady_path_.Add(t, position);
  if (t == steady_path_.first_t) return;  // where the steady state starts
  steady_time_ += dt;
  heave_.Add(y[height_] + plan_.BodyPosition(t)[2]);  // against the plan's (z down)
  roll_range_.Add(y[roll_]);
  pitch_range_.Add(y[pitch_]);
  // The cycle this update's interval belongs to.
  const double cycle = plan_.gait().cycle_time;
  const auto k = static_cast<std::size_t>(std::floor((t - dt * 0.5 - steady_start_) / cycle));
  if (k >= cycle_time_.size()) {
    cycle_time_.resize(k + 1, 0.0);
    cycle_pinned_.resize(k + 1, std::array<double, kLegs>{});
  }
  cycle_time_[k] += dt;
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (y[contact_[n]] > 0.5) cycle_pinned_[k][n] += dt;
  }
}

void GaitMetrics::AppendRunMetrics(std::vector<double>& run) const {
  const ResolvedGait& gait = plan_.gait();
  const double end = last_t_;
  const Eigen::Vector3d planned_end = plan_.BodyPosition(end);
  const double walked = walk_time_ > 0.0 ? walk_path_.length : kNaN;
  const double commanded = gait.velocity.norm();
  // The plan's path: |v| times the progress made.
  const double planned = commanded * (plan_.Progress(end) - plan_.Progress(walk_start_));
  const double mean_speed =
      steady_path_.Duration() > 0.0 ? steady_path_.length / steady_path_.Duration() : kNaN;
  const double planned_yaw = plan_.BodyYaw(end) - plan_.BodyYaw(walk_start_);
  const double heading = plan_.BodyYaw(end);
  const Eigen::Vector2d across(-std::sin(heading), std::cos(heading));
  const Eigen::Vector2d off = last_position_ - planned_end.head<2>();
  run.insert(run.end(), {walked, planned, mean_speed, commanded,
                         commanded > 0.0 ? mean_speed / commanded - 1.0 : kNaN,
                         walk_time_ > 0.0 ? (unwrapped_yaw_ - start_yaw_) - planned_yaw : kNaN,
                         walk_time_ > 0.0 ? off.dot(across) : kNaN, heave_.Spread(),
                         roll_range_.Spread(), pitch_range_.Spread(),
                         min_margin_ < 1e300 ? min_margin_ : kNaN, negative_margin_time_});
  for (const JointTypeLoad& load : loads_) {
    const double time = walk_time_ * kLegs;
    run.insert(run.end(),
               {load.peak_current, time > 0.0 ? std::sqrt(load.current_squares / time) : kNaN,
                load.peak_voltage, time > 0.0 ? std::sqrt(load.voltage_squares / time) : kNaN});
  }
  const double weight = command_.mass * command_.gravity;
  int liftoffs = 0, early = 0, late = 0;
  for (std::size_t n = 0; n < kLegs; ++n) {
    liftoffs += liftoffs_[n];
    early += early_[n];
    late += late_[n];
  }
  run.push_back(walked > 0.0 ? electrical_ / (weight * walked) : kNaN);
  run.insert(run.end(), {static_cast<double>(liftoffs), unsupported_time_,
                         static_cast<double>(early), static_cast<double>(late)});
}

void GaitMetrics::AppendWarnings(std::vector<std::string>& warnings) const {
  // (No foot down is the drop-test metrics' "support lost".)
  const double negative = negative_margin_time_ - unsupported_time_;
  if (negative > 0.0) {
    warnings.push_back(
        FormatText("statically unstable: the body centre was outside the support "
                   "polygon for %.4g s of the walk (margin down to %.3g m)",
                   negative, min_finite_margin_));
  }
}

void GaitMetrics::AppendLegMetrics(int leg, std::vector<double>& row) const {
  const auto n = static_cast<std::size_t>(leg);
  // The whole cycles: all but a last one cut short by the end.
  const double cycle = plan_.gait().cycle_time;
  double time = 0.0, pinned = 0.0;
  for (std::size_t k = 0; k < cycle_time_.size(); ++k) {
    if (cycle_time_[k] < cycle * (1.0 - 1e-9)) continue;
    time += cycle_time_[k];
    pinned += cycle_pinned_[k][n];
  }
  row.insert(row.end(), {time > 0.0 ? pinned / time : kNaN, static_cast<double>(liftoffs_[n]),
                         static_cast<double>(early_[n]), static_cast<double>(late_[n])});
}

}  // namespace aquasim::hexapod
