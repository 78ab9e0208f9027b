// How the hexapod's legs move and what their motion costs the body, a part
// chosen once when the parts are built (docs/model.md "Rotor inertia";
// docs/design-notes.md "Models as parts"): massless legs (the thesis's
// simplification (1), massless_legs.h: a free leg's joints follow their
// orders, a pinned leg passes its joint torques to the body as forces) or
// legs with inertia at their joints (inertial_legs.h: the rotors' reflected
// inertia, Chapter VII.B's added mass). The part owns its tail of the state
// after the body's 18, the free legs' motion and how the drive samples
// them, the legs' share of the kinetic energy, and makes the force schemes
// that fit it (the coupling into the body's equations, the touchdown
// impact and release are theirs: force_scheme.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <vector>

#include "integrators/continuous_system.h"
#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/pinned_leg.h"

namespace aquasim::hexapod {

struct HexapodParts;
class ForceScheme;
class JointDrive;
class RigidBody;

class LegDynamics {
 public:
  virtual ~LegDynamics() = default;

  // The whole state's size: the body's 18 and the part's after them.
  virtual int StateSize() const = 0;
  // The part's state components (after the body's).
  virtual std::vector<integrators::StateComponent> StateComponents() const = 0;
  // The initial state: the body's, and the part's with the legs at their
  // first orders and at rest.
  virtual Eigen::VectorXd InitialState(const Eigen::VectorXd& body,
                                       const std::array<LegState, kLegs>& legs) const = 0;
  // `energy` [J] plus the legs' kinetic energy at x, leg by leg: a pinned
  // leg's joints moving with the body (its kinematics at x), a free one's
  // as the state says.
  virtual double AddKineticEnergy(const HexapodParts& parts, const Eigen::VectorXd& x,
                                  const std::array<LegState, kLegs>& legs, double energy) const = 0;

  // `energy` [J] plus the legs' kinetic energy at the joint rates `rates`
  // (leg by leg, as recorded: the drive's `legN_rateJ`); the energy
  // metrics' share of the legs.
  virtual double AddJointKineticEnergy(const std::array<Eigen::Vector3d, kLegs>& rates,
                                       double energy) const = 0;

  // A free leg's joint angles at time t and state x.
  virtual Eigen::Vector3d FreeAngles(const HexapodParts& parts, int leg, const LegState& state,
                                     const Eigen::VectorXd& x, double t) const = 0;
  // A free leg's foot at those angles, in world coordinates.
  virtual Eigen::Vector3d FreeFoot(const HexapodParts& parts, int leg, const LegState& state,
                                   const Eigen::VectorXd& x, double t) const = 0;
  // A free leg's drive at an update: its controllers follow the orders
  // (HexapodParts::UpdateFreeDrive).
  virtual void UpdateFreeDrive(const HexapodParts& parts, int leg, LegState& state, double t,
                               DriveState& drive, const Eigen::VectorXd& x,
                               std::vector<sim::Event>& events) const = 0;
  // The joint angles a step (the update period) after leg n, `pinned` now,
  // is freed at t (`freed`: its state once free), for the separation test
  // (HexapodParts::Separates); `implicit_period`: a free joint's
  // rate-dependent torque taken implicitly over it (0: explicitly).
  virtual Eigen::Vector3d FreedAnglesAStepOn(const HexapodParts& parts, int leg,
                                             const LegState& freed, const PinnedLeg& pinned,
                                             double t, const DriveState& drive,
                                             double implicit_period) const = 0;

  // The force scheme the parameters name (`leg_forces`) for these legs, on
  // the run's state.
  virtual std::unique_ptr<ForceScheme> MakeForceScheme(const HexapodParts& parts,
                                                       HexapodState& state) const = 0;
};

// The legs the drive implies: with inertia at the joints when it has rotor
// inertia (JointDrive::RotorInertias), else massless.
std::unique_ptr<const LegDynamics> MakeLegDynamics(const JointDrive& drive, const RigidBody& body);

}  // namespace aquasim::hexapod
