// Drop-test metrics (see hexapod_metrics.h).
#include "models/hexapod/hexapod_metrics.h"

#include <cmath>
#include <limits>
#include <string_view>

#include "models/hexapod/hexapod.h"

namespace aquasim::hexapod {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Output indices (Hexapod::OutputChannels order).
enum { kHeight = 3, kRoll = 4, kPitch = 5, kU = 7, kP = 10, kLeg0 = 13, kPerLeg = 13 };

}  // namespace

const sim::MetricsLayout& HexapodMetrics::Layout(bool servo) {
  static const sim::MetricsLayout springs{
      {
          {"first_touchdown_time", "s", "time of the first touchdown"},
          {"peak_vertical_force", "N", "largest total upward ground force"},
          {"lowest_height", "m", "lowest height of the body centre"},
          {"final_height", "m", "height of the body centre at the end"},
          {"sag", "m", "drop-free stance height minus the final height"},
          {"settling_time", "s",
           "time after which the height stays within the tolerance of its final value"},
          {"final_roll", "rad", "roll at the end"},
          {"final_pitch", "rad", "pitch at the end"},
          {"roll_decay_ratio", "1",
           "largest |roll| in the last quarter over the largest after first touchdown"},
          {"contact_changes", "1", "touchdowns plus releases"},
          {"energy_dissipated", "J",
           "initial minus final total energy (kinetic, potential, springs)"},
      },
      "leg_metrics",
      "leg",
      {
          {"peak_vertical_force", "N", "largest upward ground force through this leg"},
          {"touchdowns", "1", "number of touchdowns"},
          {"final_contact", "1", "1 if the foot is on the ground at the end"},
      }};
  static const sim::MetricsLayout servos = [] {
    sim::MetricsLayout layout = springs;
    layout.run.push_back({"peak_current", "A", "largest |I_a| of the 18 joint motors"});
    layout.run.push_back({"peak_source_voltage", "V", "largest |V_s| of the 18 drivers"});
    layout.run.push_back(
        {"clipped_fraction", "1", "fraction of driver updates with the driver at its clip"});
    layout.run.push_back({"counter_overflows", "1", "pulse counter overflow events"});
    layout.run.push_back(
        {"tracking_rms", "rad", "RMS of ordered - actual joint angle over joints and updates"});
    layout.run.push_back({"tracking_max", "rad", "largest |ordered - actual joint angle|"});
    return layout;
  }();
  return servo ? servos : springs;
}

HexapodMetrics::HexapodMetrics(const Hexapod& model, double height_tolerance)
    : params_(model.params()),
      stance_height_(-model.TouchingBodyZ()),
      tolerance_(height_tolerance),
      leg_peak_(Hexapod::kLegs, 0.0),
      leg_touchdowns_(Hexapod::kLegs, 0),
      leg_contact_(Hexapod::kLegs, 0.0),
      servo_(std::holds_alternative<ServoJoints>(params_.joints)) {
  if (servo_) voltage_limit_ = std::get<ServoJoints>(params_.joints).voltage_limit;
}

double HexapodMetrics::Energy(const double* y) const {
  const double m = params_.body.mass;
  const double ixx = params_.Ixx(), izz = params_.Izz();
  double energy =
      0.5 * m * (y[kU] * y[kU] + y[kU + 1] * y[kU + 1] + y[kU + 2] * y[kU + 2]) +
      0.5 * (ixx * y[kP] * y[kP] + ixx * y[kP + 1] * y[kP + 1] + izz * y[kP + 2] * y[kP + 2]) +
      m * params_.gravity * y[kHeight];
  const auto* springs = std::get_if<SpringDamperJoints>(&params_.joints);
  if (springs == nullptr) return energy;  // servos store no energy
  const double defaults[3] = {params_.legs.theta1_deg * units::kRadPerDeg,
                              params_.legs.theta2_deg * units::kRadPerDeg,
                              params_.legs.theta3_deg * units::kRadPerDeg};
  for (int n = 0; n < Hexapod::kLegs; ++n) {
    const double* leg = y + kLeg0 + kPerLeg * n;
    if (leg[0] < 0.5) continue;
    for (int j = 0; j < 3; ++j) {
      const double d = leg[7 + j] - defaults[j];
      energy += 0.5 * springs->stiffness * d * d;
    }
  }
  return energy;
}

void HexapodMetrics::OnTick(double t, const double* y, const sim::Event* events,
                            std::size_t event_count) {
  for (std::size_t e = 0; e < event_count; ++e) {
    const std::string_view kind = events[e].kind;
    if (kind == "touchdown") {
      if (first_touchdown_ < 0) first_touchdown_ = events[e].time;
      ++leg_touchdowns_[static_cast<std::size_t>(events[e].index - 1)];
      ++contact_changes_;
    } else if (kind == "release") {
      ++contact_changes_;
    } else if (kind == "counter_overflow") {
      ++overflows_;
    }
  }
  if (servo_) {
    // Servo channels after the 91 of the spring-damper model: per leg and
    // joint, ordered angle, count, V_s, I_a, motor torque.
    const double* servo = y + kLeg0 + kPerLeg * Hexapod::kLegs;
    for (int n = 0; n < Hexapod::kLegs; ++n) {
      const double* leg = y + kLeg0 + kPerLeg * n;
      for (int j = 0; j < 3; ++j) {
        const double* s = servo + 15 * n + 5 * j;
        const double error = s[0] - leg[7 + j];
        tracking_max_ = std::max(tracking_max_, std::abs(error));
        tracking_squares_ += error * error;
        peak_voltage_ = std::max(peak_voltage_, std::abs(s[2]));
        peak_current_ = std::max(peak_current_, std::abs(s[3]));
        ++driver_updates_;
        if (std::abs(s[2]) >= voltage_limit_) ++clipped_updates_;
      }
    }
  }
  double total = 0.0;
  for (int n = 0; n < Hexapod::kLegs; ++n) {
    const double* leg = y + kLeg0 + kPerLeg * n;
    const double up = -leg[6];  // world z is down
    total += up;
    leg_peak_[static_cast<std::size_t>(n)] = std::max(leg_peak_[static_cast<std::size_t>(n)], up);
    leg_contact_[static_cast<std::size_t>(n)] = leg[0];
  }
  peak_force_ = std::max(peak_force_, total);
  lowest_height_ = std::min(lowest_height_, y[kHeight]);
  last_energy_ = Energy(y);
  if (first_) {
    initial_energy_ = last_energy_;
    first_ = false;
  }
  times_.push_back(t);
  heights_.push_back(y[kHeight]);
  rolls_.push_back(y[kRoll]);
  final_pitch_ = y[kPitch];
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
  };
  if (servo_) {
    const double updates = static_cast<double>(std::max<long long>(driver_updates_, 1));
    metrics.run.insert(
        metrics.run.end(),
        {peak_current_, peak_voltage_, static_cast<double>(clipped_updates_) / updates,
         static_cast<double>(overflows_), std::sqrt(tracking_squares_ / updates), tracking_max_});
  }
  for (int n = 0; n < Hexapod::kLegs; ++n) {
    metrics.items.push_back({leg_peak_[static_cast<std::size_t>(n)],
                             static_cast<double>(leg_touchdowns_[static_cast<std::size_t>(n)]),
                             leg_contact_[static_cast<std::size_t>(n)]});
  }
  return metrics;
}

}  // namespace aquasim::hexapod
