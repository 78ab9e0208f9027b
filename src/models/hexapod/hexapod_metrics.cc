// Drop-test metrics (see hexapod_metrics.h).
#include "models/hexapod/hexapod_metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <string>

#include "common/text_format.h"
#include "models/hexapod/hexapod_signals.h"
#include "models/hexapod/hexapod_state.h"
#include "sim/signal_layout.h"

namespace aquasim::hexapod {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The signals the drop-test metrics read themselves.
std::vector<std::string> RequiredSignals() {
  std::vector<std::string> names{"height", "roll", "pitch", "u", "v", "w", "p", "q", "r"};
  for (int n = 0; n < kLegs; ++n) {
    names.push_back(LegSignalName(n, "contact"));
    names.push_back(LegSignalName(n, "force_z"));
  }
  return names;
}

// The drop test's own columns and signals.
sim::MetricsLayout DropTestLayout() {
  return {{
              {"first_touchdown_time", "s", "time of the first touchdown", "no foot touched down"},
              {"peak_vertical_force", "N", "largest total upward ground force"},
              {"lowest_height", "m", "lowest height of the body centre"},
              {"final_height", "m", "height of the body centre at the end"},
              {"sag", "m", "drop-free stance height minus the final height"},
              {"settling_time", "s",
               "time after which the height stays within the tolerance of its final value"},
              {"final_roll", "rad", "roll at the end"},
              {"final_pitch", "rad", "pitch at the end"},
              {"roll_decay_ratio", "1",
               "largest |roll| in the last quarter over the largest after first touchdown",
               "no roll after the first touchdown (a level drop), or no touchdown"},
              {"contact_changes", "1", "touchdowns plus releases"},
              {"energy_dissipated", "J",
               "initial minus final total energy (kinetic, potential, springs)"},
              {"energy_rise", "J",
               "largest rise of the total energy above its lowest value since the first "
               "touchdown: in a passive robot (springs and dampers) the energy can only fall "
               "after touchdown, so a rise is energy the integration injected",
               "no foot touched down"},
          },
          "leg_metrics",
          "leg",
          {
              {"peak_vertical_force", "N", "largest upward ground force through this leg"},
              {"touchdowns", "1", "number of touchdowns"},
              {"final_contact", "1", "1 if the foot is on the ground at the end"},
          },
          RequiredSignals()};
}

}  // namespace

const sim::MetricsLayout& HexapodMetrics::Layout(const JointDrive& drive,
                                                 const Commander& commander) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<sim::MetricsLayout>> layouts;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& layout = layouts[drive.Kind() + " " + commander.Kind()];
  if (!layout) {
    layout = std::make_unique<sim::MetricsLayout>(DropTestLayout());
    drive.DeclareMetrics(*layout, commander.Window());
    commander.DeclareMetrics(*layout);
  }
  return *layout;
}

HexapodMetrics::HexapodMetrics(const std::vector<sim::Channel>& channels,
                               const HexapodParams& params, const JointDrive& drive,
                               const Commander& commander, double stance_height,
                               double height_tolerance)
    : params_(params),
      stance_height_(stance_height),
      tolerance_(height_tolerance),
      leg_peak_(kLegs, 0.0),
      leg_touchdowns_(kLegs, 0),
      leg_contact_(kLegs, 0.0),
      drive_(drive.MakeMetrics(channels, commander.Window())),
      commander_(commander.MakeMetrics(channels)) {
  const auto find = [&](const std::string& name) {
    return sim::RequireSignal(channels, name, "the drop-test metrics");
  };
  height_ = find("height");
  roll_ = find("roll");
  pitch_ = find("pitch");
  const char* velocity[3] = {"u", "v", "w"};
  const char* rates[3] = {"p", "q", "r"};
  for (int i = 0; i < 3; ++i) {
    velocity_[static_cast<std::size_t>(i)] = find(velocity[i]);
    rates_[static_cast<std::size_t>(i)] = find(rates[i]);
  }
  for (int n = 0; n < kLegs; ++n) {
    const auto leg = static_cast<std::size_t>(n);
    contact_[leg] = find(LegSignalName(n, "contact"));
    force_z_[leg] = find(LegSignalName(n, "force_z"));
  }
}

double HexapodMetrics::Energy(const double* y) const {
  const double m = params_.body.mass;
  const double ixx = params_.Ixx(), izz = params_.Izz();
  const double u = y[velocity_[0]], v = y[velocity_[1]], w = y[velocity_[2]];
  const double p = y[rates_[0]], q = y[rates_[1]], r = y[rates_[2]];
  const double energy = 0.5 * m * (u * u + v * v + w * w) +
                        0.5 * (ixx * p * p + ixx * q * q + izz * r * r) +
                        m * params_.gravity * y[height_];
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
    const double up = -y[force_z_[n]];  // world z is down
    total += up;
    leg_peak_[n] = std::max(leg_peak_[n], up);
    leg_contact_[n] = y[contact_[n]];
    supported = supported || leg_contact_[n] > 0.5;
  }
  // No foot down after the first touchdown: the interval before counts.
  if (!first_ && first_touchdown_ >= 0.0 && first_touchdown_ < t && !supported) {
    unsupported_time_ += t - last_t_;
  }
  last_t_ = t;
  peak_force_ = std::max(peak_force_, total);
  lowest_height_ = std::min(lowest_height_, y[height_]);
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
  heights_.push_back(y[height_]);
  rolls_.push_back(y[roll_]);
  final_pitch_ = y[pitch_];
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
  sim::RunMetrics metrics;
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
  metrics.run = {
      first_touchdown_ >= 0 ? first_touchdown_ : kNaN,
      peak_force_,
      lowest_height_,
      final_height,
      stance_height_ - final_height,
      settling,
      rolls_.empty() ? kNaN : rolls_.back(),
      final_pitch_,
      after > 1e-12 ? late / after : kNaN,
      static_cast<double>(contact_changes_),
      initial_energy_ - last_energy_,
      energy_rise_ >= 0.0 ? energy_rise_ : kNaN,
  };
  drive_->AppendRunMetrics(metrics.run);
  commander_->AppendRunMetrics(metrics.run);
  for (int n = 0; n < kLegs; ++n) {
    metrics.items.push_back({leg_peak_[static_cast<std::size_t>(n)],
                             static_cast<double>(leg_touchdowns_[static_cast<std::size_t>(n)]),
                             leg_contact_[static_cast<std::size_t>(n)]});
    drive_->AppendLegMetrics(n, metrics.items.back());
    commander_->AppendLegMetrics(n, metrics.items.back());
  }
  metrics.warnings = Warnings();
  return metrics;
}

}  // namespace aquasim::hexapod
