// Spring-damper joints (Chapter V.D; docs/model.md "Hexapod, joint
// drives"): τ = −K(θ − θ0) − D·θ̇ about the default angles θ0, storing
// ½·K·|θ − θ0|² while the foot is pinned. No controllers, no signals of
// its own; its part of the metrics is the energy the springs store.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "models/hexapod/hexapod_params.h"
#include "models/hexapod/hexapod_signals.h"
#include "models/hexapod/joint_drive.h"

namespace aquasim::hexapod {

// The springs' part of the drop-test metrics: the energy they store while
// the feet are pinned, from the joint angles in the outputs.
class SpringEnergy final : public PartMetrics {
 public:
  // The signals it reads.
  struct Declared {
    std::array<int, kLegs> contact{};
    std::array<std::array<int, 3>, kLegs> theta{};
  };
  static Declared Declare(const std::vector<sim::Channel>& channels, sim::MetricsLayout& layout) {
    Declared d;
    for (int n = 0; n < kLegs; ++n) {
      const auto leg = static_cast<std::size_t>(n);
      for (std::size_t j = 0; j < 3; ++j) {
        d.theta[leg][j] = sim::ReadSignal(
            channels, layout, LegSignalName(n, "theta" + std::to_string(j + 1)), "spring metrics");
      }
      // (The drop test reads it too.)
      d.contact[leg] = sim::RequireSignal(channels, LegSignalName(n, "contact"), "spring metrics");
    }
    return d;
  }
  SpringEnergy(const Declared& declared, double stiffness, const Eigen::Vector3d& default_angles)
      : stiffness_(stiffness),
        default_angles_(default_angles),
        contact_(declared.contact),
        theta_(declared.theta) {}
  double AddStoredEnergy(double energy, const double* y) const override {
    for (std::size_t n = 0; n < kLegs; ++n) {
      if (y[contact_[n]] < 0.5) continue;
      for (std::size_t j = 0; j < 3; ++j) {
        const double d = y[theta_[n][j]] - default_angles_[static_cast<Eigen::Index>(j)];
        energy += 0.5 * stiffness_ * d * d;
      }
    }
    return energy;
  }

 private:
  double stiffness_;
  Eigen::Vector3d default_angles_;
  std::array<int, kLegs> contact_{};
  std::array<std::array<int, 3>, kLegs> theta_{};
};

class SpringDamperDrive final : public JointDrive {
 public:
  SpringDamperDrive(const SpringDamperJoints& joints, const Eigen::Vector3d& default_angles)
      : joints_(joints), default_angles_(default_angles) {}

  std::string Kind() const override { return "spring_damper"; }
  bool OmegaCrossR() const override { return joints_.omega_cross_r; }
  ReleaseRule Release() const override { return ReleaseRule::kListing; }
  Eigen::Vector3d Torques(int, const PinnedLeg& pinned, const DriveState&) const override {
    return -joints_.stiffness * (pinned.theta - default_angles_) - joints_.damping * pinned.rates;
  }
  Eigen::Vector3d RateSensitivity(int, const PinnedLeg&, const DriveState&) const override {
    return Eigen::Vector3d::Constant(-joints_.damping);
  }
  double AddStoredEnergy(double energy, const std::array<LegState, kLegs>& legs) const override {
    for (const LegState& leg : legs) {
      if (leg.pinned)
        energy += 0.5 * joints_.stiffness * (leg.theta - default_angles_).squaredNorm();
    }
    return energy;
  }
  sim::PartState DeclareMetrics(const std::vector<sim::Channel>& channels,
                                sim::MetricsLayout& layout, const std::string&) const override {
    return sim::PartState::Of(SpringEnergy::Declare(channels, layout));
  }
  std::unique_ptr<PartMetrics> MakeMetrics(const sim::PartState& declared,
                                           const MetricsWindow&) const override {
    return std::make_unique<SpringEnergy>(declared.As<SpringEnergy::Declared>(), joints_.stiffness,
                                          default_angles_);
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
