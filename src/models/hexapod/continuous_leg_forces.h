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
// With rotor inertia (rotor_inertia.h): the pinned legs are coupled through
// the rotors at every evaluation (the release guard on the coupled force),
// the free rotors turn under their motors, a touchdown is an impact on the
// state, and a released leg's rotors start from its pinned motion.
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
  sim::TickReport Update(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events) override;
  integrators::Evaluation Derivatives(double t, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) override;
  const std::vector<integrators::Guard*>& Guards() override { return guards_.views(); }
  // Only past 1e-7: a projection restarts CVODE.
  double ProjectionTolerance() const override { return 1e-7; }
  void StateRestored() override { coupling_.valid = false; }

 private:
  // A leg's guard at (t, x): foot depth while free, vertical force pinned.
  double ContactGuard(int n, double t, const Eigen::VectorXd& x) const;
  // Pins a free leg (touchdown) or frees a pinned one (release) at time t,
  // keeping the event until the next update.
  void Touchdown(int n, double t, Eigen::VectorXd& x);
  // Whether pinned leg n (`pinned` at x) leaves the ground if freed at t,
  // the body moving on under the other pinned legs (HexapodParts::Separates;
  // under the listing's rule a pulling foot always does, JointDrive::Release).
  bool Separates(int n, double t, const Eigen::VectorXd& x, const PinnedLeg& pinned,
                 bool lifted) const;
  void Release(int n, double t, double vertical_force, Eigen::VectorXd& x);
  // At an update: contact changes no root located; true if a leg changed.
  bool CatchUpTouchdowns(double t, Eigen::VectorXd& x);
  bool CatchUpReleases(double t, Eigen::VectorXd& x, const std::array<bool, kLegs>& was_pinned,
                       std::vector<sim::Event>& events);
  // The legs' outputs (and the drive's update) at the update's state.
  std::optional<std::string> UpdateLegOutputs(double t, const Eigen::VectorXd& x,
                                              std::vector<sim::Event>& events);
  // With rotors: the pinned legs at x coupled through the rotors (kept for
  // the guards and the right-hand side at the same x and mode; ok false
  // with the problem when a leg cannot be evaluated).
  struct Coupling {
    Eigen::VectorXd x;
    bool valid = false, ok = false;
    std::array<PinnedLeg, kLegs> legs;
    Eigen::Vector3d force, moment;
    RotorState rotors;
    std::string problem;
  };
  const Coupling& CoupledAt(const Eigen::VectorXd& x) const;
  void RotorDerivatives(const Eigen::VectorXd& x, const Coupling& c, Eigen::VectorXd& xdot) const;

  const HexapodParts& parts_;
  HexapodState& state_;
  integrators::GuardSet guards_;
  mutable Coupling coupling_;
};

}  // namespace aquasim::hexapod
