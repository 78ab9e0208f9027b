// What the legs are told to do, a part behind this interface (docs/model.md
// "Hexapod, commands"): ordered joint angles per leg over time, their rates,
// and whether the leg is meant to be on the ground. A free leg holds its
// ordered angles (the servos drive it there; spring-damper joints hold the
// default angles); a pinned leg's servos are driven toward them. A contact
// intent kLift releases a pinned foot at the next update and keeps it from
// touching down while it lasts (a gait lifts a transfer leg); kAny leaves
// contact to the physics (touchdown when the foot reaches the ground,
// release when the leg pulls on it).
// Implementations: hold_stance.h, joint_trajectories.h.
#pragma once

#include <Eigen/Core>

namespace aquasim::hexapod {

enum class ContactIntent { kAny, kLift };

class Commander {
 public:
  virtual ~Commander() = default;
  // Ordered joint angles [rad] of leg n (0-5) at time t, and their rates.
  virtual Eigen::Vector3d Orders(int leg, double t) const = 0;
  virtual Eigen::Vector3d OrderRates(int leg, double t) const = 0;
  virtual ContactIntent Intent(int, double) const { return ContactIntent::kAny; }
};

}  // namespace aquasim::hexapod
