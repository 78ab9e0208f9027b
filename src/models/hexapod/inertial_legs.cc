// Legs with inertia at their joints (see inertial_legs.h).
#include "models/hexapod/inertial_legs.h"

#include "models/hexapod/continuous_inertial_leg_forces.h"
#include "models/hexapod/held_inertial_leg_forces.h"
#include "models/hexapod/hexapod_parts.h"
#include "models/hexapod/implicit_damping.h"

namespace aquasim::hexapod {

Eigen::VectorXd InertialLegs::InitialState(const Eigen::VectorXd& body,
                                           const std::array<LegState, kLegs>& legs) const {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(RotorInertia::kStateSize);
  x.head<RigidBody::kStateSize>() = body;
  for (int n = 0; n < kLegs; ++n) {
    RotorInertia::SetRotors(x, n, legs[static_cast<std::size_t>(n)].theta, Eigen::Vector3d::Zero());
  }
  return x;
}

double InertialLegs::AddKineticEnergy(const HexapodParts& parts, const Eigen::VectorXd& x,
                                      const std::array<LegState, kLegs>& legs,
                                      double energy) const {
  // A pinned leg's rotors turn with the body (its kinematics at x), a free
  // leg's as their states say.
  for (int n = 0; n < kLegs; ++n) {
    const LegState& leg = legs[static_cast<std::size_t>(n)];
    Eigen::Vector3d rates = RotorInertia::Rates(x, n);
    PinnedLeg pinned;
    std::string why;
    if (leg.pinned && PinnedKinematics(parts.legs[static_cast<std::size_t>(n)], leg.pin, x,
                                       parts.omega_cross_r, pinned, &why)) {
      rates = pinned.rates;
    }
    energy += rotors_.KineticEnergy(rates);
  }
  return energy;
}

Eigen::Vector3d InertialLegs::FreeAngles(const HexapodParts&, int leg, const LegState&,
                                         const Eigen::VectorXd& x, double) const {
  return RotorInertia::Angles(x, leg);
}

Eigen::Vector3d InertialLegs::FreeFoot(const HexapodParts& parts, int leg, const LegState& state,
                                       const Eigen::VectorXd& x, double t) const {
  return FootInWorld(parts.legs[static_cast<std::size_t>(leg)], FreeAngles(parts, leg, state, x, t),
                     x);
}

void InertialLegs::UpdateFreeDrive(const HexapodParts& parts, int leg, LegState& state, double t,
                                   DriveState& d, const Eigen::VectorXd& x,
                                   std::vector<sim::Event>& events) const {
  state.rates = RotorInertia::Rates(x, leg);
  if (!d.sampling) return;
  PinnedLeg joints;
  joints.theta = RotorInertia::Angles(x, leg);
  joints.rates = state.rates;
  parts.drive->UpdatePinned(leg, t, parts.commander->Orders(leg, t, state), joints, d, events);
}

Eigen::Vector3d InertialLegs::FreedAnglesAStepOn(const HexapodParts& parts, int leg,
                                                 const LegState& freed, const PinnedLeg& pinned,
                                                 double t, const DriveState& d,
                                                 double implicit_period) const {
  const double h = parts.params.update_period;
  DriveState after = d;
  std::vector<sim::Event> unused;
  if (after.sampling) {
    parts.drive->UpdatePinned(leg, t, parts.commander->Orders(leg, t, freed), pinned, after,
                              unused);
  }
  const Eigen::Vector3d slope = parts.drive->RateSensitivity(leg, pinned, after);
  const Eigen::Vector3d acceleration =
      parts.drive->Torques(leg, pinned, after)
          .cwiseQuotient(rotors_.inertia() - implicit_period * slope);
  return pinned.theta + h * (pinned.rates + h * acceleration);
}

std::unique_ptr<ForceScheme> InertialLegs::MakeForceScheme(const HexapodParts& parts,
                                                           HexapodState& state) const {
  switch (parts.params.leg_forces) {
    case LegForces::kContinuous:
      return std::make_unique<ContinuousInertialLegForces>(parts, *this, state);
    case LegForces::kHeldImplicit:
      return std::make_unique<HeldInertialLegForces>(
          parts, *this, state,
          std::make_unique<ImplicitDamping>(parts.body, *parts.drive, parts.params.update_period));
    case LegForces::kHeld:
      break;
  }
  return std::make_unique<HeldInertialLegForces>(parts, *this, state,
                                                 std::make_unique<ListingHold>());
}

Eigen::Vector3d InertialLegs::FreeAcceleration(const HexapodParts& parts, int leg,
                                               const Eigen::VectorXd& x, const DriveState& d,
                                               double implicit_period) const {
  PinnedLeg joints;
  joints.theta = RotorInertia::Angles(x, leg);
  joints.rates = RotorInertia::Rates(x, leg);
  const Eigen::Vector3d torque = parts.drive->Torques(leg, joints, d);
  if (implicit_period <= 0.0) return torque.cwiseQuotient(rotors_.inertia());
  const Eigen::Vector3d slope = parts.drive->RateSensitivity(leg, joints, d);
  return torque.cwiseQuotient(rotors_.inertia() - implicit_period * slope);
}

Vector6d InertialLegs::Couple(const HexapodParts& parts, const Eigen::VectorXd& x,
                              const std::array<PinnedLeg*, kLegs>& pinned, RotorState& rotor_state,
                              Eigen::Vector3d& force, Eigen::Vector3d& moment,
                              Matrix6d* mass) const {
  std::array<PinnedMotion, kLegs> motions;
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (pinned[n] != nullptr) motions[n] = RotorInertia::Motion(parts.legs[n], *pinned[n], x);
  }
  return rotors_.Couple(parts.body, x, pinned, motions, rotor_state.acceleration, force, moment,
                        mass);
}

std::optional<std::string> InertialLegs::TouchdownImpact(const HexapodParts& parts,
                                                         Eigen::VectorXd& x,
                                                         const std::array<LegState, kLegs>& states,
                                                         const std::array<bool, kLegs>& touching,
                                                         RotorState& rotor_state) const {
  std::array<PinnedLeg, kLegs> pinned;
  std::array<const PinnedLeg*, kLegs> in_contact{};
  std::array<PinnedMotion, kLegs> motions;
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (!states[n].pinned) continue;
    std::string why;
    if (!PinnedKinematics(parts.legs[n], states[n].pin, x, parts.omega_cross_r, pinned[n], &why)) {
      return "leg " + std::to_string(n + 1) + " at touchdown: " + why;
    }
    motions[n] = RotorInertia::Motion(parts.legs[n], pinned[n], x);
    in_contact[n] = &pinned[n];
  }
  rotor_state.impact_energy += rotors_.Impact(x, in_contact, motions, touching);
  return std::nullopt;
}

void InertialLegs::Release(const HexapodParts& parts, int leg, const LegState& state,
                           Eigen::VectorXd& x) const {
  PinnedLeg pinned;
  std::string why;
  // Out of reach: the rotors keep their states.
  if (PinnedKinematics(parts.legs[static_cast<std::size_t>(leg)], state.pin, x, parts.omega_cross_r,
                       pinned, &why)) {
    RotorInertia::SetRotors(x, leg, pinned.theta, pinned.rates);
  }
}

}  // namespace aquasim::hexapod
