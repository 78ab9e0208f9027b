// The hexapod's body (see rigid_body.h).
#include "models/hexapod/rigid_body.h"

#include "models/hexapod/rotation.h"

namespace aquasim::hexapod {

using Eigen::Matrix3d;
using Eigen::Vector3d;

RigidBody::RigidBody(const HexapodParams& params)
    : mass_(params.body.mass),
      gravity_(params.gravity),
      inertia_(params.Ixx(), params.Ixx(), params.Izz()) {}

Matrix3d RigidBody::Attitude(const Eigen::VectorXd& x) {
  Matrix3d r;
  r << x[3], x[4], x[5], x[6], x[7], x[8], x[9], x[10], x[11];
  return r;
}

void RigidBody::SetAttitude(Eigen::VectorXd& x, const Matrix3d& r) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) x[kAttitude + 3 * i + j] = r(i, j);
  }
}

std::vector<integrators::StateComponent> RigidBody::StateComponents() {
  using integrators::StateQuantity;
  std::vector<integrators::StateComponent> state;
  for (const char* name : {"x", "y", "z"}) state.push_back({name, StateQuantity::kLength});
  for (const char* name : {"R00", "R01", "R02", "R10", "R11", "R12", "R20", "R21", "R22"}) {
    state.push_back({name, StateQuantity::kAttitude});
  }
  for (const char* name : {"u", "v", "w"}) state.push_back({name, StateQuantity::kSpeed});
  for (const char* name : {"p", "q", "r"}) state.push_back({name, StateQuantity::kAngularSpeed});
  return state;
}

Eigen::VectorXd RigidBody::InitialState(double z0, const InitialPose& pose) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(kStateSize);
  x[kPosition + 2] = z0;
  SetAttitude(x, RotationZYX(pose.yaw_deg * units::kRadPerDeg, pose.pitch_deg * units::kRadPerDeg,
                             pose.roll_deg * units::kRadPerDeg));
  x[kRates] = pose.roll_rate;
  x[kRates + 1] = pose.pitch_rate;
  x[kRates + 2] = pose.yaw_rate;
  return x;
}

Vector3d RigidBody::Acceleration(const Eigen::VectorXd& x, const Vector3d& force,
                                 const Vector3d& moment, Vector3d& angular) const {
  const Matrix3d r = Attitude(x);
  const Vector3d v = x.segment<3>(kVelocity), w = x.segment<3>(kRates);
  // Eqs 2.1-2.3: v̇ = −ω×v + F/m + g·Rᵀe3 (e3: world down).
  const Vector3d down = r.row(2).transpose();
  const Vector3d linear = -w.cross(v) + force / mass_ + gravity_ * down;
  // Eqs 2.4-2.6 (Euler's equations, principal axes).
  angular = Vector3d(((inertia_[1] - inertia_[2]) * w[1] * w[2] + moment[0]) / inertia_[0],
                     ((inertia_[2] - inertia_[0]) * w[2] * w[0] + moment[1]) / inertia_[1],
                     ((inertia_[0] - inertia_[1]) * w[0] * w[1] + moment[2]) / inertia_[2]);
  return linear;
}

void RigidBody::Derivatives(const Eigen::VectorXd& x, const Vector3d& force, const Vector3d& moment,
                            Eigen::VectorXd& xdot) const {
  const Matrix3d r = Attitude(x);
  const Vector3d v = x.segment<3>(kVelocity), w = x.segment<3>(kRates);
  Vector3d angular;
  const Vector3d linear = Acceleration(x, force, moment, angular);
  xdot.segment<3>(kPosition) = r * v;
  Matrix3d skew;
  skew << 0, -w[2], w[1], w[2], 0, -w[0], -w[1], w[0], 0;
  const Matrix3d rdot = r * skew;
  SetAttitude(xdot, rdot);
  xdot.segment<3>(kVelocity) = linear;
  xdot.segment<3>(kRates) = angular;
}

void RigidBody::MovePose(double h, Eigen::VectorXd& x) {
  const Vector3d v = x.segment<3>(kVelocity), w = x.segment<3>(kRates);
  const Matrix3d r = Attitude(x);
  x.segment<3>(kPosition) += r * (h * v);
  SetAttitude(x, r * RotationZYX(h * w[2], h * w[1], h * w[0]));
}

void RigidBody::Project(Eigen::VectorXd& x, double tolerance) {
  Matrix3d r = Attitude(x);
  if (tolerance > 0.0 &&
      (r.transpose() * r - Matrix3d::Identity()).cwiseAbs().maxCoeff() < tolerance) {
    return;
  }
  Vector3d c0 = r.col(0).normalized();
  Vector3d c1 = (r.col(1) - c0.dot(r.col(1)) * c0).normalized();
  r.col(0) = c0;
  r.col(1) = c1;
  r.col(2) = c0.cross(c1);
  SetAttitude(x, r);
}

double RigidBody::Energy(const Eigen::VectorXd& x) const {
  const Vector3d v = x.segment<3>(kVelocity), w = x.segment<3>(kRates);
  return 0.5 * mass_ * v.squaredNorm() + 0.5 * (inertia_.array() * w.array().square()).sum() -
         mass_ * gravity_ * x[kPosition + 2];
}

}  // namespace aquasim::hexapod
