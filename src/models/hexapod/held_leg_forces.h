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
// This class is the scheme for massless legs (massless_legs.h); with
// inertia at the joints the update couples the legs instead
// (held_inertial_leg_forces.h), through the hooks below.
#pragma once

#include <memory>

#include "integrators/semi_implicit_euler.h"
#include "models/hexapod/force_scheme.h"
#include "models/hexapod/held_force_rule.h"
#include "models/hexapod/hexapod_parts.h"

namespace aquasim::hexapod {

class HeldLegForces : public ForceScheme, public integrators::MechanicalSystem {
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
  // The body's: its velocities' rates from the held forces, its pose.
  int VelocityCount() const override { return 6; }
  void VelocityRates(double t, const Eigen::VectorXd& x, double* rates) override;
  void MoveConfiguration(double h, Eigen::VectorXd& x) const override;

 protected:
  // Where the legs' dynamics change the update (held_inertial_leg_forces.h):
  // the free feet in the ground pinned before the legs are updated (for a
  // joint impact), or, by default, each at its leg's update.
  virtual std::optional<std::string> PinFeetInTheGround(double, Eigen::VectorXd&,
                                                        std::vector<sim::Event>&) {
    return std::nullopt;
  }
  // Whether a pinned leg wishes to leave at its own update, on its own
  // force pulling the body down (by default), or only on the coupled
  // forces once every leg is in.
  virtual bool PullsOnItsOwn(const PinnedLeg& pinned) const { return pinned.force_world[2] > 0.0; }
  // The update failing at leg n: the legs before it shown bearing as they
  // stood (by default; coupled legs are summed only once all are in).
  virtual void ShowBearingBefore(int n);
  // Once every leg is in: the legs that leave, and the held forces of those
  // that stay (by default ReleaseTogether).
  virtual void ReleaseAndHold(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events) {
    ReleaseTogether(t, x, events);
  }
  // A leg leaving the ground: what of the state starts from its pinned
  // motion (nothing by default).
  virtual void StartFree(int, const PinnedLeg&, Eigen::VectorXd&) const {}

  // One leg at the update: its contact, outputs and its share of F and M;
  // the failure, if it cannot be evaluated.
  std::optional<std::string> UpdateLeg(int n, double t, Eigen::VectorXd& x,
                                       std::vector<sim::Event>& events);
  // The legs that wish to leave the ground leave it if they separate,
  // decided together (HexapodParts::LeavingLegs); the others bear.
  void ReleaseTogether(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events);
  // The body's accelerations over the update if the legs in `gone` left
  // the ground: a rule of this update's kind holding the other coupled legs
  // of `legs` (with the legs' `added_mass`, if given), from the sums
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
  std::array<PinnedLeg, kLegs> pinned_;  // this update's pinned legs
  std::array<bool, kLegs> coupled_{};    // and which of them stay pinned
  std::array<bool, kLegs> wishing_{};    // pinned legs that would leave (ReleaseTogether)
};

}  // namespace aquasim::hexapod
