// The Aquarobot hexapod (Chapter V, Appendix D; Chapter VII.B for the servo
// joints; docs/model.md "Hexapod") as a hybrid model composed of parts,
// each behind an interface (hexapod_parts.h): the rigid body
// (rigid_body.h), six massless legs (leg_kinematics.h, pinned_leg.h), a
// joint drive (joint_drive.h: spring-dampers or servos), a ground
// (ground.h), a commander (commander.h: hold the stance, joint
// trajectories) and a force scheme (force_scheme.h: held per update as the
// listing, or continuous in the state). What changes during a run is one
// copyable state (hexapod_state.h); the outputs are named signals
// (hexapod_signals.h), written and measured through the layout the model
// is built with (hexapod_layout.h).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "integrators/explicit_euler.h"
#include "models/hexapod/force_scheme.h"
#include "models/hexapod/hexapod_layout.h"
#include "models/hexapod/hexapod_parts.h"
#include "models/hexapod/hexapod_signals.h"
#include "models/hexapod/hexapod_state.h"
#include "sim/hybrid_model.h"

namespace aquasim::hexapod {

class Hexapod final : public sim::HybridModel {
 public:
  static constexpr int kLegs = hexapod::kLegs;
  // `height_tolerance`: the settling band of the height metrics [m];
  // `layout`: the one of `params` (MakeHexapodLayout; made here if null,
  // from the parts' drive).
  explicit Hexapod(const HexapodParams& params, double height_tolerance = 0.001,
                   std::shared_ptr<const HexapodLayout> layout = nullptr);
  // With parts other than those the parameters select (e.g. another ground).
  Hexapod(HexapodParts parts, double height_tolerance,
          std::shared_ptr<const HexapodLayout> layout = nullptr);

  // The signals and metrics of a hexapod with the parameters `params`.
  static std::vector<sim::Channel> ChannelsFor(const HexapodParams& params);
  static sim::MetricsLayout MetricsFor(const HexapodParams& params);

  // The body's 18 and the legs' after them (54 with rotor inertia).
  int StateSize() const override { return parts_.leg_dynamics->StateSize(); }
  Eigen::VectorXd InitialState() const override;
  std::vector<integrators::StateComponent> StateComponents() const override;
  double ControlPeriod() const override { return parts_.params.update_period; }
  bool HeldOverIntervals() const override { return scheme_->HeldOverIntervals(); }
  integrators::Evaluation Derivatives(double t, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) override {
    return scheme_->Derivatives(t, x, xdot);
  }
  const std::vector<integrators::Guard*>& Guards() override { return scheme_->Guards(); }
  integrators::MechanicalSystem* Mechanical() override { return scheme_->Mechanical(); }
  // The model's fixed-step scheme (`integrator: euler`), `substeps` steps a
  // period (for tests and benchmarks that build models by hand).
  std::unique_ptr<integrators::Integrator> MakeFixedStepIntegrator(int substeps) {
    integrators::EulerConfig euler;
    euler.substeps = substeps;
    return euler.Build(*this);
  }
  // The attitude back to the nearest rotation: a variable-step integrator's
  // R drifts from orthonormal.
  void Project(Eigen::VectorXd& x) const override {
    RigidBody::Project(x, scheme_->ProjectionTolerance());
  }
  sim::TickReport ControlTick(double t, Eigen::VectorXd& x,
                              std::vector<sim::Event>& events) override {
    return scheme_->Update(t, x, events);
  }
  void Outputs(double t, const Eigen::VectorXd& x, double* y) override;
  std::unique_ptr<sim::MetricsObserver> MakeMetricsObserver() const override;
  // Energy [J]: kinetic (the body's and the legs', LegDynamics), potential
  // (height above z = 0), the drive's stored.
  double Energy(const Eigen::VectorXd& x) const;
  // The robot is passive after release (springs store, dampers dissipate):
  // its energy cannot rise above the initial one. Bound: the initial energy
  // plus that of a further 10 m drop.
  std::optional<sim::EnergyGuard> DivergenceGuard(const Eigen::VectorXd& initial) const override;
  std::unique_ptr<sim::ModelState> SaveState() const override {
    return std::make_unique<sim::StateCopy<HexapodState>>(state_);
  }
  void RestoreState(const sim::ModelState& state) override {
    state_ = sim::StateOf<HexapodState>(state);
    scheme_->StateRestored();
  }

  const HexapodParams& params() const { return parts_.params; }
  const HexapodParts& parts() const { return parts_; }
  const HexapodState& state() const { return state_; }
  // What it records and measures (its signals' and metrics' places).
  const HexapodLayout& layout() const { return *layout_; }
  // The stance body z at which the level feet just touch (−0.8002 m).
  double TouchingBodyZ() const { return parts_.TouchingBodyZ(); }

 private:
  // With its layout made (or given).
  Hexapod(HexapodParts&& parts, const std::shared_ptr<const HexapodLayout>& layout,
          double height_tolerance);

  HexapodParts parts_;
  HexapodState state_;
  std::shared_ptr<const HexapodLayout> layout_;
  std::unique_ptr<ForceScheme> scheme_;
  double height_tolerance_;
};

}  // namespace aquasim::hexapod
