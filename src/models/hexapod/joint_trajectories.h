// The commander of joint trajectories (`joints.trajectory` of the servo
// hexapod; docs/model.md "Hexapod, commands"): the legs of a trajectory
// follow it piecewise-linearly through its keyframes, starting from the
// stance at t = 0 (an implicit first keyframe unless the trajectory has one
// at 0) and holding the last keyframe after it; the other legs hold the
// stance. Angles in rad.
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "models/hexapod/commander.h"
#include "models/hexapod/trajectory_params.h"

namespace aquasim::hexapod {

class JointTrajectories final : public Commander {
 public:
  JointTrajectories(const ServoTrajectory& trajectory, const Eigen::Vector3d& stance);
  // Ordered angles and their rates of leg n (0-based) at time t.
  Eigen::Vector3d Orders(int leg, double t, const LegState& now) const override;
  Eigen::Vector3d OrderRates(int leg, double t, const LegState& now) const override;
  bool moving() const { return times_.size() > 1; }

 private:
  // The keyframe segment holding t: index of its start (−1 before the
  // first, last index after the last).
  std::size_t Segment(double t) const;
  Eigen::Vector3d stance_;
  std::vector<double> times_;
  std::vector<Eigen::Vector3d> angles_;
  std::array<bool, 6> follows_{};
};

inline CommanderDeclarations Declarations(const ServoTrajectory&) { return {"joint_orders"}; }

inline std::unique_ptr<Commander> MakeCommander(const ServoTrajectory& trajectory,
                                                const CommanderSetting& setting) {
  return std::make_unique<JointTrajectories>(trajectory, setting.default_angles);
}

}  // namespace aquasim::hexapod
