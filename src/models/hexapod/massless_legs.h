// Massless legs (the thesis's simplification (1); docs/model.md "Hexapod"):
// no state beyond the body's, a free leg's joints at their orders (or, where
// the drive cannot turn a joint as fast, lagging at the rate it can:
// LegState::follow), a pinned leg's torques passed to the body as forces
// (the force schemes held_leg_forces.h, continuous_leg_forces.h).
#pragma once

#include "models/hexapod/leg_dynamics.h"

namespace aquasim::hexapod {

class MasslessLegs final : public LegDynamics {
 public:
  int StateSize() const override;
  std::vector<integrators::StateComponent> StateComponents() const override { return {}; }
  Eigen::VectorXd InitialState(const Eigen::VectorXd& body,
                               const std::array<LegState, kLegs>&) const override {
    return body;
  }
  double AddKineticEnergy(const HexapodParts&, const Eigen::VectorXd&,
                          const std::array<LegState, kLegs>&, double energy) const override {
    return energy;
  }
  double AddJointKineticEnergy(const std::array<Eigen::Vector3d, kLegs>&,
                               double energy) const override {
    return energy;
  }
  Eigen::Vector3d FreeAngles(const HexapodParts& parts, int leg, const LegState& state,
                             const Eigen::VectorXd& x, double t) const override;
  Eigen::Vector3d FreeFoot(const HexapodParts& parts, int leg, const LegState& state,
                           const Eigen::VectorXd& x, double t) const override;
  void UpdateFreeDrive(const HexapodParts& parts, int leg, LegState& state, double t,
                       DriveState& drive, const Eigen::VectorXd& x,
                       std::vector<sim::Event>& events) const override;
  // Its orders a step on.
  Eigen::Vector3d FreedAnglesAStepOn(const HexapodParts& parts, int leg, const LegState& freed,
                                     const PinnedLeg& pinned, double t, const DriveState& drive,
                                     double implicit_period) const override;
  std::unique_ptr<ForceScheme> MakeForceScheme(const HexapodParts& parts,
                                               HexapodState& state) const override;
};

}  // namespace aquasim::hexapod
