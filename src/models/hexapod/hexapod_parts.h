// The parts the hexapod is composed of (docs/model.md "Hexapod"; adding a
// part: docs/design-notes.md), all const during a run: the body, the six
// legs' geometry, a joint drive, a ground and a commander, and the leg
// operations both force schemes share. The force scheme (force_scheme.h)
// composes them with the run's state (hexapod_state.h).
#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "models/hexapod/commander.h"
#include "models/hexapod/ground.h"
#include "models/hexapod/hexapod_params.h"
#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/joint_drive.h"
#include "models/hexapod/leg_kinematics.h"
#include "models/hexapod/pinned_leg.h"
#include "models/hexapod/rigid_body.h"
#include "models/hexapod/rotor_inertia.h"

namespace aquasim::hexapod {

// The drive of the experiment's `joints` alternative: each drive's header
// declares MakeJointDrive for its own parameters, found by std::visit.
std::unique_ptr<JointDrive> MakeJointDrive(const HexapodParams& params);
// The ground of the experiment's `ground` alternative (flat without one):
// each kind's header declares MakeGround for its own parameters.
std::unique_ptr<Ground> MakeGround(const HexapodParams& params);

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
  // The rotors' inertia, when the drive has it: the state then carries the
  // joints' rotors (rotor_inertia.h).
  std::optional<RotorInertia> rotors;

  // The stance body z at which the level feet at the default angles just
  // touch the plane z = 0 (−0.8002 m).
  double TouchingBodyZ() const;
  // A free leg's foot at its ordered angles at time t, in world coordinates
  // (the commander's ordered foot when it has it: Commander::OrderedFoot);
  // with rotors, at the rotors' angles in x.
  Eigen::Vector3d FreeFoot(int leg, const LegState& state, const Eigen::VectorXd& x,
                           double t) const;
  // A free leg's drive at an update: its controllers follow the orders.
  // Its rates are then its orders'. With rotors: its controllers sample
  // the rotors (x) against the orders, and its rates are the rotors'.
  void UpdateFreeDrive(int leg, LegState& state, double t, DriveState& drive,
                       const Eigen::VectorXd& x, std::vector<sim::Event>& events) const;
  // A free leg's rotor accelerations [rad/s²] at x: I·θ̈ = τ_motor(θ̇);
  // with `implicit_period` h > 0, the rate-dependent torque taken
  // implicitly over h: θ̈ = τ/(I − h·∂τ/∂θ̇).
  Eigen::Vector3d FreeRotorAcceleration(int leg, const Eigen::VectorXd& x, const DriveState& drive,
                                        double implicit_period = 0.0) const;
  // The pinned legs (pinned[n] non-null) coupled through the rotors'
  // inertia at x (RotorInertia::Couple): their torques and forces less
  // the rotors' inertial torques, the accelerations into `rotor_state`,
  // the sums into `force`, `moment`. False with `why` when a leg's
  // kinematics cannot be had.
  Vector6d CoupleRotors(const Eigen::VectorXd& x, const std::array<PinnedLeg*, kLegs>& pinned,
                        RotorState& rotor_state, Eigen::Vector3d& force, Eigen::Vector3d& moment,
                        Matrix6d* mass = nullptr) const;
  // The touchdown impact of the legs in `touching` (already pinned in
  // `legs`) at x: x's velocities and pinned rotors jump
  // (RotorInertia::Impact), the energy absorbed is added to `rotor_state`.
  // The failure if a pinned leg's kinematics cannot be had.
  std::optional<std::string> TouchdownImpact(Eigen::VectorXd& x,
                                             const std::array<LegState, kLegs>& legs,
                                             const std::array<bool, kLegs>& touching,
                                             RotorState& rotor_state) const;
  // The rotors of a leg that leaves the ground start from its pinned
  // motion: its angles and joint rates at x.
  void ReleaseRotors(int leg, const LegState& state, Eigen::VectorXd& x) const;
  // A free leg's outputs at time t: its ordered angles (with rotors: the
  // rotors'), no torque or force, the foot where those angles put it.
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
  // The events of leg n's foot touching down at t, pinned at `pin`: the
  // touchdown, and, if the commander plans it otherwise, how far off.
  void TouchdownEvents(int leg, double t, const Eigen::Vector3d& pin,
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
