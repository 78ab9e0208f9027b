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

void HeldLegForces::MoveConfiguration(double h, Eigen::VectorXd& x) const {
  RigidBody::MovePose(h, x);
}

sim::TickReport HeldLegForces::Update(double t, Eigen::VectorXd& x,
                                      std::vector<sim::Event>& events) {
  sim::TickReport report;
  parts_.drive->BeginUpdate(t, state_.drive);
  if (auto below = parts_.BodyBelowGround(x)) {
    report.failure = std::move(below);
    return report;
  }
  if (auto failure = PinFeetInTheGround(t, x, events)) {
    report.failure = std::move(failure);
    return report;
  }
  state_.force.setZero();
  state_.moment.setZero();
  rule_->Begin();
  for (int n = 0; n < kLegs; ++n) {
    if (auto failure = UpdateLeg(n, t, x, events)) {
      ShowBearingBefore(n);
      report.failure = std::move(failure);
      return report;
    }
  }
  ReleaseAndHold(t, x, events);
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

std::optional<std::string> HeldLegForces::UpdateLeg(int n, double t, Eigen::VectorXd& x,
                                                    std::vector<sim::Event>& events) {
  LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  const auto k = static_cast<std::size_t>(n);
  const bool lifted = parts_.commander->Intent(n, t) == ContactIntent::kLift;
  coupled_[k] = false;
  wishing_[k] = false;
  // update_legs: a free foot follows the body at its ordered angles.
  if (!leg.pinned) {
    parts_.HoldFree(n, leg, x, t);
    // new_contact: in the ground, it is pinned where it is, on the surface
    // (also a foot the commander lifts: it met the ground early).
    const double surface = parts_.ground->SurfaceZ(leg.foot[0], leg.foot[1]);
    if (!(leg.foot[2] > surface)) {
      parts_.UpdateFreeDrive(n, leg, t, state_.drive, x, events);
      return std::nullopt;
    }
    parts_.TouchDown(n, leg, Vector3d(leg.foot[0], leg.foot[1], surface), t, events);
  }
  std::string why;
  PinnedLeg& pinned = pinned_[static_cast<std::size_t>(n)];
  if (!parts_.PinnedAtUpdate(n, leg, x, t, state_.drive, pinned, &why, events)) {
    return "leg " + std::to_string(n + 1) + ": " + why;
  }
  // still_in_contact: a force pulling the body down releases the foot once
  // it leaves the ground, decided for all such legs together once every
  // leg is in (ReleaseAndHold: ReleaseTogether; with inertia at the joints
  // on the coupled forces, HeldInertialLegForces::ReleaseAndHold); a foot
  // the commander lifts leaves so, once its servos have unloaded it.
  const bool pulls = PullsOnItsOwn(pinned);
  coupled_[k] = true;
  if (parts_.drive->Release() == ReleaseRule::kListing) {
    // The listing's rule: a pulling foot is released at once, in leg order
    // (a lifted one once it leaves the ground).
    if (pulls) {
      Free(n, t, pinned, lifted, x, events);
      coupled_[k] = false;
    }
    wishing_[k] = !pulls && lifted;
    return std::nullopt;
  }
  // Complementary: a foot that bears on the ground stays, lifted or not
  // (its servos unload it first); one that pulls leaves if it separates.
  wishing_[k] = pulls;
  return std::nullopt;
}

void HeldLegForces::ShowBearingBefore(int n) {
  // The failing update's outputs show the legs it got through bearing as
  // they stood.
  for (std::size_t k = 0; k < static_cast<std::size_t>(n); ++k) {
    if (coupled_[k]) Bear(static_cast<int>(k));
  }
}

void HeldLegForces::Bear(int n) {
  LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  const PinnedLeg& pinned = pinned_[static_cast<std::size_t>(n)];
  leg.theta = pinned.theta;
  leg.rates = pinned.rates;
  leg.torque = pinned.torque;
  leg.force_world = pinned.force_world;
  leg.foot = leg.pin;
  state_.force += pinned.force_body;
  state_.moment += pinned.foot_body.cross(pinned.force_body);
  rule_->AddPinnedLeg(n, pinned, state_.drive);
}

Vector6d HeldLegForces::TrialAcceleration(const std::array<PinnedLeg, kLegs>& legs,
                                          const std::array<bool, kLegs>& gone,
                                          const Eigen::VectorXd& x, Vector3d force, Vector3d moment,
                                          const Matrix6d* added_mass) const {
  // A rule of this update's kind, holding the legs that stay.
  const std::unique_ptr<HeldForceRule> rule = rule_->Another();
  rule->Begin();
  for (int n = 0; n < kLegs; ++n) {
    const auto k = static_cast<std::size_t>(n);
    if (coupled_[k] && !gone[k]) rule->AddPinnedLeg(n, legs[k], state_.drive);
  }
  if (added_mass != nullptr) rule->SetAddedMass(*added_mass);
  rule->Finish(x, force, moment);
  Vector3d angular;
  const Vector3d linear = parts_.body.Acceleration(x, force, moment, angular);
  Vector6d nu_rate;
  nu_rate << linear, angular;
  return nu_rate;
}

void HeldLegForces::ReleaseTogether(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events) {
  const std::array<bool, kLegs> leaving =
      parts_.LeavingLegs(wishing_, state_.legs, pinned_, x, t, state_.drive,
                         rule_->ImplicitPeriod(), [&](const std::array<bool, kLegs>& gone) {
                           // The body under what the legs that stay would hold.
                           Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
                           for (std::size_t k = 0; k < kLegs; ++k) {
                             if (!coupled_[k] || gone[k]) continue;
                             force += pinned_[k].force_body;
                             moment += pinned_[k].foot_body.cross(pinned_[k].force_body);
                           }
                           return TrialAcceleration(pinned_, gone, x, force, moment, nullptr);
                         });
  for (int n = 0; n < kLegs; ++n) {
    const auto k = static_cast<std::size_t>(n);
    if (!coupled_[k]) continue;
    if (leaving[k]) {
      Free(n, t, pinned_[k], parts_.commander->Intent(n, t) == ContactIntent::kLift, x, events);
    } else {
      Bear(n);
    }
  }
}

void HeldLegForces::Free(int n, double t, const PinnedLeg& pinned, bool lifted, Eigen::VectorXd& x,
                         std::vector<sim::Event>& events) {
  LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  leg.pinned = false;
  leg.lifted_off = lifted;
  StartFree(n, pinned, x);
  leg.theta = parts_.FreeAngles(n, leg, x, t);
  // Its foot is where those angles put it: the recorded foot is always the
  // forward kinematics of the recorded angles.
  leg.foot = parts_.FreeFoot(n, leg, x, t);
  leg.torque.setZero();
  leg.force_world.setZero();
  events.push_back(lifted ? sim::Event::LiftOff(t, n + 1, pinned.force_world[2])
                          : sim::Event::Release(t, n + 1, pinned.force_world[2]));
  // Its drivers follow its orders from now, unloaded: the pinned update's
  // V_s held over a leg that no longer bears on the ground would drive no
  // load with a torque, work that went nowhere.
  parts_.UpdateFreeDrive(n, leg, t, state_.drive, x, events);
  // Lifted, or under the complementary rule, it is at this instant where
  // it stood: its angles the pin's, its foot on the ground; it moves from
  // the next update. (The listing's released leg is at its orders at once.)
  if (lifted || parts_.drive->Release() == ReleaseRule::kComplementary) {
    leg.theta = pinned.theta;
    leg.foot = leg.pin;
  }
}

}  // namespace aquasim::hexapod
