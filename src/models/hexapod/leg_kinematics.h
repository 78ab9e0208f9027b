// Kinematics of one massless Aquarobot leg in the body frame (docs/model.md "Legs",
// Appendix D `aqua_leg.c`): forward kinematics (eq 5.15, with its misprint
// corrected: the last term is cos θ23), the listing's inverse kinematics
// (eqs 5.1-5.11) and Jacobian (eq 5.21 is misprinted; the listing is right).
// Angles: θ01 = θ_leg + θ1, θ23 = θ2 + θ3. Body z points down.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace aquasim::hexapod {

struct LegGeometry {
  double attachment;      // θ_leg [rad]
  double l0, l1, l2, l3;  // [m]
};

// Foot position in the body frame for joint angles θ [rad].
Eigen::Vector3d ForwardKinematics(const LegGeometry& leg, const Eigen::Vector3d& theta);

// Joint angles that put the foot at `foot` (body frame), or nothing when the
// foot cannot be reached (`why` says how).
std::optional<Eigen::Vector3d> InverseKinematics(const LegGeometry& leg,
                                                 const Eigen::Vector3d& foot, std::string* why);

// ∂foot/∂θ (body frame), columns θ1, θ2, θ3.
Eigen::Matrix3d Jacobian(const LegGeometry& leg, const Eigen::Vector3d& theta);

}  // namespace aquasim::hexapod
