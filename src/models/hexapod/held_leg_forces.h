// The listing's force scheme (update_aquarobot, Appendix D; docs/model.md
// "Hexapod, force schemes"): at each update, in leg order, a free foot
// follows the body at its ordered angles and touches down (pinned where it
// is, on the ground) once it is in the ground; a pinned leg's angles come
// from the inverse kinematics of its pin, its rates from eq 5.22, its drive
// gives the torques and so the ground force, and a leg pulling the body
// down (world-vertical force > 0) is released. The sum of the pinned legs'
// forces and moments r×f is held until the next update (as it is, or with
// the joints' damping implicit: held_force_rule.h). Fixed step: the
// semi-implicit update (semi_implicit_euler.h): accelerations from the held
// forces, then the velocities, then the pose with the new velocities.
// With rotor inertia (rotor_inertia.h): the update first pins every free
// foot in the ground and takes the touchdowns' impact, then the pinned
// legs' torques are coupled through the rotors' inertia (the release test
// on the coupled forces, the coupling redone without a released leg); the
// pinned rotors' accelerations are held, the free rotors' follow their
// motors at every step (their damping implicit over the update with
// held_implicit).
#pragma once

#include <memory>

#include "integrators/semi_implicit_euler.h"
#include "models/hexapod/force_scheme.h"
#include "models/hexapod/held_force_rule.h"
#include "models/hexapod/hexapod_parts.h"

namespace aquasim::hexapod {

class HeldLegForces final : public ForceScheme, public integrators::MechanicalSystem {
 public:
  // `rule`: what is held (held_force_rule.h).
  HeldLegForces(const HexapodParts& parts, HexapodState& state, std::unique_ptr<HeldForceRule> rule)
      : parts_(parts), state_(state), rule_(std::move(rule)) {}

  bool HeldOverIntervals() const override { return true; }
  sim::TickReport Update(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events) override;
  integrators::Evaluation Derivatives(double, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) override {
    parts_.body.Derivatives(x, state_.force, state_.moment, xdot);
    return {};
  }
  const std::vector<integrators::Guard*>& Guards() override { return no_guards_; }
  integrators::MechanicalSystem* Mechanical() override { return this; }
  double ProjectionTolerance() const override { return 0.0; }

  int VelocityOffset() const override { return RigidBody::kVelocity; }
  int VelocityCount() const override { return parts_.rotors ? 6 + kJoints : 6; }
  void VelocityRates(double t, const Eigen::VectorXd& x, double* rates) override;
  void MoveConfiguration(double h, Eigen::VectorXd& x) const override;

 private:
  // One leg at the update: its contact, outputs and its share of F and M;
  // the failure, if it cannot be evaluated.
  std::optional<std::string> UpdateLeg(int n, double t, Eigen::VectorXd& x,
                                       std::vector<sim::Event>& events);
  // With rotors: the free feet in the ground pinned, and their impact.
  std::optional<std::string> Touchdowns(double t, Eigen::VectorXd& x,
                                        std::vector<sim::Event>& events);
  // With rotors: the pinned legs coupled, released if they pull, summed.
  void CoupleRotors(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events);
  // Without rotors: the legs that wish to leave the ground leave it if they
  // separate, decided together (HexapodParts::LeavingLegs); the others bear.
  void ReleaseTogether(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events);
  // The body's accelerations over the update if the legs in `gone` left
  // the ground: a rule of this update's kind holding the other coupled legs
  // of `legs` (with the rotors' `added_mass`, if given), from the sums
  // `force`, `moment` (body frame) of those legs.
  Vector6d TrialAcceleration(const std::array<PinnedLeg, kLegs>& legs,
                             const std::array<bool, kLegs>& gone, const Eigen::VectorXd& x,
                             Eigen::Vector3d force, Eigen::Vector3d moment,
                             const Matrix6d* added_mass) const;
  // Pinned leg n bears on the ground over the update: its outputs, and its
  // force and moment into the held sums.
  void Bear(int n);
  // A pinned leg leaving the ground at t (pulling, or lifted).
  void Free(int n, double t, const PinnedLeg& pinned, bool lifted, Eigen::VectorXd& x,
            std::vector<sim::Event>& events);

  const HexapodParts& parts_;
  HexapodState& state_;
  std::unique_ptr<HeldForceRule> rule_;
  std::vector<integrators::Guard*> no_guards_;
  std::array<PinnedLeg, kLegs> pinned_;  // with rotors: this update's pinned legs
  std::array<bool, kLegs> coupled_{};    // and which of them stay pinned
  std::array<bool, kLegs> wishing_{};    // pinned legs that would leave (ReleaseTogether)
};

}  // namespace aquasim::hexapod
