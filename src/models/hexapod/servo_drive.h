// The thesis's joint actuator in all 18 joints (Chapter VII.B, Appendix B;
// docs/model.md "Hexapod, joint drives"): per joint a servo
// (servo_actuator.h), its driver sampled every `joints.control_period` (a
// whole multiple of the update). A pinned leg's servos are updated from the
// ordered and actual angles and the rates; a free leg's follow their orders
// unloaded. A counter beyond its range is a counter_overflow event (and with
// overflow_fails the run's failure). Signals per leg n and joint j:
// legN_orderedJ rad, legN_countJ pulses, legN_voltageJ V (V_s), legN_currentJ
// A, legN_motor_torqueJ N·m (K_t·I_a at the harmonic output) and legN_rateJ
// rad/s (the joint's rate at the update; with rotor inertia its rotor's
// reflected to the joint). With rotor inertia (`joints.rotor_inertia`,
// rotor_inertia.h) also legN_inertial_torqueJ N·m (I·θ̈, the rotor's share
// of the motor's torque) and impact_energy J (absorbed by the touchdowns
// so far). Its metrics include the energy balance over the commander's
// window (the run; a gait's walk: energy_balance.h).
#pragma once

#include <array>
#include <memory>

#include "models/hexapod/joint_drive.h"
#include "models/hexapod/servo_actuator.h"
#include "models/hexapod/servo_params.h"

namespace aquasim::hexapod {

// The servos' controllers, per joint at 3·leg + j (DriveState::controllers).
struct ServoDriveState {
  std::array<ServoState, kJoints> servos{};
  std::array<bool, kJoints> overflowed{};  // beyond the counter's range now
};

class ServoDrive final : public JointDrive {
 public:
  ServoDrive(const ServoDriveParams& joints, double update_period);

  std::string Kind() const override {
    return joints_.rotor_inertia.has_value() ? "servo_rotors" : "servo";
  }
  std::optional<Eigen::Vector3d> RotorInertias() const override;
  sim::PartState InitialState() const override { return sim::PartState::Of(ServoDriveState{}); }
  // The joint types' angle limits; top rates unloaded at the clip, against
  // the joint's friction (ServoActuator::TopRate).
  JointLimits Limits() const override;
  sim::PartState DeclareSignals(sim::SignalLayout& layout) const override;
  void WriteSignals(double t, const LegOrders& orders, const HexapodState& state,
                    const sim::PartState& signals, double* y) const override;
  bool BeginUpdate(double t, DriveState& drive) const override;
  Eigen::Vector3d UpdateFree(int leg, double t, const Eigen::Vector3d& rates,
                             const Eigen::Vector3d& lag, DriveState& drive,
                             std::vector<sim::Event>& events) const override;
  void UpdatePinned(int leg, double t, const Eigen::Vector3d& ordered, const PinnedLeg& pinned,
                    DriveState& drive, std::vector<sim::Event>& events) const override;
  Eigen::Vector3d Torques(int leg, const PinnedLeg& pinned, const DriveState& drive) const override;
  Eigen::Vector3d RateSensitivity(int leg, const PinnedLeg& pinned,
                                  const DriveState& drive) const override;
  // Metrics: peak |I_a| and |V_s| over the 18 drivers, the fraction of
  // driver updates at the clip, counter overflows, and the RMS and largest
  // tracking error (ordered − actual joint angle) over all joints; with
  // rotor inertia the touchdowns' absorbed energy and the largest
  // inertial torque; the electrical energy and the energy balance over
  // `window`.
  sim::PartState DeclareMetrics(const std::vector<sim::Channel>& channels,
                                sim::MetricsLayout& layout,
                                const std::string& window_label) const override;
  std::unique_ptr<PartMetrics> MakeMetrics(const sim::PartState& declared,
                                           const MetricsWindow& window) const override;

 private:
  // A counter beyond its range at t: the event when it goes there (and
  // with overflow_fails, the run's failure).
  void CountOverflow(int leg, int joint, double t, bool overflow, const ServoState& servo,
                     DriveState& drive, std::vector<sim::Event>& events) const;

  ServoDriveParams joints_;
  double update_period_;
  long long updates_per_sample_;
  std::array<ServoActuator, 3> types_;  // shoulder, knee1, knee2
};

// The drive of `joints.type: servo` (found by hexapod_parts.cc for that
// alternative of JointModel).
inline std::unique_ptr<JointDrive> MakeJointDrive(const ServoDriveParams& joints,
                                                  const DriveSetting& setting) {
  return std::make_unique<ServoDrive>(joints, setting.update_period);
}

}  // namespace aquasim::hexapod
