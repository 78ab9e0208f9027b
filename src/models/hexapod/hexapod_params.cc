// Cross-field checks of the hexapod parameters.
#include "models/hexapod/hexapod_params.h"

#include <cmath>
#include <string>

#include "common/errors.h"

namespace aquasim::hexapod {

void HexapodParams::Validate() const {
  const double lowest_reach = std::abs(legs.l2 - legs.l3);
  if (lowest_reach < 1e-9) {
    throw InvalidParameter("legs.l3", "l2 and l3 must differ (the knee would be singular)");
  }
  if (const auto* servo = std::get_if<ServoJoints>(&joints)) {
    const ServoTrajectory& t = servo->trajectory;
    const std::size_t n = t.times.size();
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
        throw InvalidParameter(
            "joints.trajectory.legs",
            "legs are distinct whole numbers 1-6 (got " + std::to_string(leg) + ")");
      }
      seen[static_cast<std::size_t>(leg)] = true;
    }
    // Every keyframe must be a pose the legs can take: the foot at least
    // as far from joint 2 as the leg's shortest reach (joint 3's limit).
    for (std::size_t k = 0; k < n; ++k) {
      const double knee = t.theta3_deg[k] * units::kRadPerDeg;
      if (std::abs(std::sin(knee)) < 1e-3 && std::cos(knee) < 0.0) {
        throw InvalidParameter("joints.trajectory.theta3_deg",
                               "keyframe " + std::to_string(k + 1) +
                                   ": joint 3 folds the leg back onto itself (+-180 deg)");
      }
    }
  }
}

}  // namespace aquasim::hexapod
