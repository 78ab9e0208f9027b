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
  if (!parts_.rotors) return;
  // The rotors: a pinned leg's held, a free leg's from its motors now.
  for (int n = 0; n < kLegs; ++n) {
    const auto k = static_cast<std::size_t>(n);
    const Vector3d acceleration =
        state_.legs[k].pinned
            ? state_.rotors.acceleration[k]
            : parts_.FreeRotorAcceleration(n, x, state_.drive, rule_->ImplicitPeriod());
    for (int j = 0; j < 3; ++j) rates[6 + 3 * n + j] = acceleration[j];
  }
}

void HeldLegForces::MoveConfiguration(double h, Eigen::VectorXd& x) const {
  RigidBody::MovePose(h, x);
  if (!parts_.rotors) return;
  x.segment<kJoints>(RotorInertia::kAngles) += h * x.segment<kJoints>(RotorInertia::kRates);
}

sim::TickReport HeldLegForces::Update(double t, Eigen::VectorXd& x,
                                      std::vector<sim::Event>& events) {
  sim::TickReport report;
  parts_.drive->BeginUpdate(t, state_.drive);
  if (auto below = parts_.BodyBelowGround(x)) {
    report.failure = std::move(below);
    return report;
  }
  if (parts_.rotors) {
    if (auto failure = Touchdowns(t, x, events)) {
      report.failure = std::move(failure);
      return report;
    }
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
  if (parts_.rotors) CoupleRotors(t, x, events);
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
  const bool lifted = parts_.commander->Intent(n, t) == ContactIntent::kLift;
  coupled_[static_cast<std::size_t>(n)] = false;
  // update_legs: a free foot follows the body at its ordered angles.
  if (!leg.pinned) {
    parts_.HoldFree(n, leg, x, t);
    // new_contact: in the ground, it is pinned where it is, on the surface
    // (unless the commander lifts it).
    const double surface = parts_.ground->SurfaceZ(leg.foot[0], leg.foot[1]);
    if (!(leg.foot[2] > surface) || lifted) {
      parts_.UpdateFreeDrive(n, leg, t, state_.drive, x, events);
      return std::nullopt;
    }
    leg.pinned = true;
    leg.landed = true;
    leg.pin = Vector3d(leg.foot[0], leg.foot[1], surface);
    leg.foot = leg.pin;
    parts_.TouchdownEvents(n, t, leg.pin, events);
  }
  std::string why;
  PinnedLeg& pinned = pinned_[static_cast<std::size_t>(n)];
  if (!parts_.PinnedAtUpdate(n, leg, x, t, state_.drive, pinned, &why, events)) {
    return "leg " + std::to_string(n + 1) + ": " + why;
  }
  // still_in_contact: a force pulling the body down releases the foot, as
  // does a commander lifting the leg (with rotors: tested on the coupled
  // forces, CoupleRotors).
  if ((!parts_.rotors && pinned.force_world[2] > 0.0) || lifted) {
    Free(n, t, pinned, lifted, x, events);
    return std::nullopt;
  }
  leg.theta = pinned.theta;
  leg.rates = pinned.rates;
  leg.torque = pinned.torque;
  leg.force_world = pinned.force_world;
  leg.foot = leg.pin;
  if (parts_.rotors) {
    coupled_[static_cast<std::size_t>(n)] = true;  // summed once coupled
    return std::nullopt;
  }
  state_.force += pinned.force_body;
  state_.moment += pinned.foot_body.cross(pinned.force_body);
  rule_->AddPinnedLeg(n, pinned, state_.drive);
  return std::nullopt;
}

void HeldLegForces::Free(int n, double t, const PinnedLeg& pinned, bool lifted, Eigen::VectorXd& x,
                         std::vector<sim::Event>& events) {
  LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  leg.pinned = false;
  if (parts_.rotors) {
    // Its rotors go on from the pinned motion.
    RotorInertia::SetRotors(x, n, pinned.theta, pinned.rates);
    leg.theta = pinned.theta;
  } else {
    leg.theta = parts_.commander->Orders(n, t, leg);
  }
  // Its foot is where those angles put it: the recorded foot is always the
  // forward kinematics of the recorded angles.
  leg.foot = parts_.FreeFoot(n, leg, x, t);
  leg.torque.setZero();
  leg.force_world.setZero();
  events.push_back(lifted ? sim::Event::LiftOff(t, n + 1, pinned.force_world[2])
                          : sim::Event::Release(t, n + 1, pinned.force_world[2]));
  // Lifted, its drivers follow the transfer from now (the listing's
  // release keeps the pinned update's until the next one).
  if (lifted) parts_.UpdateFreeDrive(n, leg, t, state_.drive, x, events);
}

std::optional<std::string> HeldLegForces::Touchdowns(double t, Eigen::VectorXd& x,
                                                     std::vector<sim::Event>& events) {
  std::array<bool, kLegs> touching{};
  bool any = false;
  for (int n = 0; n < kLegs; ++n) {
    LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    if (leg.pinned || parts_.commander->Intent(n, t) == ContactIntent::kLift) continue;
    const Vector3d foot = parts_.FreeFoot(n, leg, x, t);
    const double surface = parts_.ground->SurfaceZ(foot[0], foot[1]);
    if (!(foot[2] > surface)) continue;
    leg.pinned = true;
    leg.landed = true;
    leg.pin = Vector3d(foot[0], foot[1], surface);
    leg.foot = leg.pin;
    parts_.TouchdownEvents(n, t, leg.pin, events);
    touching[static_cast<std::size_t>(n)] = true;
    any = true;
  }
  if (!any) return std::nullopt;
  return parts_.TouchdownImpact(x, state_.legs, touching, state_.rotors);
}

void HeldLegForces::CoupleRotors(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events) {
  Matrix6d mass;
  for (;;) {
    // The coupling changes the torques: from the motors' each time.
    std::array<PinnedLeg, kLegs> coupled;
    std::array<PinnedLeg*, kLegs> in_contact{};
    for (std::size_t n = 0; n < kLegs; ++n) {
      if (!coupled_[n]) continue;
      coupled[n] = pinned_[n];
      in_contact[n] = &coupled[n];
    }
    parts_.CoupleRotors(x, in_contact, state_.rotors, state_.force, state_.moment, &mass);
    bool released = false;
    for (int n = 0; n < kLegs; ++n) {
      const auto k = static_cast<std::size_t>(n);
      if (coupled_[k] && coupled[k].force_world[2] > 0.0) {
        Free(n, t, coupled[k], false, x, events);
        coupled_[k] = false;
        released = true;
      }
    }
    if (released) continue;
    for (int n = 0; n < kLegs; ++n) {
      const auto k = static_cast<std::size_t>(n);
      LegState& leg = state_.legs[k];
      if (!coupled_[k]) {
        if (!leg.pinned) {
          state_.rotors.acceleration[k] = parts_.FreeRotorAcceleration(n, x, state_.drive);
        }
        continue;
      }
      leg.torque = coupled[k].torque;
      leg.force_world = coupled[k].force_world;
      RotorInertia::SetRotors(x, n, coupled[k].theta, coupled[k].rates);
      rule_->AddPinnedLeg(n, coupled[k], state_.drive);
    }
    rule_->SetAddedMass(mass);
    return;
  }
}

}  // namespace aquasim::hexapod
