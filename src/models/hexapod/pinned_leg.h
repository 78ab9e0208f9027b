// A leg whose foot is pinned to the ground, seen from the moving body
// (Chapter V.C-D; docs/model.md "Hexapod, the legs"): the joint angles that
// reach the pin from the body pose (inverse kinematics, leg_kinematics.h),
// the joint rates that keep the foot still, θ̇ = J⁻¹·(−(v + ω×r)) (eq 5.22;
// without the ω×r term in the Chapter VII.A ablation), and the ground force
// on the body through the massless leg from its joint torques,
// f = −(Jᵀ)⁻¹τ (body frame) and R·f (world).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

#include "models/hexapod/leg_kinematics.h"

namespace aquasim::hexapod {

struct PinnedLeg {
  Eigen::Vector3d theta, rates, torque, force_body, force_world, foot_body;
  Eigen::Matrix3d jacobian, jacobian_inverse;
  Eigen::Matrix3d attitude;  // the body's R at the state it was computed at
};

// The angles and rates of a leg pinned at world point `pin` with the body
// at state x, into `out`; false with `why` when the foot is out of reach or
// the Jacobian singular.
bool PinnedKinematics(const LegGeometry& leg, const Eigen::Vector3d& pin, const Eigen::VectorXd& x,
                      bool omega_cross_r, PinnedLeg& out, std::string* why);

// Sets its joint torques `torque` and the ground force they give.
void ApplyTorques(const Eigen::Vector3d& torque, PinnedLeg& leg);

// The foot of a leg at joint angles θ with the body at state x, in world
// coordinates.
Eigen::Vector3d FootInWorld(const LegGeometry& leg, const Eigen::Vector3d& theta,
                            const Eigen::VectorXd& x);

}  // namespace aquasim::hexapod
