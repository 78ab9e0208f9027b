// The held forces with the joints' rate-dependent torques taken implicitly
// over the update (`leg_forces: held_implicit`; docs/model.md "Hexapod,
// force schemes"). The listing holds each pinned leg's force from the
// body's velocity at the update; with the servos' back-EMF reflected n²
// times (about 9 000 N·m·s/rad at a knee) that explicit damping is stiff:
// the roll and pitch modes (I ≈ 22 kg·m², feet ≈ 1 m out) have h·c/I ≈ 17
// at a 1 ms update, far beyond explicit Euler's bound of 2, and the body
// rings and the feet chatter. Linearly implicit instead: a pinned leg's
// joint rates are θ̇ = A·ν with A = J⁻¹[−I, [r]×] (eq 5.22) for the body's
// velocity ν = (v, ω); its torque τ = τ₀ + D·Δθ̇ with D = ∂τ/∂θ̇ from the
// drive; its wrench on the body W = W₀ + C·Δν with C = Σ Aᵀ D A (negative
// semidefinite). The velocity change over the update h solves
//   (M − h·C)·Δν = h·M·a₀,   a₀ the accelerations under W₀,
// and the rule holds W₀ + C·Δν: the velocities the semi-implicit step then
// reaches are those of a backward-Euler step in the damping. With rotor
// inertia M is the body's with the pinned legs' added mass, M_a
// (rotor_inertia.h), a₀ the coupled accelerations, and the rule holds
// W₀ + M_body·(Δν/h − a₀): the wrench that gives the bare body Δν/h.
// Unconditionally
// stable in it; first order like the listing; equal to the listing as h → 0.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "models/hexapod/held_force_rule.h"
#include "models/hexapod/joint_drive.h"
#include "models/hexapod/rigid_body.h"

namespace aquasim::hexapod {

class ImplicitDamping final : public HeldForceRule {
 public:
  ImplicitDamping(const RigidBody& body, const JointDrive& drive, double period)
      : body_(body), drive_(drive), period_(period) {}
  void Begin() override {
    damping_.setZero();
    coupled_mass_.reset();
  }
  void SetAddedMass(const Matrix6d& mass) override { coupled_mass_ = mass; }
  double ImplicitPeriod() const override { return period_; }
  std::unique_ptr<HeldForceRule> Another() const override {
    return std::make_unique<ImplicitDamping>(body_, drive_, period_);
  }
  void AddPinnedLeg(int leg, const PinnedLeg& pinned, const DriveState& drive) override;
  void Finish(const Eigen::VectorXd& x, Eigen::Vector3d& force,
              Eigen::Vector3d& moment) const override;

 private:
  const RigidBody& body_;
  const JointDrive& drive_;
  double period_;
  // Finish with the rotors' added mass.
  void FinishCoupled(const Eigen::VectorXd& x, Eigen::Vector3d& force,
                     Eigen::Vector3d& moment) const;

  Eigen::Matrix<double, 6, 6> damping_ = Eigen::Matrix<double, 6, 6>::Zero();  // C
  std::optional<Matrix6d> coupled_mass_;  // M + M_a, with rotor inertia
};

}  // namespace aquasim::hexapod
