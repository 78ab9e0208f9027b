// Leg kinematics (see leg_kinematics.h).
#include "models/hexapod/leg_kinematics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aquasim::hexapod {

Eigen::Vector3d ForwardKinematics(const LegGeometry& leg, const Eigen::Vector3d& theta) {
  const double t01 = leg.attachment + theta[0];
  const double t23 = theta[1] + theta[2];
  const double reach = leg.l1 + leg.l2 * std::cos(theta[1]) + leg.l3 * std::cos(t23);
  return {leg.l0 * leg.cos_attachment + reach * std::cos(t01),
          leg.l0 * leg.sin_attachment + reach * std::sin(t01),
          -leg.l2 * std::sin(theta[1]) - leg.l3 * std::sin(t23)};
}

Eigen::Vector3d FootAccelerationBias(const LegGeometry& leg, const Eigen::Vector3d& theta,
                                     const Eigen::Vector3d& rates) {
  // foot = (l0·ca + ρ·cos a, l0·sa + ρ·sin a, −l2·sin θ2 − l3·sin θ23),
  // a = θ_leg + θ1, ρ = l1 + l2·cos θ2 + l3·cos θ23: differentiated twice
  // along θ̇ (d1 = θ̇1, d2 = θ̇2, d23 = θ̇2 + θ̇3).
  const double a = leg.attachment + theta[0], t23 = theta[1] + theta[2];
  const double d1 = rates[0], d2 = rates[1], d23 = rates[1] + rates[2];
  const double c2 = std::cos(theta[1]), s2 = std::sin(theta[1]);
  const double c23 = std::cos(t23), s23 = std::sin(t23);
  const double ca = std::cos(a), sa = std::sin(a);
  const double rho = leg.l1 + leg.l2 * c2 + leg.l3 * c23;
  const double rho1 = -leg.l2 * s2 * d2 - leg.l3 * s23 * d23;
  const double rho2 = -leg.l2 * c2 * d2 * d2 - leg.l3 * c23 * d23 * d23;
  return {rho2 * ca - 2.0 * rho1 * sa * d1 - rho * ca * d1 * d1,
          rho2 * sa + 2.0 * rho1 * ca * d1 - rho * sa * d1 * d1,
          leg.l2 * s2 * d2 * d2 + leg.l3 * s23 * d23 * d23};
}

namespace {

// The inverse kinematics' plane geometry of a foot (body frame), shared by
// the two inverses below.
struct FootGeometry {
  double x, y, z;  // the foot from joint 1, in the leg frame (x radial)
  double radial;   // |(x, y)|, negative when x < 0 (the listing's flip)
  double x2;       // the foot from joint 2, along the leg's plane
  double c;        // its distance from joint 2
  double cos_a;    // the angle at joint 2 between the thigh and the foot
  double cos_b;    // the knee's inner angle
};

std::optional<FootGeometry> SolveFoot(const LegGeometry& leg, const Eigen::Vector3d& foot,
                                      std::string* why) {
  FootGeometry g;
  const double ca = leg.cos_attachment, sa = leg.sin_attachment;
  g.x = ca * foot[0] + sa * foot[1] - leg.l0;
  g.y = -sa * foot[0] + ca * foot[1];
  g.z = foot[2];
  g.radial = std::hypot(g.x, g.y) * (g.x < 0 ? -1.0 : 1.0);
  g.x2 = g.radial - leg.l1;
  const double c2 = g.x2 * g.x2 + g.z * g.z;
  g.c = std::sqrt(c2);
  const double l2 = leg.l2, l3 = leg.l3;
  g.cos_a = (l2 * l2 + c2 - l3 * l3) / (2 * l2 * g.c);
  g.cos_b = (l2 * l2 + l3 * l3 - c2) / (2 * l2 * l3);
  if (!(g.c > 0) || g.c > l2 + l3 || !(std::abs(g.cos_a) <= 1) || !(std::abs(g.cos_b) <= 1)) {
    if (why != nullptr) {
      *why = "foot out of reach: " + std::to_string(g.c) + " m from joint 2 (the leg reaches " +
             std::to_string(std::abs(l2 - l3)) + " to " + std::to_string(l2 + l3) + " m)";
    }
    return std::nullopt;
  }
  return g;
}

// θ1 (the listing flips both signs when x < 0, keeping |θ1| ≤ 90°);
// θ2 = acos(...) − asin(z/c), the asin replaced by π − asin when the foot
// is inside joint 2 (x2 < 0); θ3 = acos(...) − π.
Eigen::Vector3d Angles(const FootGeometry& g) {
  const double theta1 = g.x < 0 ? std::atan2(-g.y, -g.x) : std::atan2(g.y, g.x);
  double depression = std::asin(g.z / g.c);
  if (g.x2 < 0) depression = std::numbers::pi - depression;
  const double theta2 = std::acos(g.cos_a) - depression;
  const double theta3 = std::acos(g.cos_b) - std::numbers::pi;
  return {theta1, theta2, theta3};
}

}  // namespace

std::optional<Eigen::Vector3d> InverseKinematics(const LegGeometry& leg,
                                                 const Eigen::Vector3d& foot, std::string* why) {
  const auto g = SolveFoot(leg, foot, why);
  if (!g) return std::nullopt;
  return Angles(*g);
}

std::optional<LegSolution> InverseKinematicsWithJacobian(const LegGeometry& leg,
                                                         const Eigen::Vector3d& foot,
                                                         std::string* why) {
  const auto g = SolveFoot(leg, foot, why);
  if (!g) return std::nullopt;
  LegSolution solution;
  solution.theta = Angles(*g);
  if (g->radial == 0.0) {  // the foot on joint 1's axis: θ1 from atan2 only
    solution.jacobian = Jacobian(leg, solution.theta);
    return solution;
  }
  // The angles' sines and cosines from the triangle's sides: θ1 from
  // (x, y)/radial; θ2 = α − δ with cos α = cos_a, sin α ≥ 0 and
  // (cos δ, sin δ) = (x2, z)/c; θ3 = β − π with cos β = cos_b, sin β ≥ 0.
  const double c1 = g->x / g->radial, s1 = g->y / g->radial;
  const double c01 = leg.cos_attachment * c1 - leg.sin_attachment * s1;
  const double s01 = leg.sin_attachment * c1 + leg.cos_attachment * s1;
  const double sin_a = std::sqrt(std::max(0.0, 1.0 - g->cos_a * g->cos_a));
  const double cos_d = g->x2 / g->c, sin_d = g->z / g->c;
  const double c2 = g->cos_a * cos_d + sin_a * sin_d;
  const double s2 = sin_a * cos_d - g->cos_a * sin_d;
  const double c3 = -g->cos_b;
  const double s3 = -std::sqrt(std::max(0.0, 1.0 - g->cos_b * g->cos_b));
  const double c23 = c2 * c3 - s2 * s3, s23 = s2 * c3 + c2 * s3;
  solution.jacobian = JacobianFromTrig(leg, c01, s01, c2, s2, c23, s23);
  return solution;
}

Eigen::Matrix3d Jacobian(const LegGeometry& leg, const Eigen::Vector3d& theta) {
  const double t01 = leg.attachment + theta[0];
  return JacobianFromTrig(leg, std::cos(t01), std::sin(t01), std::cos(theta[1]), std::sin(theta[1]),
                          std::cos(theta[1] + theta[2]), std::sin(theta[1] + theta[2]));
}

Eigen::Matrix3d JacobianFromTrig(const LegGeometry& leg, double c01, double s01, double c2,
                                 double s2, double c23, double s23) {
  const double reach = leg.l1 + leg.l2 * c2 + leg.l3 * c23;
  const double lift = leg.l2 * s2 + leg.l3 * s23;
  Eigen::Matrix3d j;
  j << -reach * s01, -lift * c01, -leg.l3 * c01 * s23,  //
      reach * c01, -lift * s01, -leg.l3 * s01 * s23,    //
      0.0, -(leg.l2 * c2 + leg.l3 * c23), -leg.l3 * c23;
  return j;
}

}  // namespace aquasim::hexapod
