// The hexapod's parts and their shared leg operations (see hexapod_parts.h).
#include "models/hexapod/hexapod_parts.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <variant>

#include "models/hexapod/gait_check.h"
#include "models/hexapod/gait_commander.h"
#include "models/hexapod/hold_stance.h"
#include "models/hexapod/joint_trajectories.h"
#include "models/hexapod/servo_drive.h"
#include "models/hexapod/spring_damper_drive.h"

namespace aquasim::hexapod {
namespace {

Eigen::Vector3d DefaultAngles(const HexapodParams& params) {
  const auto& l = params.legs;
  return Eigen::Vector3d(l.theta1_deg, l.theta2_deg, l.theta3_deg) * units::kRadPerDeg;
}

std::array<LegGeometry, kLegs> LegGeometries(const HexapodParams& p) {
  std::array<LegGeometry, kLegs> legs;
  for (int i = 0; i < kLegs; ++i) {
    legs[static_cast<std::size_t>(i)] =
        LegGeometry{i * units::kPi / 3.0, p.legs.l0, p.legs.l1, p.legs.l2, p.legs.l3};
  }
  return legs;
}

double TouchingBodyZ(const HexapodParams& params) {
  return params.legs.l2 * std::sin(DefaultAngles(params)[1]) - params.legs.l3;
}

}  // namespace

CommanderSetting MakeCommanderSetting(const HexapodParams& params, const Ground& ground) {
  return CommanderSetting{
      LegGeometries(params),
      DefaultAngles(params),
      &ground,
      Eigen::Vector3d(0.0, 0.0, TouchingBodyZ(params) - params.initial.drop_height),
      params.initial.yaw_deg * units::kRadPerDeg,
      params.body.mass,
      params.gravity};
}

std::unique_ptr<Commander> MakeCommander(const HexapodParams& params, const Ground& ground) {
  const CommanderSetting setting = MakeCommanderSetting(params, ground);
  return std::visit([&](const auto& command) { return MakeCommander(command, setting); },
                    params.Command());
}

std::unique_ptr<JointDrive> MakeJointDrive(const HexapodParams& params) {
  const DriveSetting setting{DefaultAngles(params), params.update_period};
  return std::visit([&](const auto& joints) { return MakeJointDrive(joints, setting); },
                    params.joints);
}

std::unique_ptr<Ground> MakeGround(const HexapodParams& params) {
  if (!params.ground) return MakeGround(FlatGroundParams{});
  return std::visit([](const auto& ground) { return MakeGround(ground); }, *params.ground);
}

HexapodParts::HexapodParts(const HexapodParams& params)
    : HexapodParts(params, MakeJointDrive(params), MakeGround(params), nullptr) {}

HexapodParts::HexapodParts(const HexapodParams& p, std::unique_ptr<JointDrive> d,
                           std::unique_ptr<Ground> g, std::unique_ptr<Commander> c)
    : params(p),
      body(p),
      default_angles(DefaultAngles(p)),
      drive(std::move(d)),
      ground(std::move(g)),
      commander(std::move(c)),
      omega_cross_r(drive->OmegaCrossR()),
      leg_dynamics(MakeLegDynamics(*drive, body)) {
  legs = LegGeometries(p);
  if (!commander) commander = MakeCommander(p, *ground);
}

void CheckCommand(const HexapodParams& params, double run_time) {
  if (!std::holds_alternative<GaitParams>(params.Command())) return;
  // The gait on the flat plane: what the legs can do at all (terrain a
  // run meets is the run's: it fails with the reason).
  HexapodParams flat = params;
  flat.ground.reset();
  CheckGait(flat, run_time);
}

double HexapodParts::TouchingBodyZ() const { return hexapod::TouchingBodyZ(params); }

void HexapodParts::HoldFree(int leg, LegState& state, const Eigen::VectorXd& x, double t) const {
  state.theta = FreeAngles(leg, state, x, t);
  state.torque.setZero();
  state.force_world.setZero();
  state.foot = FreeFoot(leg, state, x, t);
}

bool HexapodParts::Pinned(int leg, const LegState& state, const Eigen::VectorXd& x,
                          const DriveState& d, PinnedLeg& out, std::string* why) const {
  if (!PinnedKinematics(legs[static_cast<std::size_t>(leg)], state.pin, x, omega_cross_r, out,
                        why)) {
    return false;
  }
  ApplyTorques(drive->Torques(leg, out, d), out);
  return true;
}

bool HexapodParts::PinnedAtUpdate(int leg, const LegState& state, const Eigen::VectorXd& x,
                                  double t, DriveState& d, PinnedLeg& out, std::string* why,
                                  std::vector<sim::Event>& events) const {
  if (!PinnedKinematics(legs[static_cast<std::size_t>(leg)], state.pin, x, omega_cross_r, out,
                        why)) {
    return false;
  }
  if (d.sampling) drive->UpdatePinned(leg, t, commander->Orders(leg, t, state), out, d, events);
  ApplyTorques(drive->Torques(leg, out, d), out);
  return true;
}

bool HexapodParts::Separates(int leg, const LegState& state, const PinnedLeg& pinned,
                             const Eigen::VectorXd& next, double t, const DriveState& d,
                             double implicit_period) const {
  LegState freed = state;
  freed.pinned = false;
  const Eigen::Vector3d theta =
      leg_dynamics->FreedAnglesAStepOn(*this, leg, freed, pinned, t, d, implicit_period);
  const Eigen::Vector3d foot = FootInWorld(legs[static_cast<std::size_t>(leg)], theta, next);
  return !(foot[2] > ground->SurfaceZ(foot[0], foot[1]));
}

Eigen::VectorXd HexapodParts::BodyStepOn(const Eigen::VectorXd& x,
                                         const Vector6d& acceleration) const {
  Eigen::VectorXd next = x.head<RigidBody::kStateSize>();
  next.segment<6>(RigidBody::kVelocity) += params.update_period * acceleration;
  RigidBody::MovePose(params.update_period, next);
  return next;
}

std::array<bool, kLegs> HexapodParts::LeavingLegs(
    const std::array<bool, kLegs>& wishing, const std::array<LegState, kLegs>& states,
    const std::array<PinnedLeg, kLegs>& pinned, const Eigen::VectorXd& x, double t,
    const DriveState& d, double implicit_period,
    const std::function<Vector6d(const std::array<bool, kLegs>&)>& acceleration) const {
  std::array<bool, kLegs> leaving = wishing;
  if (std::none_of(wishing.begin(), wishing.end(), [](bool w) { return w; })) return leaving;
  for (int round = 0; round <= kLegs; ++round) {
    const Eigen::VectorXd next = BodyStepOn(x, acceleration(leaving));
    std::array<bool, kLegs> separating{};
    for (std::size_t n = 0; n < kLegs; ++n) {
      separating[n] = wishing[n] && Separates(static_cast<int>(n), states[n], pinned[n], next, t, d,
                                              implicit_period);
    }
    if (separating == leaving) break;
    leaving = separating;
  }
  return leaving;
}

void HexapodParts::TouchDown(int leg, LegState& state, const Eigen::Vector3d& at, double t,
                             std::vector<sim::Event>& events) const {
  const bool landing = state.lifted_off;
  state.PinAt(at);
  state.foot = state.pin;
  events.push_back(sim::Event::Touchdown(t, leg + 1, at[0]));
  // Only a landing is early or late: a foot that touches down again
  // without having been lifted (released, or in the ground at the start)
  // stands where it stood.
  if (!landing) return;
  if (const auto late = commander->TouchdownLateness(leg, t)) {
    events.push_back(sim::Event::TouchdownOffPlan(t, leg + 1, *late));
  }
}

std::optional<std::string> HexapodParts::UpdateProblem(
    double t, const Eigen::VectorXd& x, const std::array<LegState, kLegs>& legs) const {
  if (auto problem = commander->Problem(t, x, legs)) return problem;
  return BodyBelowGround(x);
}

std::optional<std::string> HexapodParts::BodyBelowGround(const Eigen::VectorXd& x) const {
  const Eigen::Vector3d p = x.segment<3>(RigidBody::kPosition);
  const double depth = p[2] - ground->SurfaceZ(p[0], p[1]);
  if (!(depth > 0.0)) return std::nullopt;
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "the body centre went %.3g m below the ground", depth);
  return std::string(buffer);
}

}  // namespace aquasim::hexapod
