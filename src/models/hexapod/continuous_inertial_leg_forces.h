// Leg forces continuous in the state (continuous_leg_forces.h) for legs with
// inertia at their joints (inertial_legs.h; docs/model.md "Rotor inertia"):
// the pinned legs are coupled through the rotors at every evaluation (the
// release guard on the coupled force), the free rotors turn under their
// motors, a touchdown is an impact on the state, and a released leg's
// rotors start from its pinned motion.
#pragma once

#include <string>

#include "models/hexapod/continuous_leg_forces.h"
#include "models/hexapod/inertial_legs.h"

namespace aquasim::hexapod {

class ContinuousInertialLegForces final : public ContinuousLegForces {
 public:
  ContinuousInertialLegForces(const HexapodParts& parts, const InertialLegs& legs,
                              HexapodState& state)
      : ContinuousLegForces(parts, state), inertia_(legs) {}

  integrators::Evaluation Derivatives(double t, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) override;

 private:
  // The pinned leg as coupled (CoupledAt).
  bool PinnedNow(int n, const Eigen::VectorXd& x, PinnedLeg& out) const override;
  Vector6d BodyAccelerationUnder(const Eigen::VectorXd& x,
                                 const std::array<PinnedLeg*, kLegs>& in_contact,
                                 Eigen::Vector3d& force, Eigen::Vector3d& moment) const override;
  void AfterTouchdown(int n, Eigen::VectorXd& x) override;
  void StartFree(int n, const LegState& leg, Eigen::VectorXd& x) override;
  // Its rotors now turn under their motors alone.
  void FreeLegAtUpdate(int n, const Eigen::VectorXd& x) override {
    state_.rotors.acceleration[static_cast<std::size_t>(n)] =
        inertia_.FreeAcceleration(parts_, n, x, state_.drive);
  }
  // The legs' outputs are the coupled ones.
  void CoupleAtUpdate(const Eigen::VectorXd& x,
                      const std::array<PinnedLeg*, kLegs>& in_contact) override {
    Eigen::Vector3d force, moment;
    inertia_.Couple(parts_, x, in_contact, state_.rotors, force, moment);
  }
  void Forget() override { coupling_.valid = false; }

  // The pinned legs at x coupled through the rotors (kept for the guards
  // and the right-hand side at the same x and mode; ok false with the
  // problem when a leg cannot be evaluated).
  struct Coupling {
    Eigen::VectorXd x;
    bool valid = false, ok = false;
    std::array<PinnedLeg, kLegs> legs;
    Eigen::Vector3d force, moment;
    RotorState rotors;
    std::string problem;
  };
  const Coupling& CoupledAt(const Eigen::VectorXd& x) const;
  void RotorDerivatives(const Eigen::VectorXd& x, const Coupling& c, Eigen::VectorXd& xdot) const;

  const InertialLegs& inertia_;
  mutable Coupling coupling_;
};

}  // namespace aquasim::hexapod
