// Attitude conventions of the hexapod (docs/model.md "Body"): R = Rz(yaw)·Ry(pitch)·Rx(roll)
// maps body to world; the C++ listing's `homogeneous_transform` has a sign
// slip in one element, the Lisp's `rotation-and-translation` is the true
// product used here.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace aquasim::hexapod {

inline Eigen::Matrix3d RotationZYX(double yaw, double pitch, double roll) {
  const double cz = std::cos(yaw), sz = std::sin(yaw);
  const double cy = std::cos(pitch), sy = std::sin(pitch);
  const double cx = std::cos(roll), sx = std::sin(roll);
  Eigen::Matrix3d r;
  r << cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx,  //
      sz * cy, sz * sy * sx + cz * cx, sz * sy * cx - cz * sx,   //
      -sy, cy * sx, cy * cx;
  return r;
}

// (roll, pitch, yaw) of R = Rz(yaw)·Ry(pitch)·Rx(roll).
inline Eigen::Vector3d RollPitchYaw(const Eigen::Matrix3d& r) {
  return {std::atan2(r(2, 1), r(2, 2)), std::asin(std::clamp(-r(2, 0), -1.0, 1.0)),
          std::atan2(r(1, 0), r(0, 0))};
}

}  // namespace aquasim::hexapod
