// Continuous leg forces for legs with inertia (see continuous_inertial_leg_forces.h).
#include "models/hexapod/continuous_inertial_leg_forces.h"

#include <limits>

namespace aquasim::hexapod {

using Eigen::Vector3d;

const ContinuousInertialLegForces::Coupling& ContinuousInertialLegForces::CoupledAt(
    const Eigen::VectorXd& x) const {
  Coupling& c = coupling_;
  if (c.valid && c.x.size() == x.size() && c.x == x) return c;
  c.x = x;
  c.valid = true;
  c.ok = false;
  c.problem.clear();
  std::array<PinnedLeg*, kLegs> in_contact{};
  for (int n = 0; n < kLegs; ++n) {
    const auto k = static_cast<std::size_t>(n);
    if (!state_.legs[k].pinned) continue;
    // The motors' torques first; the coupling takes the rotors' share.
    if (!parts_.Pinned(n, state_.legs[k], x, state_.drive, c.legs[k], &c.problem)) return c;
    in_contact[k] = &c.legs[k];
  }
  c.rotors = state_.rotors;
  inertia_.Couple(parts_, x, in_contact, c.rotors, c.force, c.moment);
  c.ok = true;
  return c;
}

void ContinuousInertialLegForces::RotorDerivatives(const Eigen::VectorXd& x, const Coupling& c,
                                                   Eigen::VectorXd& xdot) const {
  for (int n = 0; n < kLegs; ++n) {
    const auto k = static_cast<std::size_t>(n);
    const bool pinned = state_.legs[k].pinned;
    // A pinned leg's rotors move with the body; a free one's under its motors.
    const Vector3d rates = pinned ? c.legs[k].rates : Vector3d(RotorInertia::Rates(x, n));
    const Vector3d acceleration =
        pinned ? c.rotors.acceleration[k] : inertia_.FreeAcceleration(parts_, n, x, state_.drive);
    xdot.segment<3>(RotorInertia::kRates + 3 * n) = acceleration;
    xdot.segment<3>(RotorInertia::kAngles + 3 * n) = rates;
  }
}

integrators::Evaluation ContinuousInertialLegForces::Derivatives(double, const Eigen::VectorXd& x,
                                                                 Eigen::VectorXd& xdot) {
  integrators::Evaluation evaluation;
  const Coupling& c = CoupledAt(x);
  if (!c.ok) {
    evaluation.problem = c.problem;
    xdot.setConstant(std::numeric_limits<double>::quiet_NaN());
    return evaluation;
  }
  parts_.body.Derivatives(x, c.force, c.moment, xdot);
  RotorDerivatives(x, c, xdot);
  return evaluation;
}

bool ContinuousInertialLegForces::PinnedNow(int n, const Eigen::VectorXd& x, PinnedLeg& out) const {
  const Coupling& c = CoupledAt(x);
  if (!c.ok) return false;
  out = c.legs[static_cast<std::size_t>(n)];
  return true;
}

Vector6d ContinuousInertialLegForces::BodyAccelerationUnder(
    const Eigen::VectorXd& x, const std::array<PinnedLeg*, kLegs>& in_contact, Vector3d& force,
    Vector3d& moment) const {
  RotorState rotors = state_.rotors;
  return inertia_.Couple(parts_, x, in_contact, rotors, force, moment);
}

void ContinuousInertialLegForces::AfterTouchdown(int n, Eigen::VectorXd& x) {
  coupling_.valid = false;
  std::array<bool, kLegs> touching{};
  touching[static_cast<std::size_t>(n)] = true;
  // Out of reach at the impact: the evaluation after it reports it.
  (void)inertia_.TouchdownImpact(parts_, x, state_.legs, touching, state_.rotors);
}

void ContinuousInertialLegForces::StartFree(int n, const LegState& leg, Eigen::VectorXd& x) {
  inertia_.Release(parts_, n, leg, x);
  coupling_.valid = false;
}

}  // namespace aquasim::hexapod
