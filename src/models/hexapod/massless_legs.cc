// Massless legs (see massless_legs.h).
#include "models/hexapod/massless_legs.h"

#include "models/hexapod/continuous_leg_forces.h"
#include "models/hexapod/held_leg_forces.h"
#include "models/hexapod/hexapod_parts.h"
#include "models/hexapod/implicit_damping.h"

namespace aquasim::hexapod {

int MasslessLegs::StateSize() const { return RigidBody::kStateSize; }

Eigen::Vector3d MasslessLegs::FreeAngles(const HexapodParts& parts, int leg, const LegState& state,
                                         const Eigen::VectorXd&, double t) const {
  Eigen::Vector3d theta = parts.commander->Orders(leg, t, state);
  for (int j = 0; j < 3; ++j) {
    if (state.follow[static_cast<std::size_t>(j)] == LegState::Follow::kOrders) continue;
    theta[j] = state.lag_theta[j] + (t - state.lag_from) * state.rates[j];
  }
  return theta;
}

Eigen::Vector3d MasslessLegs::FreeFoot(const HexapodParts& parts, int leg, const LegState& state,
                                       const Eigen::VectorXd& x, double t) const {
  const LegGeometry& geometry = parts.legs[static_cast<std::size_t>(leg)];
  if (state.Lagging()) return FootInWorld(geometry, FreeAngles(parts, leg, state, x, t), x);
  if (const auto foot = parts.commander->OrderedFoot(leg, t, state)) {
    return x.segment<3>(RigidBody::kPosition) + RigidBody::Attitude(x) * *foot;
  }
  return FootInWorld(geometry, parts.commander->Orders(leg, t, state), x);
}

void MasslessLegs::UpdateFreeDrive(const HexapodParts& parts, int leg, LegState& state, double t,
                                   DriveState& d, const Eigen::VectorXd& x,
                                   std::vector<sim::Event>& events) const {
  if (!d.sampling) return;
  // Joints that caught up follow their orders from now on.
  for (auto& follow : state.follow) {
    if (follow == LegState::Follow::kCatchingUp) follow = LegState::Follow::kOrders;
  }
  const Commander& commander = *parts.commander;
  const Eigen::Vector3d ordered = commander.Orders(leg, t, state);
  const Eigen::Vector3d theta = state.Lagging() ? FreeAngles(parts, leg, state, x, t) : ordered;
  Eigen::Vector3d wanted = commander.OrderRates(leg, t, state);
  if (state.Lagging()) {
    // A lagging joint asks for the rate that reaches its order by the next update.
    const double h = parts.params.update_period;
    const Eigen::Vector3d next = commander.Orders(leg, t + h, state);
    for (int j = 0; j < 3; ++j) {
      if (state.follow[static_cast<std::size_t>(j)] != LegState::Follow::kOrders) {
        wanted[j] = (next[j] - theta[j]) / h;
      }
    }
  }
  const Eigen::Vector3d turned =
      parts.drive->UpdateFree(leg, t, wanted, ordered - theta, d, events);
  for (int j = 0; j < 3; ++j) {
    auto& follow = state.follow[static_cast<std::size_t>(j)];
    if (turned[j] != wanted[j]) {
      follow = LegState::Follow::kLagging;
    } else if (follow == LegState::Follow::kLagging) {
      follow = LegState::Follow::kCatchingUp;
    }
  }
  state.theta = theta;
  state.rates = turned;
  state.lag_theta = theta;
  state.lag_from = t;
}

Eigen::Vector3d MasslessLegs::FreedAnglesAStepOn(const HexapodParts& parts, int leg,
                                                 const LegState& freed, const PinnedLeg&, double t,
                                                 const DriveState&, double) const {
  return parts.commander->Orders(leg, t + parts.params.update_period, freed);
}

std::unique_ptr<ForceScheme> MasslessLegs::MakeForceScheme(const HexapodParts& parts,
                                                           HexapodState& state) const {
  switch (parts.params.leg_forces) {
    case LegForces::kContinuous:
      return std::make_unique<ContinuousLegForces>(parts, state);
    case LegForces::kHeldImplicit:
      return std::make_unique<HeldLegForces>(
          parts, state,
          std::make_unique<ImplicitDamping>(parts.body, *parts.drive, parts.params.update_period));
    case LegForces::kHeld:
      break;
  }
  return std::make_unique<HeldLegForces>(parts, state, std::make_unique<ListingHold>());
}

}  // namespace aquasim::hexapod
