// Drop-test metrics (see hexapod_metrics.h).
#include "models/hexapod/hexapod_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/text_format.h"
#include "models/hexapod/hexapod_signals.h"
#include "models/hexapod/hexapod_state.h"
#include "sim/signal_layout.h"

namespace aquasim::hexapod {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

HexapodMetrics::Declared HexapodMetrics::Declare(const std::vector<sim::Channel>& channels,
                                                 sim::MetricsLayout& layout) {
  Declared d;
  const auto run = [&](sim::MetricColumn column) { return layout.AddRun(std::move(column)); };
  d.first_touchdown_time =
      run({"first_touchdown_time", "s", "time of the first touchdown", "no foot touched down"});
  d.peak_vertical_force = run({"peak_vertical_force", "N", "largest total upward ground force"});
  d.lowest_height = run({"lowest_height", "m", "lowest height of the body centre"});
  d.final_height = run({"final_height", "m", "height of the body centre at the end"});
  d.sag = run({"sag", "m", "drop-free stance height minus the final height"});
  d.settling_time =
      run({"settling_time", "s",
           "time after which the height stays within the tolerance of its final value"});
  d.final_roll = run({"final_roll", "rad", "roll at the end"});
  d.final_pitch = run({"final_pitch", "rad", "pitch at the end"});
  d.roll_decay_ratio =
      run({"roll_decay_ratio", "1",
           "largest |roll| in the last quarter over the largest after first touchdown",
           "no roll after the first touchdown (a level drop), or no touchdown"});
  d.contact_changes = run({"contact_changes", "1", "touchdowns plus releases"});
  d.energy_dissipated =
      run({"energy_dissipated", "J",
           "initial minus final total energy (kinetic of the body and the legs, potential, "
           "springs)"});
  d.energy_rise = run({"energy_rise", "J",
                       "largest rise of the total energy above its lowest value since the first "
                       "touchdown: in a passive robot (springs and dampers) the energy can only "
                       "fall after touchdown, so a rise is energy the integration injected",
                       "no foot touched down"});
  layout.item_table = "leg_metrics";
  layout.item_name = "leg";
  d.leg_peak_vertical_force =
      layout.AddItem({"peak_vertical_force", "N", "largest upward ground force through this leg"});
  d.leg_touchdowns = layout.AddItem({"touchdowns", "1", "number of touchdowns"});
  d.leg_final_contact =
      layout.AddItem({"final_contact", "1", "1 if the foot is on the ground at the end"});
  const auto read = [&](const std::string& name) {
    return sim::ReadSignal(channels, layout, name, "the drop-test metrics");
  };
  d.height = read("height");
  d.roll = read("roll");
  d.pitch = read("pitch");
  const char* velocity[3] = {"u", "v", "w"};
  const char* rates[3] = {"p", "q", "r"};
  for (std::size_t i = 0; i < 3; ++i) d.velocity[i] = read(velocity[i]);
  for (std::size_t i = 0; i < 3; ++i) d.rates[i] = read(rates[i]);
  for (int n = 0; n < kLegs; ++n) {
    const auto leg = static_cast<std::size_t>(n);
    d.contact[leg] = read(LegSignalName(n, "contact"));
    d.force_z[leg] = read(LegSignalName(n, "force_z"));
  }
  // Every joint's rate, or none (a drive records them all or none).
  if (!sim::FindSignal(channels, LegSignalName(0, "rate1"))) return d;
  for (int n = 0; n < kLegs; ++n) {
    for (int j = 1; j <= 3; ++j)
      d.joint_rates.push_back(read(LegSignalName(n, "rate" + std::to_string(j))));
  }
  return d;
}

HexapodMetrics::HexapodMetrics(const sim::MetricsLayout& layout, const Declared& declared,
                               const sim::PartState& drive_declared,
                               const sim::PartState& commander_declared,
                               const HexapodParams& params, const JointDrive& drive,
                               const Commander& commander, const LegDynamics& legs,
                               double stance_height, double height_tolerance)
    : layout_(layout),
      at_(declared),
      legs_(legs),
      params_(params),
      stance_height_(stance_height),
      tolerance_(height_tolerance),
      leg_peak_(kLegs, 0.0),
      leg_touchdowns_(kLegs, 0),
      leg_contact_(kLegs, 0.0),
      drive_(drive.MakeMetrics(drive_declared, commander.Window())),
      commander_(commander.MakeMetrics(commander_declared)) {}

double HexapodMetrics::Energy(const double* y) const {
  const double m = params_.body.mass;
  const double ixx = params_.Ixx(), izz = params_.Izz();
  const double u = y[at_.velocity[0]], v = y[at_.velocity[1]], w = y[at_.velocity[2]];
  const double p = y[at_.rates[0]], q = y[at_.rates[1]], r = y[at_.rates[2]];
  double energy = 0.5 * m * (u * u + v * v + w * w) +
                  0.5 * (ixx * p * p + ixx * q * q + izz * r * r) +
                  m * params_.gravity * y[at_.height];
  // The legs' share, at the joint rates the drive records (none recorded:
  // massless legs, whose share is none).
  if (!at_.joint_rates.empty()) {
    std::array<Eigen::Vector3d, kLegs> rates;
    for (std::size_t k = 0; k < at_.joint_rates.size(); ++k) {
      rates[k / 3][static_cast<Eigen::Index>(k % 3)] = y[at_.joint_rates[k]];
    }
    energy = legs_.AddJointKineticEnergy(rates, energy);
  }
  return drive_->AddStoredEnergy(energy, y);
}

void HexapodMetrics::OnTick(double t, const double* y, const sim::Event* events,
                            std::size_t event_count) {
  for (std::size_t e = 0; e < event_count; ++e) {
    switch (events[e].kind) {
      case sim::EventKind::kTouchdown:
        if (first_touchdown_ < 0) first_touchdown_ = events[e].time;
        ++leg_touchdowns_[static_cast<std::size_t>(events[e].leg - 1)];
        ++contact_changes_;
        CountChange(events[e].leg - 1, events[e].time);
        break;
      case sim::EventKind::kRelease:
      case sim::EventKind::kLiftOff:
        ++contact_changes_;
        CountChange(events[e].leg - 1, events[e].time);
        break;
      default:
        break;
    }
  }
  drive_->OnTick(t, y, events, event_count);
  commander_->OnTick(t, y, events, event_count);
  double total = 0.0;
  bool supported = false;
  for (std::size_t n = 0; n < kLegs; ++n) {
    const double up = -y[at_.force_z[n]];  // world z is down
    total += up;
    leg_peak_[n] = std::max(leg_peak_[n], up);
    leg_contact_[n] = y[at_.contact[n]];
    supported = supported || leg_contact_[n] > 0.5;
  }
  // No foot down after the first touchdown: the interval before counts.
  if (!first_ && first_touchdown_ >= 0.0 && first_touchdown_ < t && !supported) {
    unsupported_time_ += t - last_t_;
  }
  last_t_ = t;
  peak_force_ = std::max(peak_force_, total);
  lowest_height_ = std::min(lowest_height_, y[at_.height]);
  last_energy_ = Energy(y);
  if (first_) {
    initial_energy_ = last_energy_;
    first_ = false;
  }
  // The energy's rise over its running minimum, from the first touchdown on.
  if (first_touchdown_ >= 0.0) {
    if (energy_rise_ < 0.0) {
      lowest_energy_since_touchdown_ = last_energy_;
      energy_rise_ = 0.0;
    }
    lowest_energy_since_touchdown_ = std::min(lowest_energy_since_touchdown_, last_energy_);
    energy_rise_ = std::max(energy_rise_, last_energy_ - lowest_energy_since_touchdown_);
  }
  times_.push_back(t);
  heights_.push_back(y[at_.height]);
  rolls_.push_back(y[at_.roll]);
  final_pitch_ = y[at_.pitch];
}

void HexapodMetrics::CountChange(int leg, double t) {
  const auto n = static_cast<std::size_t>(leg);
  // The change kChatterChanges − 1 back is the one this one overwrites.
  constexpr int kRing = kChatterChanges - 1;
  double& slot = change_times_[n][static_cast<std::size_t>(changes_[n] % kRing)];
  if (changes_[n] >= kRing && t - slot < kChatterWindow) {
    if (chatter_moments_++ == 0) {
      chatter_leg_ = leg + 1;
      chatter_time_ = t;
    }
  }
  slot = t;
  ++changes_[n];
}

std::vector<std::string> HexapodMetrics::Warnings() const {
  std::vector<std::string> warnings;
  if (chatter_moments_ > 0) {
    warnings.push_back(
        FormatText("chatter: leg %d changed contact %d times within %g s at "
                   "t = %.4g s (%d such moments in the run)",
                   chatter_leg_, kChatterChanges, kChatterWindow, chatter_time_, chatter_moments_));
  }
  if (unsupported_time_ > 0.0) {
    warnings.push_back(
        FormatText("support lost: no foot on the ground for %.4g s after the "
                   "first touchdown",
                   unsupported_time_));
  }
  drive_->AppendWarnings(warnings);
  commander_->AppendWarnings(warnings);
  return warnings;
}

sim::RunMetrics HexapodMetrics::Finish() {
  sim::RunMetrics metrics = sim::RunMetrics::Rows(layout_, kLegs);
  const double final_height = heights_.empty() ? kNaN : heights_.back();
  // Settling: the first update after the last one outside the band.
  double settling = heights_.empty() ? kNaN : 0.0;
  for (std::size_t k = heights_.size(); k-- > 0;) {
    if (std::abs(heights_[k] - final_height) > tolerance_) {
      settling = k + 1 < times_.size() ? times_[k + 1] : kNaN;
      break;
    }
  }
  // Roll decay: the last quarter's largest |roll| over the largest after touchdown.
  double after = 0.0, late = 0.0;
  const std::size_t quarter = times_.size() - times_.size() / 4;
  for (std::size_t k = 0; k < times_.size(); ++k) {
    if (first_touchdown_ >= 0 && times_[k] >= first_touchdown_)
      after = std::max(after, std::abs(rolls_[k]));
    if (k >= quarter) late = std::max(late, std::abs(rolls_[k]));
  }
  const sim::SlotWriter row(metrics.run);
  row[at_.first_touchdown_time] = first_touchdown_ >= 0 ? first_touchdown_ : kNaN;
  row[at_.peak_vertical_force] = peak_force_;
  row[at_.lowest_height] = lowest_height_;
  row[at_.final_height] = final_height;
  row[at_.sag] = stance_height_ - final_height;
  row[at_.settling_time] = settling;
  row[at_.final_roll] = rolls_.empty() ? kNaN : rolls_.back();
  row[at_.final_pitch] = final_pitch_;
  row[at_.roll_decay_ratio] = after > 1e-12 ? late / after : kNaN;
  row[at_.contact_changes] = static_cast<double>(contact_changes_);
  row[at_.energy_dissipated] = initial_energy_ - last_energy_;
  row[at_.energy_rise] = energy_rise_ >= 0.0 ? energy_rise_ : kNaN;
  drive_->WriteRunMetrics(metrics.run);
  commander_->WriteRunMetrics(metrics.run);
  for (std::size_t n = 0; n < kLegs; ++n) {
    const sim::SlotWriter leg(metrics.items[n]);
    leg[at_.leg_peak_vertical_force] = leg_peak_[n];
    leg[at_.leg_touchdowns] = static_cast<double>(leg_touchdowns_[n]);
    leg[at_.leg_final_contact] = leg_contact_[n];
    drive_->WriteLegMetrics(static_cast<int>(n), metrics.items[n]);
    commander_->WriteLegMetrics(static_cast<int>(n), metrics.items[n]);
  }
  metrics.warnings = Warnings();
  return metrics;
}

}  // namespace aquasim::hexapod
