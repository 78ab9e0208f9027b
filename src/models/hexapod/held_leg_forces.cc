// The listing's held leg forces (see held_leg_forces.h).
#include "models/hexapod/held_leg_forces.h"

namespace aquasim::hexapod {

using Eigen::Vector3d;

void HeldLegForces::VelocityRates(double, const Eigen::VectorXd& x, double* rates) {
  // update_acceleration: from the held forces.
  Vector3d angular;
  const Vector3d linear = parts_.body.Acceleration(x, state_.force, state_.moment, angular);
  for (int i = 0; i < 3; ++i) {
    rates[i] = linear[i];
    rates[3 + i] = angular[i];
  }
}

sim::TickReport HeldLegForces::Update(double t, const Eigen::VectorXd& x,
                                      std::vector<sim::Event>& events) {
  sim::TickReport report;
  parts_.drive->BeginUpdate(t, state_.drive);
  if (auto below = parts_.BodyBelowGround(x)) {
    report.failure = std::move(below);
    return report;
  }
  state_.force.setZero();
  state_.moment.setZero();
  rule_->Begin();
  for (int n = 0; n < kLegs; ++n) {
    if (auto failure = UpdateLeg(n, t, x, events)) {
      report.failure = std::move(failure);
      return report;
    }
  }
  rule_->Finish(x, state_.force, state_.moment);
  // The commander's orders for the legs as they now are (after this
  // update's touchdowns and lift-offs).
  if (auto problem = parts_.commander->Problem(t, x, state_.legs)) {
    report.failure = std::move(problem);
    return report;
  }
  if (state_.drive.failure) report.failure = state_.drive.failure;
  return report;
}

std::optional<std::string> HeldLegForces::UpdateLeg(int n, double t, const Eigen::VectorXd& x,
                                                    std::vector<sim::Event>& events) {
  LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  const bool lifted = parts_.commander->Intent(n, t) == ContactIntent::kLift;
  // update_legs: a free foot follows the body at its ordered angles.
  if (!leg.pinned) {
    parts_.HoldFree(n, leg, x, t);
    // new_contact: in the ground, it is pinned where it is, on the surface
    // (unless the commander lifts it).
    const double surface = parts_.ground->SurfaceZ(leg.foot[0], leg.foot[1]);
    if (!(leg.foot[2] > surface) || lifted) {
      parts_.UpdateFreeDrive(n, leg, t, state_.drive);
      return std::nullopt;
    }
    leg.pinned = true;
    leg.landed = true;
    leg.pin = Vector3d(leg.foot[0], leg.foot[1], surface);
    leg.foot = leg.pin;
    parts_.TouchdownEvents(n, t, leg.pin, events);
  }
  std::string why;
  PinnedLeg pinned;
  if (!parts_.PinnedAtUpdate(n, leg, x, t, state_.drive, pinned, &why, events)) {
    return "leg " + std::to_string(n + 1) + ": " + why;
  }
  // still_in_contact: a force pulling the body down releases the foot, as
  // does a commander lifting the leg.
  if (pinned.force_world[2] > 0.0 || lifted) {
    leg.pinned = false;
    leg.theta = parts_.commander->Orders(n, t, leg);
    leg.torque.setZero();
    leg.force_world.setZero();
    events.push_back(lifted ? sim::Event::LiftOff(t, n + 1, pinned.force_world[2])
                            : sim::Event::Release(t, n + 1, pinned.force_world[2]));
    // Lifted, its drivers follow the transfer from now (the listing's
    // release keeps the pinned update's until the next one).
    if (lifted) parts_.UpdateFreeDrive(n, leg, t, state_.drive);
    return std::nullopt;
  }
  leg.theta = pinned.theta;
  leg.rates = pinned.rates;
  leg.torque = pinned.torque;
  leg.force_world = pinned.force_world;
  leg.foot = leg.pin;
  state_.force += pinned.force_body;
  state_.moment += pinned.foot_body.cross(pinned.force_body);
  rule_->AddPinnedLeg(n, pinned, state_.drive);
  return std::nullopt;
}

}  // namespace aquasim::hexapod
