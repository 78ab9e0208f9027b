// The listing's held leg forces (held_leg_forces.h) for legs with inertia at
// their joints (inertial_legs.h; docs/model.md "Rotor inertia"): the update
// first pins every free foot in the ground and takes the touchdowns' joint
// impact, then the pinned legs' torques are coupled through the rotors'
// inertia (the release test on the coupled forces, the coupling redone
// without a released leg); the pinned rotors' accelerations are held, the
// free rotors' follow their motors at every step (their damping implicit
// over the update with held_implicit). The semi-implicit step moves the
// rotors' rates with the body's velocities, their angles with its pose.
#pragma once

#include "models/hexapod/held_leg_forces.h"
#include "models/hexapod/inertial_legs.h"

namespace aquasim::hexapod {

class HeldInertialLegForces final : public HeldLegForces {
 public:
  HeldInertialLegForces(const HexapodParts& parts, const InertialLegs& legs, HexapodState& state,
                        std::unique_ptr<HeldForceRule> rule)
      : HeldLegForces(parts, state, std::move(rule)), inertia_(legs) {}

  // The whole state's rates for an integrator that is not the semi-implicit
  // step (CVODE, explicit Euler): the body's under the held forces, a
  // pinned leg's rotors at their held accelerations, a free leg's under
  // their motors, every rotor angle at its rate.
  integrators::Evaluation Derivatives(double t, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) override;
  // The body's velocities and the 18 rotor rates.
  int VelocityCount() const override { return 6 + kJoints; }
  void VelocityRates(double t, const Eigen::VectorXd& x, double* rates) override;
  void MoveConfiguration(double h, Eigen::VectorXd& x) const override;

 private:
  // The free feet in the ground pinned, and their impact.
  std::optional<std::string> PinFeetInTheGround(double t, Eigen::VectorXd& x,
                                                std::vector<sim::Event>& events) override;
  bool PullsOnItsOwn(const PinnedLeg&) const override { return false; }
  void ShowBearingBefore(int) override {}
  // The pinned legs coupled, released if they pull, summed.
  void ReleaseAndHold(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events) override;
  // Its rotors go on from the pinned motion.
  void StartFree(int n, const PinnedLeg& pinned, Eigen::VectorXd& x) const override {
    RotorInertia::SetRotors(x, n, pinned.theta, pinned.rates);
  }

  // The rotors' accelerations at x: a pinned leg's held, a free leg's from
  // its motors now (its damping implicit over `implicit_period`, or not).
  Eigen::Vector3d RotorAcceleration(int n, const Eigen::VectorXd& x, double implicit_period) const;

  const InertialLegs& inertia_;
};

}  // namespace aquasim::hexapod
