// Leg kinematics (see leg_kinematics.h).
#include "models/hexapod/leg_kinematics.h"

#include <cmath>
#include <numbers>

namespace aquasim::hexapod {

Eigen::Vector3d ForwardKinematics(const LegGeometry& leg, const Eigen::Vector3d& theta) {
  const double t01 = leg.attachment + theta[0];
  const double t23 = theta[1] + theta[2];
  const double reach = leg.l1 + leg.l2 * std::cos(theta[1]) + leg.l3 * std::cos(t23);
  return {leg.l0 * std::cos(leg.attachment) + reach * std::cos(t01),
          leg.l0 * std::sin(leg.attachment) + reach * std::sin(t01),
          -leg.l2 * std::sin(theta[1]) - leg.l3 * std::sin(t23)};
}

std::optional<Eigen::Vector3d> InverseKinematics(const LegGeometry& leg,
                                                 const Eigen::Vector3d& foot, std::string* why) {
  // The foot relative to joint 1, in the leg frame (x radial).
  const double ca = std::cos(leg.attachment), sa = std::sin(leg.attachment);
  const double x = ca * foot[0] + sa * foot[1] - leg.l0;
  const double y = -sa * foot[0] + ca * foot[1];
  const double z = foot[2];
  // θ1 (the listing flips both signs when x < 0, keeping |θ1| ≤ 90°).
  const double theta1 = x < 0 ? std::atan2(-y, -x) : std::atan2(y, x);
  // The foot relative to joint 2, in the leg's plane.
  const double radial = std::hypot(x, y) * (x < 0 ? -1.0 : 1.0);
  const double x2 = radial - leg.l1;
  const double c2 = x2 * x2 + z * z;
  const double c = std::sqrt(c2);
  const double l2 = leg.l2, l3 = leg.l3;
  const double cos_a = (l2 * l2 + c2 - l3 * l3) / (2 * l2 * c);
  const double cos_b = (l2 * l2 + l3 * l3 - c2) / (2 * l2 * l3);
  if (!(c > 0) || c > l2 + l3 || !(std::abs(cos_a) <= 1) || !(std::abs(cos_b) <= 1)) {
    if (why != nullptr) {
      *why = "foot out of reach: " + std::to_string(c) + " m from joint 2 (the leg reaches " +
             std::to_string(std::abs(l2 - l3)) + " to " + std::to_string(l2 + l3) + " m)";
    }
    return std::nullopt;
  }
  // θ2 = acos(...) − asin(z/c), the asin replaced by π − asin when the foot
  // is inside joint 2 (x2 < 0); θ3 = acos(...) − π.
  double depression = std::asin(z / c);
  if (x2 < 0) depression = std::numbers::pi - depression;
  const double theta2 = std::acos(cos_a) - depression;
  const double theta3 = std::acos(cos_b) - std::numbers::pi;
  return Eigen::Vector3d(theta1, theta2, theta3);
}

Eigen::Matrix3d Jacobian(const LegGeometry& leg, const Eigen::Vector3d& theta) {
  const double t01 = leg.attachment + theta[0];
  const double s01 = std::sin(t01), c01 = std::cos(t01);
  const double s2 = std::sin(theta[1]), c2 = std::cos(theta[1]);
  const double s23 = std::sin(theta[1] + theta[2]), c23 = std::cos(theta[1] + theta[2]);
  const double reach = leg.l1 + leg.l2 * c2 + leg.l3 * c23;
  const double lift = leg.l2 * s2 + leg.l3 * s23;
  Eigen::Matrix3d j;
  j << -reach * s01, -lift * c01, -leg.l3 * c01 * s23,  //
      reach * c01, -lift * s01, -leg.l3 * s01 * s23,    //
      0.0, -(leg.l2 * c2 + leg.l3 * c23), -leg.l3 * c23;
  return j;
}

}  // namespace aquasim::hexapod
