// The parts the hexapod is composed of (docs/model.md "Hexapod"; adding a
// part: docs/design-notes.md), all const during a run: the body, the six
// legs' geometry and their dynamics (leg_dynamics.h), a joint drive, a
// ground and a commander, and the leg operations both force schemes
// share. The force scheme
// (force_scheme.h) composes them with the run's state (hexapod_state.h).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "models/hexapod/commander.h"
#include "models/hexapod/ground.h"
#include "models/hexapod/hexapod_params.h"
#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/joint_drive.h"
#include "models/hexapod/leg_dynamics.h"
#include "models/hexapod/leg_kinematics.h"
#include "models/hexapod/pinned_leg.h"
#include "models/hexapod/rigid_body.h"

namespace aquasim::hexapod {

// The drive of the experiment's `joints` alternative: each drive's header
// declares MakeJointDrive for its own parameters, found by std::visit.
std::unique_ptr<JointDrive> MakeJointDrive(const HexapodParams& params);
// The ground of the experiment's `ground` alternative (flat without one):
// each kind's header declares MakeGround for its own parameters.
std::unique_ptr<Ground> MakeGround(const HexapodParams& params);

// What the commander of `params` is built with, on `ground`; and that
// commander, the one its joints' keys command (HexapodParams::Command).
CommanderSetting MakeCommanderSetting(const HexapodParams& params, const Ground& ground);
std::unique_ptr<Commander> MakeCommander(const HexapodParams& params, const Ground& ground);

// The load-time checks of the command against the robot (a gait the legs
// cannot walk): InvalidParameter naming the key.
void CheckCommand(const HexapodParams& params, double run_time);

struct HexapodParts {
  // The parts the experiment's parameters select: the joint drive its
  // joints, the commander its gait or trajectory (servo joints) or the
  // stance, the flat ground. A null commander: the one the parameters
  // select.
  explicit HexapodParts(const HexapodParams& params);
  HexapodParts(const HexapodParams& params, std::unique_ptr<JointDrive> drive,
               std::unique_ptr<Ground> ground, std::unique_ptr<Commander> commander);

  HexapodParams params;
  RigidBody body;
  std::array<LegGeometry, kLegs> legs;
  Eigen::Vector3d default_angles;
  std::unique_ptr<JointDrive> drive;
  std::unique_ptr<Ground> ground;
  std::unique_ptr<Commander> commander;
  bool omega_cross_r;  // the drive's (eq 5.22's ω×r term)
  // How the legs move: massless, or with the drive's rotor inertia at the
  // joints (the state then carries them: leg_dynamics.h).
  std::unique_ptr<const LegDynamics> leg_dynamics;

  // The stance body z at which the level feet at the default angles just
  // touch the plane z = 0 (−0.8002 m).
  double TouchingBodyZ() const;
  // A free leg's foot at its angles (FreeAngles) at time t, in world
  // coordinates (massless legs at their orders: the commander's ordered
  // foot when it has it, Commander::OrderedFoot).
  Eigen::Vector3d FreeFoot(int leg, const LegState& state, const Eigen::VectorXd& x,
                           double t) const {
    return leg_dynamics->FreeFoot(*this, leg, state, x, t);
  }
  // A free leg's joint angles at t: massless, its orders', but for joints
  // that lag (LegState::follow); with inertia, the joints' states in x.
  Eigen::Vector3d FreeAngles(int leg, const LegState& state, const Eigen::VectorXd& x,
                             double t) const {
    return leg_dynamics->FreeAngles(*this, leg, state, x, t);
  }
  // A free leg's drive at an update: its controllers follow the orders.
  // Massless, its rates are then its orders', but where the drive cannot
  // turn a joint that fast: the joint lags (LegState::follow) at the rate it
  // can. With inertia: its controllers sample the joints' states (x)
  // against the orders, and its rates are theirs.
  void UpdateFreeDrive(int leg, LegState& state, double t, DriveState& drive,
                       const Eigen::VectorXd& x, std::vector<sim::Event>& events) const {
    leg_dynamics->UpdateFreeDrive(*this, leg, state, t, drive, x, events);
  }
  // A free leg's outputs at time t: its angles (FreeAngles), no torque or
  // force, the foot where those angles put it.
  void HoldFree(int leg, LegState& state, const Eigen::VectorXd& x, double t) const;
  // A pinned leg at state x, into `out`: its kinematics and the drive's
  // torques; false with `why` when it cannot be (out of reach, singular).
  bool Pinned(int leg, const LegState& state, const Eigen::VectorXd& x, const DriveState& drive,
              PinnedLeg& out, std::string* why) const;
  // The same at an update: the kinematics, the drive's update (its
  // controllers sample the leg), then the torques — the listing's order.
  bool PinnedAtUpdate(int leg, const LegState& state, const Eigen::VectorXd& x, double t,
                      DriveState& drive, PinnedLeg& out, std::string* why,
                      std::vector<sim::Event>& events) const;
  // Whether pinned leg n's foot, freed at t, leaves the ground by the next
  // update (contact is complementary: a pinned foot bears on the ground, a
  // freed one leaves it; a foot that would stay in the ground is not
  // released): its free foot a step on — at its angles then
  // (LegDynamics::FreedAnglesAStepOn) with the body moved on at its
  // velocities — is not in the ground.
  // `next`: the body a step on (BodyStepOn); `implicit_period`: a free
  // joint's rate-dependent torque taken implicitly over it (0: explicitly).
  bool Separates(int leg, const LegState& state, const PinnedLeg& pinned,
                 const Eigen::VectorXd& next, double t, const DriveState& drive,
                 double implicit_period) const;
  // The body's 18 states a step (the update period) on from x, at the
  // accelerations ν̇ = (v̇, ω̇): the semi-implicit step, velocities first.
  Eigen::VectorXd BodyStepOn(const Eigen::VectorXd& x, const Vector6d& acceleration) const;
  // Which of the `wishing` pinned legs (they pull, or the commander lifts
  // them) leave the ground at t, decided for all of them together: those
  // that separate (Separates) with the body a step on under the legs that
  // stay, `acceleration(staying)` its accelerations with those legs pinned
  // (`pinned[n]`: leg n's kinematics and torques at x). The set is found by
  // fixed point from all of them leaving (at most one round a leg).
  std::array<bool, kLegs> LeavingLegs(
      const std::array<bool, kLegs>& wishing, const std::array<LegState, kLegs>& states,
      const std::array<PinnedLeg, kLegs>& pinned, const Eigen::VectorXd& x, double t,
      const DriveState& drive, double implicit_period,
      const std::function<Vector6d(const std::array<bool, kLegs>& leaving)>& acceleration) const;
  // Leg n's foot touching down at t: pinned `at` (world, on the ground),
  // the touchdown event, and, for a foot landing from a lift-off that the
  // commander plans otherwise, how far off.
  void TouchDown(int leg, LegState& state, const Eigen::Vector3d& at, double t,
                 std::vector<sim::Event>& events) const;
  // Why the update at t cannot go on: the commander's orders cannot be
  // followed, or the body centre went beyond the ground.
  std::optional<std::string> UpdateProblem(double t, const Eigen::VectorXd& x,
                                           const std::array<LegState, kLegs>& legs) const;
  // Whether the body centre went beyond the ground (only the feet touch
  // it in this model), with the message.
  std::optional<std::string> BodyBelowGround(const Eigen::VectorXd& x) const;
};

}  // namespace aquasim::hexapod
