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

// Where the servos' signals are, per joint at 3·leg + j.
struct ServoSignals {
  std::array<int, kJoints> ordered{}, count{}, voltage{}, current{}, motor_torque{}, rate{};
  std::array<int, kJoints> inertial_torque{};  // with rotor inertia
  int impact_energy = -1;                      // with rotor inertia
};

// What declaring the servos' metrics got: their slots, and the signals
// they read (per joint at 3·leg + j).
struct ServoMetricsDeclared {
  sim::MetricSlot peak_current, peak_source_voltage, clipped_fraction, counter_overflows,
      tracking_rms, tracking_max, impact_energy, peak_inertial_torque;
  EnergyBalance::Declared energy;
  std::array<int, kJoints> theta{}, ordered{}, voltage{}, current{}, inertial{};
  int impact_energy_signal = -1;
};

// The servos' part of the drop-test metrics (see ServoDrive::DeclareMetrics).
class ServoDriverMetrics final : public PartMetrics {
 public:
  // Drivers at their clip in more than this fraction of their updates: a
  // warning (the legs lag their orders, the tracking is the motors').
  static constexpr double kClipWarning = 0.01;
  ServoDriverMetrics(const ServoMetricsDeclared& declared, const ServoDriveParams& joints,
                     const MetricsWindow& window)
      : at_(declared),
        voltage_limit_(joints.voltage_limit),
        window_(window),
        energy_(declared.energy, joints) {}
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
    for (std::size_t k = 0; k < kJoints; ++k) {
      const double error = y[at_.ordered[k]] - y[at_.theta[k]];
      tracking_max_ = std::max(tracking_max_, std::abs(error));
      tracking_squares_ += error * error;
      peak_voltage_ = std::max(peak_voltage_, std::abs(y[at_.voltage[k]]));
      peak_current_ = std::max(peak_current_, std::abs(y[at_.current[k]]));
      ++driver_updates_;
      if (std::abs(y[at_.voltage[k]]) >= voltage_limit_) ++clipped_updates_;
    }
  }
  void WriteRunMetrics(std::vector<double>& run) const override {
    const double updates = static_cast<double>(std::max<long long>(driver_updates_, 1));
    const sim::SlotWriter row(run);
    row[at_.peak_current] = peak_current_;
    row[at_.peak_source_voltage] = peak_voltage_;
    row[at_.clipped_fraction] = static_cast<double>(clipped_updates_) / updates;
    row[at_.counter_overflows] = static_cast<double>(overflows_);
    row[at_.tracking_rms] = std::sqrt(tracking_squares_ / updates);
    row[at_.tracking_max] = tracking_max_;
    energy_.WriteLines(run);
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
  ServoMetricsDeclared at_;
  double voltage_limit_;
  MetricsWindow window_;
  EnergyBalance energy_;
  double last_t_ = 0.0;
  long long ticks_ = 0;
  double peak_current_ = 0.0, peak_voltage_ = 0.0, tracking_max_ = 0.0, tracking_squares_ = 0.0;
  long long driver_updates_ = 0, clipped_updates_ = 0;
  int overflows_ = 0;
};

// With rotor inertia: the servos' metrics and the rotors'.
class RotorDriverMetrics final : public PartMetrics {
 public:
  RotorDriverMetrics(const ServoMetricsDeclared& declared, const ServoDriveParams& joints,
                     const MetricsWindow& window)
      : at_(declared), servos_(declared, joints, window) {}
  void OnTick(double t, const double* y, const sim::Event* events, std::size_t count) override {
    servos_.OnTick(t, y, events, count);
    impact_energy_value_ = y[at_.impact_energy_signal];
    for (const int k : at_.inertial) peak_inertial_ = std::max(peak_inertial_, std::abs(y[k]));
  }
  void WriteRunMetrics(std::vector<double>& run) const override {
    servos_.WriteRunMetrics(run);
    const sim::SlotWriter row(run);
    row[at_.impact_energy] = impact_energy_value_;
    row[at_.peak_inertial_torque] = peak_inertial_;
  }
  void AppendWarnings(std::vector<std::string>& warnings) const override {
    servos_.AppendWarnings(warnings);
  }

 private:
  ServoMetricsDeclared at_;
  ServoDriverMetrics servos_;
  double impact_energy_value_ = 0.0, peak_inertial_ = 0.0;
};

// The signals the servos' metrics read, resolved in `channels`.
void ReadServoSignals(const std::vector<sim::Channel>& channels, sim::MetricsLayout& layout,
                      bool rotors, ServoMetricsDeclared& d) {
  for (int n = 0; n < kLegs; ++n) {
    for (int j = 0; j < 3; ++j) {
      const auto k = static_cast<std::size_t>(3 * n + j);
      const std::string joint = std::to_string(j + 1);
      const auto read = [&](const char* what) {
        return sim::ReadSignal(channels, layout, LegSignalName(n, what + joint), "servo metrics");
      };
      d.theta[k] = read("theta");
      d.ordered[k] = read("ordered");
      d.voltage[k] = read("voltage");
      d.current[k] = read("current");
      if (rotors) d.inertial[k] = read("inertial_torque");
    }
  }
  if (rotors) {
    d.impact_energy_signal = sim::ReadSignal(channels, layout, "impact_energy", "rotor metrics");
  }
}

}  // namespace

ServoDrive::ServoDrive(const ServoDriveParams& joints, double update_period)
    : joints_(joints),
      update_period_(update_period),
      updates_per_sample_(std::llround(joints.control_period / update_period)),
      types_{ServoActuator(joints, 0), ServoActuator(joints, 1), ServoActuator(joints, 2)} {}

sim::PartState ServoDrive::DeclareSignals(sim::SignalLayout& layout) const {
  ServoSignals at;
  for (int n = 1; n <= kLegs; ++n) {
    const std::string leg = "leg" + std::to_string(n);
    for (int j = 1; j <= 3; ++j) {
      const std::string k = std::to_string(j);
      const auto i = static_cast<std::size_t>(3 * (n - 1) + (j - 1));
      at.ordered[i] = layout.Add(leg + "_ordered" + k, "rad", "ordered joint angle");
      at.count[i] = layout.Add(leg + "_count" + k, "1", "pulse counter count (pulses, saturated)");
      at.voltage[i] =
          layout.Add(leg + "_voltage" + k, "V", "driver output V_s (held over the update)");
      at.current[i] = layout.Add(leg + "_current" + k, "A", "armature current I_a");
      at.motor_torque[i] = layout.Add(leg + "_motor_torque" + k, "N*m",
                                      "developed torque K_t*I_a at the harmonic gear's output");
      at.rate[i] = layout.Add(leg + "_rate" + k, "rad/s",
                              "joint rate the driver saw at the update (pinned: from the body; "
                              "free: the orders', slower where the driver clips; with rotor "
                              "inertia the rotor's, reflected to the joint)");
      if (!joints_.rotor_inertia) continue;
      at.inertial_torque[i] = layout.Add(leg + "_inertial_torque" + k, "N*m",
                                         "the rotor's inertial torque I*theta_ddot at the joint");
    }
  }
  if (joints_.rotor_inertia) {
    at.impact_energy = layout.Add("impact_energy", "J",
                                  "kinetic energy the touchdowns' plastic impacts absorbed so far");
  }
  return sim::PartState::Of(at);
}

std::optional<Eigen::Vector3d> ServoDrive::RotorInertias() const {
  if (!joints_.rotor_inertia) return std::nullopt;
  return Eigen::Vector3d(joints_.JointRotorInertia(0), joints_.JointRotorInertia(1),
                         joints_.JointRotorInertia(2));
}

void ServoDrive::WriteSignals(double, const LegOrders& orders, const HexapodState& state,
                              const sim::PartState& signals, double* y) const {
  const ServoSignals& at = signals.As<ServoSignals>();
  const auto& servos = state.drive.controllers.As<ServoDriveState>().servos;
  for (int n = 0; n < kLegs; ++n) {
    const auto leg = static_cast<std::size_t>(n);
    const Eigen::Vector3d& ordered = orders[leg];
    for (int j = 0; j < 3; ++j) {
      const auto i = static_cast<std::size_t>(3 * n + j);
      const ServoState& servo = servos[i];
      // The current and torque at the update's joint rate (with the driver
      // sampled at this update, the saved current; between its samples,
      // the held V_s against the joint's rate now).
      const double rate = state.legs[leg].rates[j];
      const double current = types_[static_cast<std::size_t>(j)].Current(servo, rate);
      y[at.ordered[i]] = ordered[j];
      y[at.count[i]] = servo.count;
      y[at.voltage[i]] = servo.source_voltage;
      y[at.current[i]] = current;
      y[at.motor_torque[i]] = current * joints_.Joint(j).motor.torque_constant;
      y[at.rate[i]] = rate;
      if (!joints_.rotor_inertia) continue;
      y[at.inertial_torque[i]] = joints_.JointRotorInertia(j) * state.rotors.acceleration[leg][j];
    }
  }
  if (joints_.rotor_inertia) y[at.impact_energy] = state.rotors.impact_energy;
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

sim::PartState ServoDrive::DeclareMetrics(const std::vector<sim::Channel>& channels,
                                          sim::MetricsLayout& layout,
                                          const std::string& window_label) const {
  ServoMetricsDeclared d;
  d.peak_current = layout.AddRun({"peak_current", "A", "largest |I_a| of the 18 joint motors"});
  d.peak_source_voltage =
      layout.AddRun({"peak_source_voltage", "V", "largest |V_s| of the 18 drivers"});
  d.clipped_fraction = layout.AddRun(
      {"clipped_fraction", "1", "fraction of driver updates with the driver at its clip"});
  d.counter_overflows = layout.AddRun({"counter_overflows", "1", "pulse counter overflow events"});
  d.tracking_rms = layout.AddRun(
      {"tracking_rms", "rad", "RMS of ordered - actual joint angle over joints and updates"});
  d.tracking_max = layout.AddRun({"tracking_max", "rad", "largest |ordered - actual joint angle|"});
  const bool rotors = joints_.rotor_inertia.has_value();
  ReadServoSignals(channels, layout, rotors, d);
  d.energy = EnergyBalance::Declare(channels, layout, rotors, window_label);
  if (rotors) {
    d.impact_energy = layout.AddRun(
        {"impact_energy", "J", "kinetic energy absorbed by the touchdowns' plastic impacts"});
    d.peak_inertial_torque = layout.AddRun(
        {"peak_inertial_torque", "N*m", "largest |I*theta_ddot| of the 18 rotors at the joints"});
  }
  return sim::PartState::Of(d);
}

std::unique_ptr<PartMetrics> ServoDrive::MakeMetrics(const sim::PartState& declared,
                                                     const MetricsWindow& window) const {
  const auto& d = declared.As<ServoMetricsDeclared>();
  if (joints_.rotor_inertia) return std::make_unique<RotorDriverMetrics>(d, joints_, window);
  return std::make_unique<ServoDriverMetrics>(d, joints_, window);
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
