// The Aquarobot's body as a rigid body (Chapter V.A-B; docs/model.md
// "Hexapod, the body"): a homogeneous cylinder with principal inertias
// Ixx = Iyy = m(r²/4 + h²/12), Izz = m r²/2, under gravity (world z down)
// and the legs' ground force F and moment M (body frame).
//
// State (18): world position p of the centre [m] (0-2), attitude R
// (body→world, row-major) (3-11), body-frame velocity v [m/s] (12-14) and
// rates ω [rad/s] (15-17). Equations 2.1-2.6:
//   v̇ = −ω×v + F/m + g·Rᵀe3,  Euler's equations for ω̇,  ṗ = R v,  Ṙ = R[ω]×.
// The listing's semi-implicit step moves the pose with the new velocities,
// H ← H·T(h·ω, h·v) (update_H_matrix).
#pragma once

#include <Eigen/Dense>
#include <string>
#include <vector>

#include "integrators/continuous_system.h"
#include "models/hexapod/hexapod_params.h"

namespace aquasim::hexapod {

// The body's 6 degrees of freedom (v, ω) together: velocities, a mass matrix.
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

class RigidBody {
 public:
  static constexpr int kStateSize = 18;
  static constexpr int kPosition = 0, kAttitude = 3, kVelocity = 12, kRates = 15;

  explicit RigidBody(const HexapodParams& params);

  static Eigen::Matrix3d Attitude(const Eigen::VectorXd& x);
  static void SetAttitude(Eigen::VectorXd& x, const Eigen::Matrix3d& r);
  // Its 18 states' names and quantities, in order.
  static std::vector<integrators::StateComponent> StateComponents();

  // At rest at centre height z0 in the pose and with the rates of `pose`.
  Eigen::VectorXd InitialState(double z0, const InitialPose& pose) const;
  // Linear acceleration (body frame), and the angular one in `angular`,
  // under F and M (eqs 2.1-2.6).
  Eigen::Vector3d Acceleration(const Eigen::VectorXd& x, const Eigen::Vector3d& force,
                               const Eigen::Vector3d& moment, Eigen::Vector3d& angular) const;
  // ẋ under F and M.
  void Derivatives(const Eigen::VectorXd& x, const Eigen::Vector3d& force,
                   const Eigen::Vector3d& moment, Eigen::VectorXd& xdot) const;
  // The listing's pose update with the velocities in x: p += R·(h v),
  // R ← R·Rz(h r)·Ry(h q)·Rx(h p).
  static void MovePose(double h, Eigen::VectorXd& x);
  // The attitude back to the nearest rotation (Gram-Schmidt on its columns);
  // `tolerance` > 0: only once its drift passes it.
  static void Project(Eigen::VectorXd& x, double tolerance);
  // Kinetic energy plus the potential above the plane z = 0 [J].
  double Energy(const Eigen::VectorXd& x) const;

  double mass() const { return mass_; }
  double gravity() const { return gravity_; }
  const Eigen::Vector3d& inertia() const { return inertia_; }

 private:
  double mass_;
  double gravity_;
  Eigen::Vector3d inertia_;  // principal (Ixx, Iyy, Izz)
};

}  // namespace aquasim::hexapod
