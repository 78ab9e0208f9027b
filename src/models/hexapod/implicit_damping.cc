// The held forces with implicit joint damping (see implicit_damping.h).
#include "models/hexapod/implicit_damping.h"

#include <Eigen/Dense>

namespace aquasim::hexapod {

void ImplicitDamping::AddPinnedLeg(int leg, const PinnedLeg& pinned, const DriveState& drive) {
  // θ̇ = A·ν, A = J⁻¹·[−I, [r]×] (−(v + ω×r) = −v + r×ω).
  const Eigen::Vector3d& r = pinned.foot_body;
  Eigen::Matrix<double, 3, 6> velocity_map;
  velocity_map.leftCols<3>() = -Eigen::Matrix3d::Identity();
  velocity_map.rightCols<3>() << 0.0, -r[2], r[1], r[2], 0.0, -r[0], -r[1], r[0], 0.0;
  const Eigen::Matrix<double, 3, 6> a = pinned.jacobian_inverse * velocity_map;
  const Eigen::Vector3d slope = drive_.RateSensitivity(leg, pinned, drive);
  damping_.noalias() += a.transpose() * slope.asDiagonal() * a;
}

void ImplicitDamping::Finish(const Eigen::VectorXd& x, Eigen::Vector3d& force,
                             Eigen::Vector3d& moment) const {
  if (coupled_mass_) {
    FinishCoupled(x, force, moment);
    return;
  }
  Eigen::Vector3d angular;
  const Eigen::Vector3d linear = body_.Acceleration(x, force, moment, angular);
  Eigen::Matrix<double, 6, 1> inertia;
  inertia << Eigen::Vector3d::Constant(body_.mass()), body_.inertia();
  Eigen::Matrix<double, 6, 1> momentum_change;  // h·M·a₀
  momentum_change << linear, angular;
  momentum_change = period_ * inertia.cwiseProduct(momentum_change);
  Eigen::Matrix<double, 6, 6> system = -period_ * damping_;
  system.diagonal() += inertia;
  // M − h·C is symmetric positive definite (C ≤ 0): Cholesky.
  const Eigen::Matrix<double, 6, 1> change = system.llt().solve(momentum_change);
  const Eigen::Matrix<double, 6, 1> extra = damping_ * change;
  force += extra.head<3>();
  moment += extra.tail<3>();
}

void ImplicitDamping::FinishCoupled(const Eigen::VectorXd& x, Eigen::Vector3d& force,
                                    Eigen::Vector3d& moment) const {
  Eigen::Vector3d angular;
  const Eigen::Vector3d linear = body_.Acceleration(x, force, moment, angular);
  Vector6d coupled;  // a₀: the coupled accelerations the wrench gives
  coupled << linear, angular;
  // (M + M_a − h·C)·Δν = h·(M + M_a)·a₀, symmetric positive definite.
  const Matrix6d system = *coupled_mass_ - period_ * damping_;
  const Vector6d change = system.llt().solve(period_ * (*coupled_mass_ * coupled));
  Vector6d inertia;
  inertia << Eigen::Vector3d::Constant(body_.mass()), body_.inertia();
  const Vector6d extra = inertia.cwiseProduct(change / period_ - coupled);
  force += extra.head<3>();
  moment += extra.tail<3>();
}

}  // namespace aquasim::hexapod
