// Kinematics of one massless Aquarobot leg in the body frame (docs/model.md "Legs",
// Appendix D `aqua_leg.c`): forward kinematics (eq 5.15, with its misprint
// corrected: the last term is cos θ23), the listing's inverse kinematics
// (eqs 5.1-5.11) and Jacobian (eq 5.21 is misprinted; the listing is right).
// Angles: θ01 = θ_leg + θ1, θ23 = θ2 + θ3. Body z points down.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <optional>
#include <string>

namespace aquasim::hexapod {

struct LegGeometry {
  LegGeometry() = default;
  LegGeometry(double attachment_angle, double l0_, double l1_, double l2_, double l3_)
      : attachment(attachment_angle),
        l0(l0_),
        l1(l1_),
        l2(l2_),
        l3(l3_),
        cos_attachment(std::cos(attachment_angle)),
        sin_attachment(std::sin(attachment_angle)) {}

  double attachment = 0.0;                            // θ_leg [rad]
  double l0 = 0.0, l1 = 0.0, l2 = 0.0, l3 = 0.0;      // [m]
  double cos_attachment = 1.0, sin_attachment = 0.0;  // of θ_leg, once
};

// Foot position in the body frame for joint angles θ [rad].
Eigen::Vector3d ForwardKinematics(const LegGeometry& leg, const Eigen::Vector3d& theta);

// Joint angles that put the foot at `foot` (body frame), or nothing when the
// foot cannot be reached (`why` says how).
std::optional<Eigen::Vector3d> InverseKinematics(const LegGeometry& leg,
                                                 const Eigen::Vector3d& foot, std::string* why);

// ∂foot/∂θ (body frame), columns θ1, θ2, θ3.
Eigen::Matrix3d Jacobian(const LegGeometry& leg, const Eigen::Vector3d& theta);
// The same from cos, sin of θ01 = θ_leg + θ1, θ2 and θ23 = θ2 + θ3.
Eigen::Matrix3d JacobianFromTrig(const LegGeometry& leg, double c01, double s01, double c2,
                                 double s2, double c23, double s23);

// J̇·θ̇ (body frame) at angles θ and rates θ̇: the foot's acceleration at
// θ̈ = 0, the second derivative of the forward kinematics along θ̇ (the
// velocity term of a pinned leg's joint accelerations).
Eigen::Vector3d FootAccelerationBias(const LegGeometry& leg, const Eigen::Vector3d& theta,
                                     const Eigen::Vector3d& rates);

// The inverse kinematics with the Jacobian at its angles, the latter from
// the solution's own triangle (its sines and cosines without evaluating
// them again): equal to Jacobian(leg, θ) to rounding.
struct LegSolution {
  Eigen::Vector3d theta;
  Eigen::Matrix3d jacobian;
};
std::optional<LegSolution> InverseKinematicsWithJacobian(const LegGeometry& leg,
                                                         const Eigen::Vector3d& foot,
                                                         std::string* why);

}  // namespace aquasim::hexapod
