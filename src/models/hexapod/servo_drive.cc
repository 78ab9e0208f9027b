// The servo joints of the hexapod (see servo_drive.h).
#include "models/hexapod/servo_drive.h"

#include <cmath>
#include <cstdio>

namespace aquasim::hexapod {

ServoDrive::ServoDrive(const ServoJoints& joints, double update_period)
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
    }
  }
  return at;
}

void ServoDrive::WriteSignals(double t, const Commander& commander, const HexapodState& state,
                              const std::vector<int>& at, double* y) const {
  std::size_t i = 0;
  for (int n = 0; n < kLegs; ++n) {
    const Eigen::Vector3d ordered = commander.Orders(n, t);
    for (int j = 0; j < 3; ++j) {
      const ServoState& servo = state.drive.servos[static_cast<std::size_t>(3 * n + j)];
      // The current and torque at the tick's joint rate (the saved current).
      y[at[i++]] = ordered[j];
      y[at[i++]] = servo.count;
      y[at[i++]] = servo.source_voltage;
      y[at[i++]] = servo.saved_current;
      y[at[i++]] = servo.saved_current * joints_.Joint(j).motor.torque_constant;
    }
  }
}

bool ServoDrive::BeginUpdate(double t, DriveState& drive) const {
  const long long update = std::llround(t / update_period_);
  drive.sampling = update % updates_per_sample_ == 0;
  return drive.sampling;  // V_s changes
}

void ServoDrive::UpdateFree(int leg, double t, const Commander& commander,
                            DriveState& drive) const {
  if (!drive.sampling) return;
  const Eigen::Vector3d rates = commander.OrderRates(leg, t);
  for (int j = 0; j < 3; ++j) {
    const auto k = static_cast<std::size_t>(3 * leg + j);
    types_[static_cast<std::size_t>(j)].Follow(drive.servos[k], rates[j]);
    drive.overflowed[k] = false;
  }
}

void ServoDrive::UpdatePinned(int leg, double t, const Commander& commander,
                              const PinnedLeg& pinned, DriveState& drive,
                              std::vector<sim::Event>& events) const {
  if (!drive.sampling) return;  // between the drivers' samples V_s is held
  const Eigen::Vector3d ordered = commander.Orders(leg, t);
  for (int j = 0; j < 3; ++j) {
    const auto k = static_cast<std::size_t>(3 * leg + j);
    ServoState& servo = drive.servos[k];
    const bool overflow = types_[static_cast<std::size_t>(j)].Tick(
        servo, ordered[j], pinned.theta[j], pinned.rates[j]);
    if (overflow && !drive.overflowed[k]) {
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
    drive.overflowed[k] = overflow;
  }
}

Eigen::Vector3d ServoDrive::Torques(int leg, const PinnedLeg& pinned,
                                    const DriveState& drive) const {
  Eigen::Vector3d torque;
  for (int j = 0; j < 3; ++j) {
    torque[j] = types_[static_cast<std::size_t>(j)].JointTorque(
        drive.servos[static_cast<std::size_t>(3 * leg + j)], pinned.rates[j]);
  }
  return torque;
}

}  // namespace aquasim::hexapod
