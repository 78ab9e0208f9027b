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
// This class is the scheme for massless legs (massless_legs.h); legs with
// inertia at the joints couple the legs through the hooks below
// (continuous_inertial_leg_forces.h).
#pragma once

#include <array>

#include "integrators/guard.h"
#include "models/hexapod/force_scheme.h"
#include "models/hexapod/hexapod_parts.h"

namespace aquasim::hexapod {

class ContinuousLegForces : public ForceScheme {
 public:
  ContinuousLegForces(const HexapodParts& parts, HexapodState& state);

  bool HeldOverIntervals() const override { return false; }
  sim::TickReport Update(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events) override;
  integrators::Evaluation Derivatives(double t, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) override;
  const std::vector<integrators::Guard*>& Guards() override { return guards_.views(); }
  // Only past 1e-7: a projection restarts CVODE.
  double ProjectionTolerance() const override { return 1e-7; }
  void StateRestored() override { Forget(); }

 protected:
  // Where the legs' dynamics change the scheme (continuous_inertial_leg_forces.h).
  // Pinned leg n at x, its torques the drive's (false: out of reach).
  virtual bool PinnedNow(int n, const Eigen::VectorXd& x, PinnedLeg& out) const;
  // The body's accelerations at x under the pinned legs `in_contact`,
  // whose forces and moments sum to `force`, `moment` (body frame).
  virtual Vector6d BodyAccelerationUnder(const Eigen::VectorXd& x,
                                         const std::array<PinnedLeg*, kLegs>& in_contact,
                                         Eigen::Vector3d& force, Eigen::Vector3d& moment) const;
  // Leg n just pinned (touchdown), or leaving the ground (its state still
  // the pinned one's): what of the state jumps or starts from the pinned
  // motion (nothing by default).
  virtual void AfterTouchdown(int, Eigen::VectorXd&) {}
  virtual void StartFree(int, const LegState&, Eigen::VectorXd&) {}
  // A free leg at an update, after its drive's (nothing by default).
  virtual void FreeLegAtUpdate(int, const Eigen::VectorXd&) {}
  // The pinned legs' outputs at an update, once all are in (as they are
  // by default).
  virtual void CoupleAtUpdate(const Eigen::VectorXd&, const std::array<PinnedLeg*, kLegs>&) {}
  // Anything kept from evaluations is stale: an update, a contact change,
  // a restored state (nothing kept by default).
  virtual void Forget() {}

  const HexapodParts& parts_;
  HexapodState& state_;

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

  integrators::GuardSet guards_;
};

}  // namespace aquasim::hexapod
