// `joints.type: servo`, the experiment's servo joints (docs/model.md
// "Servos", "Hexapod, commands"): the servo drive's parameters
// (servo_params.h) and, under the same `joints` keys, what the servos are
// commanded to do — hold the stance, follow a piecewise-linear trajectory
// of the three joint angles for a group of legs (trajectory_params.h), or
// walk a gait (gait_params.h). The drive is built from the first
// (ServoDriveParams), the commander from the second (command_params.h):
// neither sees the other's parameters.
#pragma once

#include <optional>

#include "models/hexapod/command_params.h"
#include "models/hexapod/gait_params.h"
#include "models/hexapod/servo_params.h"
#include "models/hexapod/trajectory_params.h"

namespace aquasim::hexapod {

struct ServoJoints : ServoDriveParams {
  static constexpr const char* kType = "servo";
  static constexpr const char* kDoc =
      "the thesis's DC-servo joint actuator in every joint (Appendix B; docs/model.md, Servos): "
      "pulse counter, D/A and F/V converters, driver, motor with brush drop and friction, "
      "harmonic and bevel gears; inertialess, sampled at the update period";
  ServoTrajectory trajectory;
  std::optional<GaitParams> gait;  // a walking gait instead of the trajectory

  template <class A>
  void Visit(A& a) {
    ServoDriveParams::Visit(a);
    a.Section("trajectory", trajectory,
              {.doc = "joint-angle orders (default: hold the stance at the default angles)"});
    a.OptionalSection("gait", gait,
                      {.doc = "walk: a periodic wave gait whose joint orders come from the "
                              "legs' inverse kinematics of the planned feet (instead of a "
                              "trajectory; docs/model.md, the gait)"});
  }
  // What the keys command: the gait if there is one, else the trajectory
  // (which, empty, holds the stance).
  CommandParams Command() const {
    if (gait) return *gait;
    return trajectory;
  }
  // The cross-field checks: the drivers' period a whole multiple of the
  // model's update period, the trajectory's keyframes well formed and
  // within each joint type's limits. Throws InvalidParameter.
  void Validate(double update_period) const;
};

}  // namespace aquasim::hexapod
