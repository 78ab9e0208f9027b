// Leg forces continuous in the state (`leg_forces: continuous`;
// docs/model.md "Hexapod, force schemes"): the pinned legs' forces are
// computed from the state at every evaluation, and each leg has a guard,
// rising through zero: a free leg's foot depth below the ground surface
// (touchdown, pinned where it is on the surface) and a pinned leg's
// world-vertical ground force (release: it pulls the body down). Located
// events are handed to the run at the next update; at an update the legs'
// outputs are refreshed, the drive's controllers update, and contact changes
// no root could see are caught up (a foot that starts on the ground, a
// guard starting at zero, a commander lifting a leg). Fixed step: explicit
// Euler, with the guards tested at each step's end.
#pragma once

#include <array>

#include "integrators/guard.h"
#include "models/hexapod/force_scheme.h"
#include "models/hexapod/hexapod_parts.h"

namespace aquasim::hexapod {

class ContinuousLegForces final : public ForceScheme {
 public:
  ContinuousLegForces(const HexapodParts& parts, HexapodState& state);

  bool HeldOverIntervals() const override { return false; }
  sim::TickReport Update(double t, const Eigen::VectorXd& x,
                         std::vector<sim::Event>& events) override;
  void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override;
  const std::vector<integrators::Guard*>& Guards() override { return guards_.views(); }
  std::unique_ptr<integrators::Integrator> MakeFixedStepIntegrator(int substeps) override;
  // Only past 1e-7: a projection restarts CVODE.
  double ProjectionTolerance() const override { return 1e-7; }

 private:
  // A leg's guard at (t, x): foot depth while free, vertical force pinned.
  double ContactGuard(int n, double t, const Eigen::VectorXd& x) const;
  // Pins a free leg (touchdown) or frees a pinned one (release) at time t,
  // keeping the event until the next update.
  void Touchdown(int n, double t, const Eigen::VectorXd& x);
  void Release(int n, double t, double vertical_force);
  // At an update: contact changes no root located; true if a leg changed.
  bool CatchUpTouchdowns(double t, const Eigen::VectorXd& x);
  bool CatchUpReleases(double t, const Eigen::VectorXd& x,
                       const std::array<bool, kLegs>& was_pinned);
  // The legs' outputs (and the drive's update) at the update's state.
  std::optional<std::string> UpdateLegOutputs(double t, const Eigen::VectorXd& x,
                                              std::vector<sim::Event>& events);

  const HexapodParts& parts_;
  HexapodState& state_;
  integrators::GuardSet guards_;
};

}  // namespace aquasim::hexapod
