// Legs with inertia at their joints: the rotors' reflected inertia
// (rotor_inertia.h: Chapter VII.B's added mass; docs/model.md "Rotor
// inertia"). The state carries every joint's rotor rate and angle after the
// body's 18; a free leg's joints are those states, turned by their motors
// (I·θ̈ = τ_motor(θ̇)) and sampled by the drive as a pinned leg's joints
// are; a pinned leg's rotors move with the body, and the pinned legs are
// coupled into the body's equations through the rotors (the force schemes
// held_inertial_leg_forces.h, continuous_inertial_leg_forces.h, with the
// operations below: the coupling, the touchdown impact, a release).
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "models/hexapod/leg_dynamics.h"
#include "models/hexapod/rotor_inertia.h"

namespace aquasim::hexapod {

class InertialLegs final : public LegDynamics {
 public:
  explicit InertialLegs(RotorInertia rotors) : rotors_(std::move(rotors)) {}

  int StateSize() const override { return RotorInertia::kStateSize; }
  std::vector<integrators::StateComponent> StateComponents() const override {
    return RotorInertia::StateComponents();
  }
  // The rotors at rest at the legs' first orders.
  Eigen::VectorXd InitialState(const Eigen::VectorXd& body,
                               const std::array<LegState, kLegs>& legs) const override;
  double AddKineticEnergy(const HexapodParts& parts, const Eigen::VectorXd& x,
                          const std::array<LegState, kLegs>& legs, double energy) const override;
  double AddJointKineticEnergy(const std::array<Eigen::Vector3d, kLegs>& rates,
                               double energy) const override {
    for (const Eigen::Vector3d& leg : rates) energy += rotors_.KineticEnergy(leg);
    return energy;
  }
  // The rotors' angles in x.
  Eigen::Vector3d FreeAngles(const HexapodParts& parts, int leg, const LegState& state,
                             const Eigen::VectorXd& x, double t) const override;
  Eigen::Vector3d FreeFoot(const HexapodParts& parts, int leg, const LegState& state,
                           const Eigen::VectorXd& x, double t) const override;
  // The drivers sample the rotors as they sample a pinned leg's joints; the
  // leg's rates are the rotors'.
  void UpdateFreeDrive(const HexapodParts& parts, int leg, LegState& state, double t,
                       DriveState& drive, const Eigen::VectorXd& x,
                       std::vector<sim::Event>& events) const override;
  // Its rotors from the pinned motion under their motors, their drivers
  // sampling them against the free leg's orders, as the step moves them:
  // rates first, then angles.
  Eigen::Vector3d FreedAnglesAStepOn(const HexapodParts& parts, int leg, const LegState& freed,
                                     const PinnedLeg& pinned, double t, const DriveState& drive,
                                     double implicit_period) const override;
  std::unique_ptr<ForceScheme> MakeForceScheme(const HexapodParts& parts,
                                               HexapodState& state) const override;

  // A free leg's rotor accelerations [rad/s²] at x: I·θ̈ = τ_motor(θ̇); with
  // `implicit_period` h > 0, the rate-dependent torque taken implicitly
  // over h: θ̈ = τ/(I − h·∂τ/∂θ̇).
  Eigen::Vector3d FreeAcceleration(const HexapodParts& parts, int leg, const Eigen::VectorXd& x,
                                   const DriveState& drive, double implicit_period = 0.0) const;
  // The pinned legs (pinned[n] non-null) coupled through the rotors'
  // inertia at x (RotorInertia::Couple): their torques and forces less the
  // rotors' inertial torques, the accelerations into `rotor_state`, the
  // sums into `force`, `moment`; returns the body's accelerations.
  Vector6d Couple(const HexapodParts& parts, const Eigen::VectorXd& x,
                  const std::array<PinnedLeg*, kLegs>& pinned, RotorState& rotor_state,
                  Eigen::Vector3d& force, Eigen::Vector3d& moment, Matrix6d* mass = nullptr) const;
  // The touchdown impact of the legs in `touching` (already pinned in
  // `legs`) at x: x's velocities and pinned rotors jump
  // (RotorInertia::Impact), the energy absorbed is added to `rotor_state`.
  // The failure if a pinned leg's kinematics cannot be had.
  std::optional<std::string> TouchdownImpact(const HexapodParts& parts, Eigen::VectorXd& x,
                                             const std::array<LegState, kLegs>& legs,
                                             const std::array<bool, kLegs>& touching,
                                             RotorState& rotor_state) const;
  // The rotors of a leg that leaves the ground start from its pinned
  // motion: its angles and joint rates at x (kept where it is out of reach).
  void Release(const HexapodParts& parts, int leg, const LegState& state, Eigen::VectorXd& x) const;
  const RotorInertia& rotors() const { return rotors_; }

 private:
  RotorInertia rotors_;
};

}  // namespace aquasim::hexapod
