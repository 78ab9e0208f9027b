// Parameters of the joint trajectories commander (`joints.trajectory` of
// the servo hexapod; joint_trajectories.h, docs/model.md "Hexapod,
// commands"): keyframes of the three joint angles for a group of legs.
#pragma once

#include <vector>

namespace aquasim::hexapod {

// Joint-angle orders: piecewise-linear in time through the keyframes, for
// the legs listed (the others hold the stance); before the first keyframe
// the stance, after the last the last keyframe.
struct ServoTrajectory {
  std::vector<double> times;       // [s], strictly increasing
  std::vector<double> theta1_deg;  // one per time
  std::vector<double> theta2_deg;
  std::vector<double> theta3_deg;
  std::vector<double> legs{1, 2, 3, 4, 5, 6};

  template <class A>
  void Visit(A& a) {
    a.NumberList("times", times,
                 {.doc = "keyframe times, strictly increasing (empty: hold the stance)",
                  .unit = "s",
                  .max_items = 10000,
                  .min = 0.0,
                  .max = 1e6});
    a.NumberList("theta1_deg", theta1_deg,
                 {.doc = "ordered joint 1 angle at each keyframe",
                  .unit = "deg",
                  .max_items = 10000,
                  .min = -180.0,
                  .max = 180.0});
    a.NumberList("theta2_deg", theta2_deg,
                 {.doc = "ordered joint 2 angle at each keyframe",
                  .unit = "deg",
                  .max_items = 10000,
                  .min = -180.0,
                  .max = 180.0});
    a.NumberList("theta3_deg", theta3_deg,
                 {.doc = "ordered joint 3 angle at each keyframe",
                  .unit = "deg",
                  .max_items = 10000,
                  .min = -180.0,
                  .max = 180.0});
    a.NumberList("legs", legs,
                 {.doc = "legs (1-6) that follow the trajectory; the others hold the stance",
                  .min_items = 1,
                  .max_items = 6,
                  .min = 1.0,
                  .max = 6.0});
  }
};
}  // namespace aquasim::hexapod
