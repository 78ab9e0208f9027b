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

GaitMetrics::Declared GaitMetrics::Declare(const std::vector<sim::Channel>& channels,
                                           sim::MetricsLayout& layout) {
  Declared d;
  const auto run = [&](sim::MetricColumn column) { return layout.AddRun(std::move(column)); };
  const char* no_walk = "the run ended before the gait started";
  const char* no_steady = "the run ended before the steady state (one cycle after the ramp)";
  d.walk_distance = run({"walk_distance", "m",
                         "horizontal distance the body centre travelled, start "
                         "of the gait to the end",
                         no_walk});
  d.planned_distance =
      run({"planned_distance", "m", "the plan's horizontal distance over the same time"});
  d.mean_speed = run({"mean_speed", "m/s",
                      "horizontal speed in the steady state (from one cycle "
                      "after the ramp)",
                      no_steady});
  d.commanded_speed = run({"commanded_speed", "m/s", "the gait's body speed"});
  d.speed_error = run({"speed_error", "1", "mean_speed / commanded_speed - 1",
                       "no steady state, or a gait that does not go forward (commanded speed 0)"});
  d.heading_drift = run({"heading_drift", "rad", "final yaw minus the plan's", no_walk});
  d.lateral_drift =
      run({"lateral_drift", "m", "final position off the plan's, across its heading", no_walk});
  d.heave_pp =
      run({"heave_pp", "m", "peak-to-peak of the body height less the plan's, in the steady state",
           no_steady});
  d.roll_pp = run({"roll_pp", "rad", "peak-to-peak roll in the steady state", no_steady});
  d.pitch_pp = run({"pitch_pp", "rad", "peak-to-peak pitch in the steady state", no_steady});
  d.min_stability_margin =
      run({"min_stability_margin", "m",
           "smallest static stability margin in the walk (-inf: a moment with no foot "
           "down)",
           "no margin was measured in the walk"});
  d.negative_margin_time =
      run({"negative_margin_time", "s", "time in the walk with a negative margin or no foot down"});
  DeclareLoads(d, layout, no_walk);
  d.cost_of_transport = run(
      {"cost_of_transport", "1", "electrical_energy / (m g walk_distance)", "no distance walked"});
  d.lift_offs = run({"lift_offs", "1", "feet the gait lifted"});
  d.unsupported_time =
      run({"unsupported_time", "s", "time in the walk with no foot on the ground"});
  d.early_touchdowns =
      run({"early_touchdowns", "1", "touchdowns before the plan's (beyond its tolerance)"});
  d.late_touchdowns =
      run({"late_touchdowns", "1", "touchdowns after the plan's (beyond its tolerance)"});
  d.duty_factor = layout.AddItem({"duty_factor", "1",
                                  "fraction of the steady state's whole cycles the foot was pinned",
                                  "the run ended before a whole cycle of the steady state"});
  d.leg_lift_offs = layout.AddItem({"lift_offs", "1", "times the gait lifted the foot"});
  d.leg_early_touchdowns =
      layout.AddItem({"early_touchdowns", "1", "touchdowns before the plan's"});
  d.leg_late_touchdowns = layout.AddItem({"late_touchdowns", "1", "touchdowns after the plan's"});
  DeclareSignalsRead(d, channels, layout);
  return d;
}

void GaitMetrics::DeclareLoads(Declared& d, sim::MetricsLayout& layout, const char* no_walk) {
  for (std::size_t k = 0; k < 3; ++k) {
    const std::string t = kTypes[k];
    auto& slots = d.loads[k];
    slots[0] = layout.AddRun(
        {"peak_current_" + t, "A", "largest |I_a| of the " + t + " motors in the walk"});
    slots[1] = layout.AddRun(
        {"rms_current_" + t, "A", "RMS I_a of the " + t + " motors in the walk", no_walk});
    slots[2] = layout.AddRun(
        {"peak_voltage_" + t, "V", "largest |V_s| of the " + t + " drivers in the walk"});
    slots[3] = layout.AddRun(
        {"rms_voltage_" + t, "V", "RMS V_s of the " + t + " drivers in the walk", no_walk});
  }
}

void GaitMetrics::DeclareSignalsRead(Declared& d, const std::vector<sim::Channel>& channels,
                                     sim::MetricsLayout& layout) {
  const auto read = [&](const std::string& name) {
    return sim::ReadSignal(channels, layout, name, "the walking metrics");
  };
  d.body_x = read("body_x");
  d.body_y = read("body_y");
  d.yaw = read("yaw");
  d.height = read("height");
  d.roll = read("roll");
  d.pitch = read("pitch");
  d.margin = read("stability_margin");
  for (int n = 0; n < kLegs; ++n) {
    const auto leg = static_cast<std::size_t>(n);
    d.contact[leg] = read(LegSignalName(n, "contact"));
    for (int j = 0; j < 3; ++j) {
      const std::string k = std::to_string(j + 1);
      d.current[leg][static_cast<std::size_t>(j)] = read(LegSignalName(n, "current" + k));
      d.voltage[leg][static_cast<std::size_t>(j)] = read(LegSignalName(n, "voltage" + k));
    }
  }
}

GaitMetrics::GaitMetrics(const Declared& declared, const GaitPlan& plan, const GaitCommand& command)
    : at_(declared),
      plan_(plan),
      command_(command),
      walk_start_(plan.gait().start_time),
      steady_start_(plan.gait().start_time + plan.gait().ramp_time + plan.gait().cycle_time) {
  walk_path_.interval = steady_path_.interval = plan.gait().cycle_time / 8.0;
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
      const double current = y[at_.current[n][j]];
      const double voltage = y[at_.voltage[n][j]];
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
  const Eigen::Vector2d position(y[at_.body_x], y[at_.body_y]);
  const double yaw = y[at_.yaw];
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
  const double margin = y[at_.margin];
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
  heave_.Add(y[at_.height] + plan_.BodyPosition(t)[2]);  // against the plan's (z down)
  roll_range_.Add(y[at_.roll]);
  pitch_range_.Add(y[at_.pitch]);
  // The cycle this update's interval belongs to.
  const double cycle = plan_.gait().cycle_time;
  const auto k = static_cast<std::size_t>(std::floor((t - dt * 0.5 - steady_start_) / cycle));
  if (k >= cycle_time_.size()) {
    cycle_time_.resize(k + 1, 0.0);
    cycle_pinned_.resize(k + 1, std::array<double, kLegs>{});
  }
  cycle_time_[k] += dt;
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (y[at_.contact[n]] > 0.5) cycle_pinned_[k][n] += dt;
  }
}

void GaitMetrics::WriteRunMetrics(std::vector<double>& run) const {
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
  const sim::SlotWriter row(run);
  row[at_.walk_distance] = walked;
  row[at_.planned_distance] = planned;
  row[at_.mean_speed] = mean_speed;
  row[at_.commanded_speed] = commanded;
  row[at_.speed_error] = commanded > 0.0 ? mean_speed / commanded - 1.0 : kNaN;
  row[at_.heading_drift] = walk_time_ > 0.0 ? (unwrapped_yaw_ - start_yaw_) - planned_yaw : kNaN;
  row[at_.lateral_drift] = walk_time_ > 0.0 ? off.dot(across) : kNaN;
  row[at_.heave_pp] = heave_.Spread();
  row[at_.roll_pp] = roll_range_.Spread();
  row[at_.pitch_pp] = pitch_range_.Spread();
  row[at_.min_stability_margin] = min_margin_ < 1e300 ? min_margin_ : kNaN;
  row[at_.negative_margin_time] = negative_margin_time_;
  const double time = walk_time_ * kLegs;
  for (std::size_t k = 0; k < 3; ++k) {
    const JointTypeLoad& load = loads_[k];
    row[at_.loads[k][0]] = load.peak_current;
    row[at_.loads[k][1]] = time > 0.0 ? std::sqrt(load.current_squares / time) : kNaN;
    row[at_.loads[k][2]] = load.peak_voltage;
    row[at_.loads[k][3]] = time > 0.0 ? std::sqrt(load.voltage_squares / time) : kNaN;
  }
  const double weight = command_.mass * command_.gravity;
  int liftoffs = 0, early = 0, late = 0;
  for (std::size_t n = 0; n < kLegs; ++n) {
    liftoffs += liftoffs_[n];
    early += early_[n];
    late += late_[n];
  }
  row[at_.cost_of_transport] = walked > 0.0 ? electrical_ / (weight * walked) : kNaN;
  row[at_.lift_offs] = static_cast<double>(liftoffs);
  row[at_.unsupported_time] = unsupported_time_;
  row[at_.early_touchdowns] = static_cast<double>(early);
  row[at_.late_touchdowns] = static_cast<double>(late);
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

void GaitMetrics::WriteLegMetrics(int leg, std::vector<double>& row) const {
  const auto n = static_cast<std::size_t>(leg);
  // The whole cycles: all but a last one cut short by the end.
  const double cycle = plan_.gait().cycle_time;
  double time = 0.0, pinned = 0.0;
  for (std::size_t k = 0; k < cycle_time_.size(); ++k) {
    if (cycle_time_[k] < cycle * (1.0 - 1e-9)) continue;
    time += cycle_time_[k];
    pinned += cycle_pinned_[k][n];
  }
  const sim::SlotWriter out(row);
  out[at_.duty_factor] = time > 0.0 ? pinned / time : kNaN;
  out[at_.leg_lift_offs] = static_cast<double>(liftoffs_[n]);
  out[at_.leg_early_touchdowns] = static_cast<double>(early_[n]);
  out[at_.leg_late_touchdowns] = static_cast<double>(late_[n]);
}

}  // namespace aquasim::hexapod
