// A pinned leg's kinematics and ground force (see pinned_leg.h).
#include "models/hexapod/pinned_leg.h"

#include <cmath>
#include <cstdio>

#include "models/hexapod/rigid_body.h"

namespace aquasim::hexapod {

using Eigen::Matrix3d;
using Eigen::Vector3d;

bool PinnedKinematics(const LegGeometry& leg, const Vector3d& pin, const Eigen::VectorXd& x,
                      bool omega_cross_r, PinnedLeg& out, std::string* why) {
  const Matrix3d r = RigidBody::Attitude(x);
  const Vector3d p = x.segment<3>(RigidBody::kPosition);
  const Vector3d v = x.segment<3>(RigidBody::kVelocity), w = x.segment<3>(RigidBody::kRates);
  // The pinned foot in the body frame, the joint angles that reach it.
  out.foot_body = r.transpose() * (pin - p);
  const auto theta = InverseKinematics(leg, out.foot_body, why);
  if (!theta) return false;
  out.jacobian = Jacobian(leg, *theta);
  const double det = out.jacobian.determinant();
  if (!(std::abs(det) > 1e-9)) {
    char buffer[96];
    std::snprintf(buffer, sizeof(buffer), "singular Jacobian (det %.3g)", det);
    *why = buffer;
    return false;
  }
  // Joint rates from the foot's velocity relative to the body (eq 5.22).
  const Vector3d foot_rate = omega_cross_r ? Vector3d(-(v + w.cross(out.foot_body))) : Vector3d(-v);
  out.jacobian_inverse = out.jacobian.inverse();
  out.rates = out.jacobian_inverse * foot_rate;
  out.theta = *theta;
  out.attitude = r;
  return true;
}

void ApplyTorques(const Vector3d& torque, PinnedLeg& leg) {
  leg.torque = torque;
  leg.force_body = -(leg.jacobian.transpose().inverse() * leg.torque);
  leg.force_world = leg.attitude * leg.force_body;
}

Vector3d FootInWorld(const LegGeometry& leg, const Vector3d& theta, const Eigen::VectorXd& x) {
  return x.segment<3>(RigidBody::kPosition) +
         RigidBody::Attitude(x) * ForwardKinematics(leg, theta);
}

}  // namespace aquasim::hexapod
