// Joint trajectories of the servo hexapod (see joint_trajectories.h).
#include "models/hexapod/joint_trajectories.h"

#include <algorithm>

#include "common/units.h"

namespace aquasim::hexapod {

JointTrajectories::JointTrajectories(const ServoTrajectory& trajectory,
                                     const Eigen::Vector3d& stance)
    : stance_(stance) {
  if (trajectory.times.empty()) return;
  if (trajectory.times.front() > 0.0) {
    times_.push_back(0.0);
    angles_.push_back(stance);
  }
  for (std::size_t k = 0; k < trajectory.times.size(); ++k) {
    times_.push_back(trajectory.times[k]);
    angles_.push_back(Eigen::Vector3d(trajectory.theta1_deg[k], trajectory.theta2_deg[k],
                                      trajectory.theta3_deg[k]) *
                      units::kRadPerDeg);
  }
  for (const double leg : trajectory.legs) follows_[static_cast<std::size_t>(leg) - 1] = true;
}

std::size_t JointTrajectories::Segment(double t) const {
  // Last keyframe at or before t.
  const auto after = std::upper_bound(times_.begin(), times_.end(), t);
  return static_cast<std::size_t>(after - times_.begin()) - 1;
}

Eigen::Vector3d JointTrajectories::Orders(int leg, double t, const LegState&) const {
  if (times_.empty() || !follows_[static_cast<std::size_t>(leg)]) return stance_;
  if (t <= times_.front()) return angles_.front();
  const std::size_t k = Segment(t);
  if (k + 1 >= times_.size()) return angles_.back();
  const double f = (t - times_[k]) / (times_[k + 1] - times_[k]);
  return angles_[k] + f * (angles_[k + 1] - angles_[k]);
}

Eigen::Vector3d JointTrajectories::OrderRates(int leg, double t, const LegState&) const {
  if (times_.size() < 2 || !follows_[static_cast<std::size_t>(leg)] || t < times_.front()) {
    return Eigen::Vector3d::Zero();
  }
  const std::size_t k = Segment(t);
  if (k + 1 >= times_.size()) return Eigen::Vector3d::Zero();
  return (angles_[k + 1] - angles_[k]) / (times_[k + 1] - times_[k]);
}

}  // namespace aquasim::hexapod
