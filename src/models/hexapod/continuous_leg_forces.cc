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
          std::string why;
          PinnedLeg pinned;
          const bool ok = parts_.Pinned(n, state_.legs[static_cast<std::size_t>(n)], x,
                                        state_.drive, pinned, &why);
          Release(n, t, ok ? pinned.force_world[2] : 0.0);
          return true;
        });
  }
}

std::unique_ptr<integrators::Integrator> ContinuousLegForces::MakeFixedStepIntegrator(
    int substeps) {
  return std::make_unique<integrators::ExplicitEuler>(substeps);
}

void ContinuousLegForces::Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) {
  // The pinned legs' forces at this very state.
  Vector3d force = Vector3d::Zero(), moment = Vector3d::Zero();
  state_.evaluation_problem.clear();
  for (int n = 0; n < kLegs; ++n) {
    const LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    if (!leg.pinned) continue;
    PinnedLeg pinned;
    if (!parts_.Pinned(n, leg, x, state_.drive, pinned, &state_.evaluation_problem)) {
      xdot.setConstant(std::numeric_limits<double>::quiet_NaN());
      return;
    }
    force += pinned.force_body;
    moment += pinned.foot_body.cross(pinned.force_body);
  }
  parts_.body.Derivatives(x, force, moment, xdot);
}

double ContinuousLegForces::ContactGuard(int n, double t, const Eigen::VectorXd& x) const {
  const LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  if (!leg.pinned) {
    // A foot the commander lifts does not touch down.
    if (parts_.commander->Intent(n, t) == ContactIntent::kLift) return -1.0;
    const Vector3d foot = parts_.FreeFoot(n, state_.legs[static_cast<std::size_t>(n)], x, t);
    return foot[2] - parts_.ground->SurfaceZ(foot[0], foot[1]);  // > 0: in the ground
  }
  std::string why;
  PinnedLeg pinned;
  // Out of reach: no sign change to locate (the update reports it).
  return parts_.Pinned(n, leg, x, state_.drive, pinned, &why) ? pinned.force_world[2]
                                                              : -1.0;  // > 0: pulling down
}

void ContinuousLegForces::Touchdown(int n, double t, const Eigen::VectorXd& x) {
  LegState& leg = state_.legs[static_cast<std::size_t>(n)];
  const Vector3d foot = parts_.FreeFoot(n, state_.legs[static_cast<std::size_t>(n)], x, t);
  leg.pinned = true;
  leg.landed = true;
  leg.pin = Vector3d(foot[0], foot[1], parts_.ground->SurfaceZ(foot[0], foot[1]));
  parts_.TouchdownEvents(n, t, leg.pin, state_.pending_events);
}

void ContinuousLegForces::Release(int n, double t, double vertical_force) {
  state_.legs[static_cast<std::size_t>(n)].pinned = false;
  state_.pending_events.push_back(sim::Event::Release(t, n + 1, vertical_force));
}

bool ContinuousLegForces::CatchUpTouchdowns(double t, const Eigen::VectorXd& x) {
  bool changed = false;
  for (int n = 0; n < kLegs; ++n) {
    // A free foot on or in the ground touches down (the listing's test is
    // depth > 0; at 0 exactly, a foot that starts on the ground, the
    // crossing lies at the start where no root function can see it).
    if (state_.legs[static_cast<std::size_t>(n)].pinned ||
        parts_.commander->Intent(n, t) == ContactIntent::kLift) {
      continue;
    }
    const Vector3d foot = parts_.FreeFoot(n, state_.legs[static_cast<std::size_t>(n)], x, t);
    if (foot[2] >= parts_.ground->SurfaceZ(foot[0], foot[1])) {
      Touchdown(n, t, x);
      changed = true;
    }
  }
  return changed;
}

bool ContinuousLegForces::CatchUpReleases(double t, const Eigen::VectorXd& x,
                                          const std::array<bool, kLegs>& was_pinned) {
  bool changed = false;
  for (int n = 0; n < kLegs; ++n) {
    LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    // A foot pinned since before this update that pulls (its force from
    // UpdateLegOutputs, at this state) and that no root saw, or that the
    // commander lifts: released now.
    const bool lifted = parts_.commander->Intent(n, t) == ContactIntent::kLift;
    if (!leg.pinned || !was_pinned[static_cast<std::size_t>(n)] ||
        !(leg.force_world[2] > 0.0 || lifted)) {
      continue;
    }
    if (lifted) {
      leg.pinned = false;
      state_.pending_events.push_back(sim::Event::LiftOff(t, n + 1, leg.force_world[2]));
    } else {
      Release(n, t, leg.force_world[2]);
    }
    parts_.HoldFree(n, leg, x, t);
    if (lifted) parts_.UpdateFreeDrive(n, leg, t, state_.drive);
    changed = true;
  }
  return changed;
}

std::optional<std::string> ContinuousLegForces::UpdateLegOutputs(double t, const Eigen::VectorXd& x,
                                                                 std::vector<sim::Event>& events) {
  for (int n = 0; n < kLegs; ++n) {
    LegState& leg = state_.legs[static_cast<std::size_t>(n)];
    if (!leg.pinned) {
      parts_.HoldFree(n, leg, x, t);
      parts_.UpdateFreeDrive(n, leg, t, state_.drive);
      continue;
    }
    std::string why;
    PinnedLeg pinned;
    if (!parts_.PinnedAtUpdate(n, leg, x, t, state_.drive, pinned, &why, events)) {
      return "leg " + std::to_string(n + 1) + ": " + why;
    }
    leg.theta = pinned.theta;
    leg.rates = pinned.rates;
    leg.torque = pinned.torque;
    leg.force_world = pinned.force_world;
    leg.foot = leg.pin;
  }
  return std::nullopt;
}

sim::TickReport ContinuousLegForces::Update(double t, const Eigen::VectorXd& x,
                                            std::vector<sim::Event>& events) {
  sim::TickReport report;
  // The drive's sampled controllers change V_s: the right-hand side changes.
  report.rhs_changed = parts_.drive->BeginUpdate(t, state_.drive);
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
  if (!report.failure && CatchUpReleases(t, x, was_pinned)) report.rhs_changed = true;
  flush();
  if (!report.failure && state_.drive.failure) report.failure = state_.drive.failure;
  return report;
}

}  // namespace aquasim::hexapod
