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
  sim::TickReport Update(double t, const Eigen::VectorXd& x,
                         std::vector<sim::Event>& events) override;
  void Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    parts_.body.Derivatives(x, state_.force, state_.moment, xdot);
  }
  const std::vector<integrators::Guard*>& Guards() override { return no_guards_; }
  std::unique_ptr<integrators::Integrator> MakeFixedStepIntegrator(int substeps) override {
    return std::make_unique<integrators::SemiImplicitEuler>(*this, substeps);
  }
  double ProjectionTolerance() const override { return 0.0; }

  int VelocityOffset() const override { return RigidBody::kVelocity; }
  int VelocityCount() const override { return 6; }
  void VelocityRates(double t, const Eigen::VectorXd& x, double* rates) override;
  void MoveConfiguration(double h, Eigen::VectorXd& x) const override { RigidBody::MovePose(h, x); }

 private:
  // One leg at the update: its contact, outputs and its share of F and M;
  // the failure, if it cannot be evaluated.
  std::optional<std::string> UpdateLeg(int n, double t, const Eigen::VectorXd& x,
                                       std::vector<sim::Event>& events);

  const HexapodParts& parts_;
  HexapodState& state_;
  std::unique_ptr<HeldForceRule> rule_;
  std::vector<integrators::Guard*> no_guards_;
};

}  // namespace aquasim::hexapod
