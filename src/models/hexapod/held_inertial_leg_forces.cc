// The held leg forces for legs with inertia (see held_inertial_leg_forces.h).
#include "models/hexapod/held_inertial_leg_forces.h"

namespace aquasim::hexapod {

using Eigen::Vector3d;

Vector3d HeldInertialLegForces::RotorAcceleration(int n, const Eigen::VectorXd& x,
                                                  double implicit_period) const {
  const auto k = static_cast<std::size_t>(n);
  return state_.legs[k].pinned
             ? state_.rotors.acceleration[k]
             : inertia_.FreeAcceleration(parts_, n, x, state_.drive, implicit_period);
}

void HeldInertialLegForces::VelocityRates(double t, const Eigen::VectorXd& x, double* rates) {
  HeldLegForces::VelocityRates(t, x, rates);
  for (int n = 0; n < kLegs; ++n) {
    const Vector3d acceleration = RotorAcceleration(n, x, rule_->ImplicitPeriod());
    for (int j = 0; j < 3; ++j) rates[6 + 3 * n + j] = acceleration[j];
  }
}

integrators::Evaluation HeldInertialLegForces::Derivatives(double t, const Eigen::VectorXd& x,
                                                           Eigen::VectorXd& xdot) {
  HeldLegForces::Derivatives(t, x, xdot);
  for (int n = 0; n < kLegs; ++n) {
    xdot.segment<3>(RotorInertia::kRates + 3 * n) = RotorAcceleration(n, x, 0.0);
    xdot.segment<3>(RotorInertia::kAngles + 3 * n) = RotorInertia::Rates(x, n);
  }
  return {};
}

void HeldInertialLegForces::MoveConfiguration(double h, Eigen::VectorXd& x) const {
  HeldLegForces::MoveConfiguration(h, x);
  x.segment<kJoints>(RotorInertia::kAngles) += h * x.segment<kJoints>(RotorInertia::kRates);
}

std::optional<std::string> HeldInertialLegForces::PinFeetInTheGround(
    double t, Eigen::VectorXd& x, std::vector<sim::Event>& events) {
  std::array<bool, kLegs> touching{};
  bool any = false;
  for (int n = 0; n < kLegs; ++n) {
    LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    if (leg.pinned) continue;
    const Vector3d foot = parts_.FreeFoot(n, leg, x, t);
    const double surface = parts_.ground->SurfaceZ(foot[0], foot[1]);
    if (!(foot[2] > surface)) continue;
    parts_.TouchDown(n, leg, Vector3d(foot[0], foot[1], surface), t, events);
    touching[static_cast<std::size_t>(n)] = true;
    any = true;
  }
  if (!any) return std::nullopt;
  return inertia_.TouchdownImpact(parts_, x, state_.legs, touching, state_.rotors);
}

void HeldInertialLegForces::ReleaseAndHold(double t, Eigen::VectorXd& x,
                                           std::vector<sim::Event>& events) {
  Matrix6d mass;
  // The pinned legs, coupled through the rotors, without those in `gone`:
  // their torques (from the motors' each time) and forces into `coupled`.
  std::array<PinnedLeg, kLegs> coupled;
  const auto couple = [&](const std::array<bool, kLegs>& gone, RotorState& rotors, Vector3d& force,
                          Vector3d& moment) {
    std::array<PinnedLeg*, kLegs> in_contact{};
    for (std::size_t n = 0; n < kLegs; ++n) {
      if (!coupled_[n] || gone[n]) continue;
      coupled[n] = pinned_[n];
      in_contact[n] = &coupled[n];
    }
    inertia_.Couple(parts_, x, in_contact, rotors, force, moment, &mass);
  };
  for (;;) {
    // The legs that pull on the coupled forces, or that the commander
    // lifts, leave the ground together if they separate.
    couple({}, state_.rotors, state_.force, state_.moment);
    std::array<bool, kLegs> wishing{};
    for (int n = 0; n < kLegs; ++n) {
      const auto k = static_cast<std::size_t>(n);
      wishing[k] = coupled_[k] && coupled[k].force_world[2] > 0.0;
    }
    const std::array<PinnedLeg, kLegs> at_motors = coupled;
    const std::array<bool, kLegs> leaving =
        parts_.LeavingLegs(wishing, state_.legs, at_motors, x, t, state_.drive,
                           rule_->ImplicitPeriod(), [&](const std::array<bool, kLegs>& gone) {
                             // The body under what the coupled legs that stay would hold.
                             RotorState rotors = state_.rotors;
                             Vector3d force, moment;
                             couple(gone, rotors, force, moment);
                             return TrialAcceleration(coupled, gone, x, force, moment, &mass);
                           });
    bool released = false;
    for (int n = 0; n < kLegs; ++n) {
      const auto k = static_cast<std::size_t>(n);
      if (!leaving[k]) continue;
      Free(n, t, at_motors[k], parts_.commander->Intent(n, t) == ContactIntent::kLift, x, events);
      coupled_[k] = false;
      released = true;
    }
    if (released) continue;
    couple({}, state_.rotors, state_.force, state_.moment);
    for (int n = 0; n < kLegs; ++n) {
      const auto k = static_cast<std::size_t>(n);
      LegState& leg = state_.legs[k];
      if (!coupled_[k]) {
        if (!leg.pinned) {
          state_.rotors.acceleration[k] = inertia_.FreeAcceleration(parts_, n, x, state_.drive);
        }
        continue;
      }
      leg.theta = coupled[k].theta;
      leg.rates = coupled[k].rates;
      leg.torque = coupled[k].torque;
      leg.force_world = coupled[k].force_world;
      leg.foot = leg.pin;
      RotorInertia::SetRotors(x, n, coupled[k].theta, coupled[k].rates);
      rule_->AddPinnedLeg(n, coupled[k], state_.drive);
    }
    rule_->SetAddedMass(mass);
    return;
  }
}

}  // namespace aquasim::hexapod
