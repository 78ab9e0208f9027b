// Leg forces continuous in the state (see continuous_leg_forces.h).
#include "models/hexapod/continuous_leg_forces.h"

#include <limits>

#include "integrators/explicit_euler.h"

namespace aquasim::hexapod {

using Eigen::Vector3d;

ContinuousLegForces::ContinuousLegForces(const HexapodParts& parts, HexapodState& state)
    : parts_(parts), state_(state) {
  for (int n = 0; n < kLegs; ++n) {
    guards_.Add(
        "leg" + std::to_string(n + 1) + " contact", integrators::Crossing::kRising,
        [this, n](double t, const Eigen::VectorXd& x) { return ContactGuard(n, t, x); },
        [this, n](double t, Eigen::VectorXd& x) {
          if (!state_.legs[static_cast<std::size_t>(n)].pinned) {
            Touchdown(n, t, x);
            return true;
          }
          // Pulling: released if the foot leaves the ground (else it bears
          // on it still, and the update looks again).
          PinnedLeg pinned;
          if (!PinnedNow(n, x, pinned)) return false;
          if (!Separates(n, t, x, pinned, false)) return false;
          Release(n, t, pinned.force_world[2], x);
          return true;
        },
        // A free foot's contact moves with its orders.
        parts_.commander->OrdersDependOnTime());
  }
}

bool ContinuousLegForces::PinnedNow(int n, const Eigen::VectorXd& x, PinnedLeg& out) const {
  std::string why;
  return parts_.Pinned(n, state_.legs[static_cast<std::size_t>(n)], x, state_.drive, out, &why);
}

integrators::Evaluation ContinuousLegForces::Derivatives(double, const Eigen::VectorXd& x,
                                                         Eigen::VectorXd& xdot) {
  integrators::Evaluation evaluation;
  // The pinned legs' forces at this very state.
  Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
  for (int n = 0; n < kLegs; ++n) {
    const LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    if (!leg.pinned) continue;
    PinnedLeg pinned;
    if (!parts_.Pinned(n, leg, x, state_.drive, pinned, &evaluation.problem)) {
      xdot.setConstant(std::numeric_limits<double>::quiet_NaN());
      return evaluation;
    }
    force += pinned.force_body;
    moment += pinned.foot_body.cross(pinned.force_body);
  }
  parts_.body.Derivatives(x, force, moment, xdot);
  return evaluation;
}

double ContinuousLegForces::ContactGuard(int n, double t, const Eigen::VectorXd& x) const {
  const LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  if (!leg.pinned) {
    // (Also a foot the commander lifts: meeting the ground, it touches down.)
    const Vector3d foot = parts_.FreeFoot(n, state_.legs[static_cast<std::size_t>(n)], x, t);
    return foot[2] - parts_.ground->SurfaceZ(foot[0], foot[1]);  // > 0: in the ground
  }
  PinnedLeg pinned;
  // Out of reach: no sign change to locate (the update reports it).
  return PinnedNow(n, x, pinned) ? pinned.force_world[2] : -1.0;  // > 0: pulling down
}

bool ContinuousLegForces::Separates(int n, double t, const Eigen::VectorXd& x,
                                    const PinnedLeg& pinned, bool lifted) const {
  if (!lifted && parts_.drive->Release() == ReleaseRule::kListing) return true;
  // The body's accelerations at x under the other pinned legs.
  std::array<PinnedLeg, kLegs> others;
  std::array<PinnedLeg*, kLegs> in_contact{};
  Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
  for (int m = 0; m < kLegs; ++m) {
    const auto k = static_cast<std::size_t>(m);
    std::string why;
    if (m == n || !state_.legs[k].pinned ||
        !parts_.Pinned(m, state_.legs[k], x, state_.drive, others[k], &why)) {
      continue;
    }
    in_contact[k] = &others[k];
    force += others[k].force_body;
    moment += others[k].foot_body.cross(others[k].force_body);
  }
  const Vector6d acceleration = BodyAccelerationUnder(x, in_contact, force, moment);
  return parts_.Separates(n, state_.legs[static_cast<std::size_t>(n)], pinned,
                          parts_.BodyStepOn(x, acceleration), t, state_.drive, 0.0);
}

Vector6d ContinuousLegForces::BodyAccelerationUnder(const Eigen::VectorXd& x,
                                                    const std::array<PinnedLeg*, kLegs>&,
                                                    Vector3d& force, Vector3d& moment) const {
  Vector3d angular;
  const Vector3d linear = parts_.body.Acceleration(x, force, moment, angular);
  Vector6d acceleration;
  acceleration << linear, angular;
  return acceleration;
}

void ContinuousLegForces::Touchdown(int n, double t, Eigen::VectorXd& x) {
  LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  const Vector3d foot = parts_.FreeFoot(n, state_.legs[static_cast<std::size_t>(n)], x, t);
  parts_.TouchDown(n, leg, Vector3d(foot[0], foot[1], parts_.ground->SurfaceZ(foot[0], foot[1])), t,
                   state_.pending_events);
  AfterTouchdown(n, x);
}

void ContinuousLegForces::Release(int n, double t, double vertical_force, Eigen::VectorXd& x) {
  LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  StartFree(n, leg, x);
  leg.pinned = false;
  state_.pending_events.push_back(sim::Event::Release(t, n + 1, vertical_force));
}

bool ContinuousLegForces::CatchUpTouchdowns(double t, Eigen::VectorXd& x) {
  bool changed = false;
  for (int n = 0; n < kLegs; ++n) {
    // A free foot on or in the ground touches down (the listing's test is
    // depth > 0; at 0 exactly, a foot that starts on the ground, the
    // crossing lies at the start where no root function can see it).
    if (state_.legs[static_cast<std::size_t>(n)].pinned) continue;
    const Vector3d foot = parts_.FreeFoot(n, state_.legs[static_cast<std::size_t>(n)], x, t);
    if (foot[2] >= parts_.ground->SurfaceZ(foot[0], foot[1])) {
      Touchdown(n, t, x);
      changed = true;
    }
  }
  return changed;
}

bool ContinuousLegForces::CatchUpReleases(double t, Eigen::VectorXd& x,
                                          const std::array<bool, kLegs>& was_pinned,
                                          std::vector<sim::Event>& events) {
  bool changed = false;
  for (int n = 0; n < kLegs; ++n) {
    LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    // A foot pinned since before this update that pulls (its force from
    // UpdateLegOutputs, at this state) and that no root saw, or that the
    // commander lifts: released now, if it leaves the ground.
    const bool lifted = parts_.commander->Intent(n, t) == ContactIntent::kLift;
    // (Complementary: a lifted foot that still bears on the ground stays.)
    const bool listing = parts_.drive->Release() == ReleaseRule::kListing;
    if (!leg.pinned || !was_pinned[static_cast<std::size_t>(n)] ||
        !(leg.force_world[2] > 0.0 || (lifted && listing))) {
      continue;
    }
    PinnedLeg pinned;
    std::string why;
    if (!parts_.Pinned(n, leg, x, state_.drive, pinned, &why) ||
        !Separates(n, t, x, pinned, lifted)) {
      continue;
    }
    if (lifted) {
      StartFree(n, leg, x);
      leg.pinned = false;
      leg.lifted_off = true;
      state_.pending_events.push_back(sim::Event::LiftOff(t, n + 1, leg.force_world[2]));
    } else {
      Release(n, t, leg.force_world[2], x);
    }
    parts_.HoldFree(n, leg, x, t);
    parts_.UpdateFreeDrive(n, leg, t, state_.drive, x, events);
    FreeLegAtUpdate(n, x);
    // At this instant it is where it stood (see HeldLegForces::Free).
    if (lifted || parts_.drive->Release() == ReleaseRule::kComplementary) {
      leg.theta = pinned.theta;
      leg.foot = leg.pin;
    }
    changed = true;
  }
  return changed;
}

std::optional<std::string> ContinuousLegForces::UpdateLegOutputs(double t, const Eigen::VectorXd& x,
                                                                 std::vector<sim::Event>& events) {
  std::array<PinnedLeg, kLegs> legs;
  std::array<PinnedLeg*, kLegs> in_contact{};
  for (int n = 0; n < kLegs; ++n) {
    LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    if (!leg.pinned) {
      parts_.HoldFree(n, leg, x, t);
      parts_.UpdateFreeDrive(n, leg, t, state_.drive, x, events);
      FreeLegAtUpdate(n, x);
      continue;
    }
    std::string why;
    PinnedLeg& pinned = legs[static_cast<std::size_t>(n)];
    if (!parts_.PinnedAtUpdate(n, leg, x, t, state_.drive, pinned, &why, events)) {
      return "leg " + std::to_string(n + 1) + ": " + why;
    }
    in_contact[static_cast<std::size_t>(n)] = &pinned;
  }
  CoupleAtUpdate(x, in_contact);
  for (int n = 0; n < kLegs; ++n) {
    if (in_contact[static_cast<std::size_t>(n)] == nullptr) continue;
    LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    const PinnedLeg& pinned = legs[static_cast<std::size_t>(n)];
    leg.theta = pinned.theta;
    leg.rates = pinned.rates;
    leg.torque = pinned.torque;
    leg.force_world = pinned.force_world;
    leg.foot = leg.pin;
  }
  return std::nullopt;
}

sim::TickReport ContinuousLegForces::Update(double t, Eigen::VectorXd& x,
                                            std::vector<sim::Event>& events) {
  sim::TickReport report;
  // The drive's sampled controllers change V_s: the right-hand side changes.
  report.rhs_changed = parts_.drive->BeginUpdate(t, state_.drive);
  Forget();
  if (auto problem = parts_.UpdateProblem(t, x, state_.legs)) {
    report.failure = std::move(problem);
    return report;
  }
  std::array<bool, kLegs> was_pinned{};
  for (int n = 0; n < kLegs; ++n) {
    was_pinned[static_cast<std::size_t>(n)] = state_.legs[static_cast<std::size_t>(n)].pinned;
  }
  if (CatchUpTouchdowns(t, x)) report.rhs_changed = true;
  // In time order: the interval's located events, then this update's.
  const auto flush = [&] {
    events.insert(events.end(), state_.pending_events.begin(), state_.pending_events.end());
    state_.pending_events.clear();
  };
  flush();
  report.failure = UpdateLegOutputs(t, x, events);
  if (!report.failure && CatchUpReleases(t, x, was_pinned, events)) report.rhs_changed = true;
  flush();
  if (!report.failure && state_.drive.failure) report.failure = state_.drive.failure;
  return report;
}

}  // namespace aquasim::hexapod
