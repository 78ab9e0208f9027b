// Checks of the servo joints' parameters against each other and the
// update period (see servo_joints.h).
#include "models/hexapod/servo_joints.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "common/errors.h"
#include "common/text_format.h"

namespace aquasim::hexapod {
namespace {

std::string PlainNumber(double value) { return FormatText("%g", value); }

}  // namespace

void ServoJoints::Validate(double update_period) const {
  const double ratio = control_period / update_period;
  if (std::round(ratio) < 1.0 || std::abs(ratio - std::round(ratio)) > 1e-9 * ratio) {
    throw InvalidParameter("joints.control_period", "must be a whole multiple of update_period (" +
                                                        PlainNumber(update_period) +
                                                        " s): the drivers are sampled "
                                                        "at updates; got a ratio of " +
                                                        PlainNumber(ratio));
  }
  const ServoTrajectory& t = trajectory;
  const std::size_t n = t.times.size();
  if (gait && n > 0) {
    throw InvalidParameter("joints.gait",
                           "a gait and a trajectory both command the joints; give one");
  }
  const char* names[3] = {"theta1_deg", "theta2_deg", "theta3_deg"};
  const std::vector<double>* angles[3] = {&t.theta1_deg, &t.theta2_deg, &t.theta3_deg};
  for (int j = 0; j < 3; ++j) {
    if (angles[j]->size() != n) {
      throw InvalidParameter(
          std::string("joints.trajectory.") + names[j],
          "needs one angle per keyframe time: " + std::to_string(angles[j]->size()) +
              " angles for " + std::to_string(n) + " times");
    }
  }
  for (std::size_t k = 1; k < n; ++k) {
    if (!(t.times[k] > t.times[k - 1])) {
      throw InvalidParameter(
          "joints.trajectory.times",
          "keyframe times must increase strictly (item " + std::to_string(k + 1) + ")");
    }
  }
  std::vector<bool> seen(7, false);
  for (const double leg : t.legs) {
    if (leg != std::floor(leg) || seen[static_cast<std::size_t>(leg)]) {
      throw InvalidParameter("joints.trajectory.legs", "legs are distinct whole numbers 1-6 (got " +
                                                           std::to_string(leg) + ")");
    }
    seen[static_cast<std::size_t>(leg)] = true;
  }
  // Every keyframe within each joint type's limits.
  const char* types[3] = {"shoulder", "knee1", "knee2"};
  for (int j = 0; j < 3; ++j) {
    const ServoJointParams& joint = Joint(j);
    if (joint.min_angle_deg > joint.max_angle_deg) {
      throw InvalidParameter(std::string("joints.") + types[j] + ".min_angle_deg",
                             "is above max_angle_deg");
    }
    for (std::size_t k = 0; k < n; ++k) {
      const double angle = (*angles[j])[k];
      if (angle < joint.min_angle_deg || angle > joint.max_angle_deg) {
        throw InvalidParameter(std::string("joints.trajectory.") + names[j],
                               "keyframe " + std::to_string(k + 1) + " orders " +
                                   PlainNumber(angle) + " deg, outside the " + types[j] +
                                   "'s limits [" + PlainNumber(joint.min_angle_deg) + ", " +
                                   PlainNumber(joint.max_angle_deg) + "] deg (joints." + types[j] +
                                   ".min_angle_deg/max_angle_deg)");
      }
    }
  }
}

}  // namespace aquasim::hexapod
