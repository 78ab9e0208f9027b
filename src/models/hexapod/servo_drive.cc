// The servo joints of the hexapod (see servo_drive.h).
#include "models/hexapod/servo_drive.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/text_format.h"
#include "models/hexapod/energy_balance.h"
#include "models/hexapod/hexapod_signals.h"

namespace aquasim::hexapod {
namespace {

// The servos' part of the drop-test metrics (see ServoDrive::DeclareMetrics).
class ServoDriverMetrics final : public PartMetrics {
 public:
  // Drivers at their clip in more than this fraction of their updates: a
  // warning (the legs lag their orders, the tracking is the motors').
  static constexpr double kClipWarning = 0.01;
  ServoDriverMetrics(const std::vector<sim::Channel>& channels, const ServoDriveParams& joints,
                     const MetricsWindow& window)
      : voltage_limit_(joints.voltage_limit),
        window_(window),
        energy_(channels, joints, "the servos' energy balance") {
    for (int n = 0; n < kLegs; ++n) {
      for (int j = 0; j < 3; ++j) {
        const auto k = static_cast<std::size_t>(3 * n + j);
        const std::string joint = std::to_string(j + 1);
        const auto find = [&](const char* what) {
          return sim::RequireSignal(channels, LegSignalName(n, what + joint), "servo metrics");
        };
        theta_[k] = find("theta");
        ordered_[k] = find("ordered");
        voltage_[k] = find("voltage");
        current_[k] = find("current");
      }
    }
  }
  void OnTick(double t, const double* y, const sim::Event* events,
              std::size_t event_count) override {
    // The energy over the window: each update after its start for the
    // interval before it.
    if (ticks_ > 0 && t > window_.start) energy_.Add(y, t - last_t_);
    last_t_ = t;
    ++ticks_;
    for (std::size_t e = 0; e < event_count; ++e) {
      if (events[e].kind == sim::EventKind::kCounterOverflow) ++overflows_;
    }
    for (std::size_t k = 0; k < 3 * kLegs; ++k) {
      const double error = y[ordered_[k]] - y[theta_[k]];
      tracking_max_ = std::max(tracking_max_, std::abs(error));
      tracking_squares_ += error * error;
      peak_voltage_ = std::max(peak_voltage_, std::abs(y[voltage_[k]]));
      peak_current_ = std::max(peak_current_, std::abs(y[current_[k]]));
      ++driver_updates_;
      if (std::abs(y[voltage_[k]]) >= voltage_limit_) ++clipped_updates_;
    }
  }
  void AppendRunMetrics(std::vector<double>& run) const override {
    const double updates = static_cast<double>(std::max<long long>(driver_updates_, 1));
    run.insert(
        run.end(),
        {peak_current_, peak_voltage_, static_cast<double>(clipped_updates_) / updates,
         static_cast<double>(overflows_), std::sqrt(tracking_squares_ / updates), tracking_max_});
    run.push_back(energy_.electrical_energy());
    energy_.AppendLines(run);
  }
  void AppendWarnings(std::vector<std::string>& warnings) const override {
    const double fraction =
        static_cast<double>(clipped_updates_) / static_cast<double>(std::max(driver_updates_, 1LL));
    if (fraction > kClipWarning) {
      warnings.push_back(
          FormatText("clipping: the drivers were at their %g V clip in %.3g %% of "
                     "their updates (more than %g %%)",
                     voltage_limit_, 100.0 * fraction, 100.0 * kClipWarning));
    }
    if (overflows_ > 0) {
      warnings.push_back(
          FormatText("counter overflow: %d pulse counters ran out of range", overflows_));
    }
    energy_.AppendWarnings(warnings, window_.label);
  }

 private:
  double voltage_limit_;
  MetricsWindow window_;
  EnergyBalance energy_;
  double last_t_ = 0.0;
  long long ticks_ = 0;
  std::array<int, 3 * kLegs> theta_{}, ordered_{}, voltage_{}, current_{};
  double peak_current_ = 0.0, peak_voltage_ = 0.0, tracking_max_ = 0.0, tracking_squares_ = 0.0;
  long long driver_updates_ = 0, clipped_updates_ = 0;
  int overflows_ = 0;
};

// With rotor inertia: the servos' metrics and the rotors'.
class RotorDriverMetrics final : public PartMetrics {
 public:
  RotorDriverMetrics(const std::vector<sim::Channel>& channels, const ServoDriveParams& joints,
                     const MetricsWindow& window)
      : servos_(channels, joints, window),
        impact_energy_(sim::RequireSignal(channels, "impact_energy", "rotor metrics")) {
    for (int n = 0; n < kLegs; ++n) {
      for (int j = 0; j < 3; ++j) {
        inertial_[static_cast<std::size_t>(3 * n + j)] = sim::RequireSignal(
            channels, LegSignalName(n, "inertial_torque" + std::to_string(j + 1)), "rotor metrics");
      }
    }
  }
  void OnTick(double t, const double* y, const sim::Event* events, std::size_t count) override {
    servos_.OnTick(t, y, events, count);
    impact_energy_value_ = y[impact_energy_];
    for (const int k : inertial_) peak_inertial_ = std::max(peak_inertial_, std::abs(y[k]));
  }
  void AppendRunMetrics(std::vector<double>& run) const override {
    servos_.AppendRunMetrics(run);
    run.insert(run.end(), {impact_energy_value_, peak_inertial_});
  }
  void AppendWarnings(std::vector<std::string>& warnings) const override {
    servos_.AppendWarnings(warnings);
  }

 private:
  ServoDriverMetrics servos_;
  int impact_energy_;
  std::array<int, 3 * kLegs> inertial_{};
  double impact_energy_value_ = 0.0, peak_inertial_ = 0.0;
};

}  // namespace

ServoDrive::ServoDrive(const ServoDriveParams& joints, double update_period)
    : joints_(joints),
      update_period_(update_period),
      updates_per_sample_(std::llround(joints.control_period / update_period)),
      types_{ServoActuator(joints, 0), ServoActuator(joints, 1), ServoActuator(joints, 2)} {}

std::vector<int> ServoDrive::DeclareSignals(sim::SignalLayout& layout) const {
  std::vector<int> at;
  for (int n = 1; n <= kLegs; ++n) {
    const std::string leg = "leg" + std::to_string(n);
    for (int j = 1; j <= 3; ++j) {
      const std::string k = std::to_string(j);
      at.push_back(layout.Add(leg + "_ordered" + k, "rad", "ordered joint angle"));
      at.push_back(layout.Add(leg + "_count" + k, "1", "pulse counter count (pulses, saturated)"));
      at.push_back(
          layout.Add(leg + "_voltage" + k, "V", "driver output V_s (held over the update)"));
      at.push_back(layout.Add(leg + "_current" + k, "A", "armature current I_a"));
      at.push_back(layout.Add(leg + "_motor_torque" + k, "N*m",
                              "developed torque K_t*I_a at the harmonic gear's output"));
      at.push_back(layout.Add(leg + "_rate" + k, "rad/s",
                              "joint rate the driver saw at the update (pinned: from the body; "
                              "free: the orders', slower where the driver clips; with rotor "
                              "inertia the rotor's, reflected to the joint)"));
      if (!joints_.rotor_inertia) continue;
      at.push_back(layout.Add(leg + "_inertial_torque" + k, "N*m",
                              "the rotor's inertial torque I*theta_ddot at the joint"));
    }
  }
  if (joints_.rotor_inertia) {
    at.push_back(layout.Add("impact_energy", "J",
                            "kinetic energy the touchdowns' plastic impacts absorbed so far"));
  }
  return at;
}

std::optional<Eigen::Vector3d> ServoDrive::RotorInertias() const {
  if (!joints_.rotor_inertia) return std::nullopt;
  return Eigen::Vector3d(joints_.JointRotorInertia(0), joints_.JointRotorInertia(1),
                         joints_.JointRotorInertia(2));
}

void ServoDrive::WriteSignals(double, const LegOrders& orders, const HexapodState& state,
                              const std::vector<int>& at, double* y) const {
  const auto& servos = state.drive.controllers.As<ServoDriveState>().servos;
  std::size_t i = 0;
  for (int n = 0; n < kLegs; ++n) {
    const auto leg = static_cast<std::size_t>(n);
    const Eigen::Vector3d& ordered = orders[leg];
    for (int j = 0; j < 3; ++j) {
      const ServoState& servo = servos[static_cast<std::size_t>(3 * n + j)];
      // The current and torque at the update's joint rate (with the driver
      // sampled at this update, the saved current; between its samples,
      // the held V_s against the joint's rate now).
      const double rate = state.legs[leg].rates[j];
      const double current = types_[static_cast<std::size_t>(j)].Current(servo, rate);
      y[at[i++]] = ordered[j];
      y[at[i++]] = servo.count;
      y[at[i++]] = servo.source_voltage;
      y[at[i++]] = current;
      y[at[i++]] = current * joints_.Joint(j).motor.torque_constant;
      y[at[i++]] = rate;
      if (!joints_.rotor_inertia) continue;
      y[at[i++]] = joints_.JointRotorInertia(j) * state.rotors.acceleration[leg][j];
    }
  }
  if (joints_.rotor_inertia) y[at[i++]] = state.rotors.impact_energy;
}

bool ServoDrive::BeginUpdate(double t, DriveState& drive) const {
  const long long update = std::llround(t / update_period_);
  drive.sampling = update % updates_per_sample_ == 0;
  return drive.sampling;  // V_s changes
}

Eigen::Vector3d ServoDrive::UpdateFree(int leg, double t, const Eigen::Vector3d& rates,
                                       const Eigen::Vector3d& lag, DriveState& drive,
                                       std::vector<sim::Event>& events) const {
  if (!drive.sampling) return rates;
  const auto k = static_cast<std::size_t>(3 * leg);
  auto& servos = drive.controllers.As<ServoDriveState>().servos;
  const Eigen::Vector3d turned =
      ServoActuator::FollowLeg(types_, {&servos[k], &servos[k + 1], &servos[k + 2]}, rates, lag);
  for (int j = 0; j < 3; ++j) {
    // A joint lagging far enough runs its counter out of range.
    const ServoState& servo = servos[k + static_cast<std::size_t>(j)];
    CountOverflow(leg, j, t, std::abs(servo.raw_count) > joints_.counter_limit, servo, drive,
                  events);
  }
  return turned;
}

void ServoDrive::CountOverflow(int leg, int j, double t, bool overflow, const ServoState& servo,
                               DriveState& drive, std::vector<sim::Event>& events) const {
  const auto k = static_cast<std::size_t>(3 * leg + j);
  auto& overflowed = drive.controllers.As<ServoDriveState>().overflowed;
  if (overflow && !overflowed[k]) {
    events.push_back(sim::Event::CounterOverflow(t, leg + 1, j + 1, servo.raw_count));
    if (joints_.overflow_fails && !drive.failure) {
      char buffer[160];
      std::snprintf(buffer, sizeof(buffer),
                    "leg %d joint %d: pulse counter overflow (%.0f pulses, range +-%.0f) at "
                    "t = %.6g s",
                    leg + 1, j + 1, servo.raw_count, joints_.counter_limit, t);
      drive.failure = buffer;
    }
  }
  overflowed[k] = overflow;
}

void ServoDrive::UpdatePinned(int leg, double t, const Eigen::Vector3d& ordered,
                              const PinnedLeg& pinned, DriveState& drive,
                              std::vector<sim::Event>& events) const {
  if (!drive.sampling) return;  // between the drivers' samples V_s is held
  auto& servos = drive.controllers.As<ServoDriveState>().servos;
  for (int j = 0; j < 3; ++j) {
    ServoState& servo = servos[static_cast<std::size_t>(3 * leg + j)];
    const bool overflow = types_[static_cast<std::size_t>(j)].Tick(
        servo, ordered[j], pinned.theta[j], pinned.rates[j]);
    CountOverflow(leg, j, t, overflow, servo, drive, events);
  }
}

Eigen::Vector3d ServoDrive::Torques(int leg, const PinnedLeg& pinned,
                                    const DriveState& drive) const {
  const auto& servos = drive.controllers.As<ServoDriveState>().servos;
  Eigen::Vector3d torque;
  for (int j = 0; j < 3; ++j) {
    torque[j] = types_[static_cast<std::size_t>(j)].JointTorque(
        servos[static_cast<std::size_t>(3 * leg + j)], pinned.rates[j]);
  }
  return torque;
}

Eigen::Vector3d ServoDrive::RateSensitivity(int, const PinnedLeg& pinned, const DriveState&) const {
  Eigen::Vector3d slope;
  for (int j = 0; j < 3; ++j) {
    slope[j] = types_[static_cast<std::size_t>(j)].TorqueRateSlope(pinned.rates[j]);
  }
  return slope;
}

void ServoDrive::DeclareMetrics(sim::MetricsLayout& layout, const MetricsWindow& window) const {
  layout.run.push_back({"peak_current", "A", "largest |I_a| of the 18 joint motors"});
  layout.run.push_back({"peak_source_voltage", "V", "largest |V_s| of the 18 drivers"});
  layout.run.push_back(
      {"clipped_fraction", "1", "fraction of driver updates with the driver at its clip"});
  layout.run.push_back({"counter_overflows", "1", "pulse counter overflow events"});
  layout.run.push_back(
      {"tracking_rms", "rad", "RMS of ordered - actual joint angle over joints and updates"});
  layout.run.push_back({"tracking_max", "rad", "largest |ordered - actual joint angle|"});
  for (int n = 0; n < kLegs; ++n) {
    for (const char* what : {"theta", "ordered", "voltage", "current"}) {
      for (int j = 1; j <= 3; ++j)
        layout.signals.push_back(LegSignalName(n, what + std::to_string(j)));
    }
  }
  layout.run.push_back(
      {"electrical_energy", "J",
       "energy the 18 drivers delivered " + window.label + ", integral of sum V_s*I_a"});
  EnergyBalance::Declare(layout, joints_.rotor_inertia.has_value(), window.label);
  if (!joints_.rotor_inertia) return;
  layout.run.push_back(
      {"impact_energy", "J", "kinetic energy absorbed by the touchdowns' plastic impacts"});
  layout.run.push_back(
      {"peak_inertial_torque", "N*m", "largest |I*theta_ddot| of the 18 rotors at the joints"});
  layout.signals.push_back("impact_energy");
  for (int n = 0; n < kLegs; ++n) {
    for (int j = 1; j <= 3; ++j) {
      layout.signals.push_back(LegSignalName(n, "inertial_torque" + std::to_string(j)));
    }
  }
}

std::unique_ptr<PartMetrics> ServoDrive::MakeMetrics(const std::vector<sim::Channel>& channels,
                                                     const MetricsWindow& window) const {
  if (joints_.rotor_inertia) {
    return std::make_unique<RotorDriverMetrics>(channels, joints_, window);
  }
  return std::make_unique<ServoDriverMetrics>(channels, joints_, window);
}

JointLimits ServoDrive::Limits() const {
  JointLimits limits;
  for (int j = 0; j < 3; ++j) {
    const auto k = static_cast<std::size_t>(j);
    limits.min_angle_deg[k] = joints_.Joint(j).min_angle_deg;
    limits.max_angle_deg[k] = joints_.Joint(j).max_angle_deg;
    limits.top_rate[j] = types_[k].TopRate(1.0);
  }
  limits.top_rate_basis = FormatText("its motor unloaded at the %g V clip, against its friction",
                                     joints_.voltage_limit);
  return limits;
}

}  // namespace aquasim::hexapod
