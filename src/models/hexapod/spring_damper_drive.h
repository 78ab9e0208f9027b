// Spring-damper joints (Chapter V.D; docs/model.md "Hexapod, joint
// drives"): τ = −K(θ − θ0) − D·θ̇ about the default angles θ0, storing
// ½·K·|θ − θ0|² while the foot is pinned. No controllers, no signals of
// its own.
#pragma once

#include <memory>

#include "models/hexapod/hexapod_params.h"
#include "models/hexapod/joint_drive.h"

namespace aquasim::hexapod {

class SpringDamperDrive final : public JointDrive {
 public:
  SpringDamperDrive(const SpringDamperJoints& joints, const Eigen::Vector3d& default_angles)
      : joints_(joints), default_angles_(default_angles) {}

  std::string Kind() const override { return "spring_damper"; }
  bool OmegaCrossR() const override { return joints_.omega_cross_r; }
  Eigen::Vector3d Torques(int, const PinnedLeg& pinned, const DriveState&) const override {
    return -joints_.stiffness * (pinned.theta - default_angles_) - joints_.damping * pinned.rates;
  }
  double AddStoredEnergy(double energy, const std::array<LegState, kLegs>& legs) const override {
    for (const LegState& leg : legs) {
      if (leg.pinned)
        energy += 0.5 * joints_.stiffness * (leg.theta - default_angles_).squaredNorm();
    }
    return energy;
  }

 private:
  SpringDamperJoints joints_;
  Eigen::Vector3d default_angles_;
};

// The drive of `joints.type: spring_damper` (found by hexapod_parts.cc for
// that alternative of JointModel).
inline std::unique_ptr<JointDrive> MakeJointDrive(const SpringDamperJoints& joints,
                                                  const DriveSetting& setting) {
  return std::make_unique<SpringDamperDrive>(joints, setting.default_angles);
}

}  // namespace aquasim::hexapod
