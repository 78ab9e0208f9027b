// The hexapod's parts and their shared leg operations (see hexapod_parts.h).
#include "models/hexapod/hexapod_parts.h"

#include <cmath>
#include <cstdio>
#include <variant>

#include "models/hexapod/flat_ground.h"
#include "models/hexapod/gait_commander.h"
#include "models/hexapod/ground_registry.h"
#include "models/hexapod/height_map_ground.h"
#include "models/hexapod/hold_stance.h"
#include "models/hexapod/joint_trajectories.h"
#include "models/hexapod/servo_drive.h"
#include "models/hexapod/slope_ground.h"
#include "models/hexapod/spring_damper_drive.h"
#include "models/hexapod/step_ground.h"

namespace aquasim::hexapod {
namespace {

Eigen::Vector3d DefaultAngles(const HexapodParams& params) {
  const auto& l = params.legs;
  return Eigen::Vector3d(l.theta1_deg, l.theta2_deg, l.theta3_deg) * units::kRadPerDeg;
}

// The commander the joints' command selects: the gait, the joint
// trajectories (servo joints), or the stance held.
std::unique_ptr<Commander> MakeCommander(const HexapodParts& parts) {
  const HexapodParams& params = parts.params;
  const auto* servo = std::get_if<ServoJoints>(&params.joints);
  if (servo == nullptr) return std::make_unique<HoldStance>(parts.default_angles);
  if (!servo->gait) {
    return std::make_unique<JointTrajectories>(servo->trajectory, parts.default_angles);
  }
  const Eigen::Vector3d start(0.0, 0.0, parts.TouchingBodyZ() - params.initial.drop_height);
  return std::make_unique<GaitCommander>(
      ResolveGait(*servo->gait), parts.legs, parts.default_angles, *parts.ground, start,
      params.initial.yaw_deg * units::kRadPerDeg,
      GaitCommand{ResolveGait(*servo->gait), params.body.mass, params.gravity, *servo});
}

}  // namespace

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
      omega_cross_r(drive->OmegaCrossR()) {
  if (const auto inertia = drive->RotorInertias()) rotors.emplace(*inertia, body);
  for (int i = 0; i < kLegs; ++i) {
    legs[static_cast<std::size_t>(i)] =
        LegGeometry{i * units::kPi / 3.0, p.legs.l0, p.legs.l1, p.legs.l2, p.legs.l3};
  }
  if (!commander) commander = MakeCommander(*this);
}

void CheckCommand(const HexapodParams& params, double run_time) {
  const auto* servo = std::get_if<ServoJoints>(&params.joints);
  if (servo == nullptr || !servo->gait) return;
  // The gait on the flat plane: what the legs can do at all (terrain a
  // run meets is the run's: it fails with the reason).
  HexapodParams flat = params;
  flat.ground.reset();
  const HexapodParts parts(flat);
  CheckGaitReach(static_cast<const GaitCommander&>(*parts.commander), *servo, run_time);
}

double HexapodParts::TouchingBodyZ() const {
  return params.legs.l2 * std::sin(default_angles[1]) - params.legs.l3;
}

Eigen::Vector3d HexapodParts::FreeFoot(int leg, const LegState& state, const Eigen::VectorXd& x,
                                       double t) const {
  if (rotors) {
    return FootInWorld(legs[static_cast<std::size_t>(leg)], RotorInertia::Angles(x, leg), x);
  }
  if (const auto foot = commander->OrderedFoot(leg, t, state)) {
    return x.segment<3>(RigidBody::kPosition) + RigidBody::Attitude(x) * *foot;
  }
  return FootInWorld(legs[static_cast<std::size_t>(leg)], commander->Orders(leg, t, state), x);
}

void HexapodParts::UpdateFreeDrive(int leg, LegState& state, double t, DriveState& d,
                                   const Eigen::VectorXd& x,
                                   std::vector<sim::Event>& events) const {
  if (rotors) {
    // The drivers sample the rotors as they sample a pinned leg's joints.
    state.rates = RotorInertia::Rates(x, leg);
    if (!d.sampling) return;
    PinnedLeg joints;
    joints.theta = RotorInertia::Angles(x, leg);
    joints.rates = state.rates;
    drive->UpdatePinned(leg, t, commander->Orders(leg, t, state), joints, d, events);
    return;
  }
  if (!d.sampling) return;
  state.rates = commander->OrderRates(leg, t, state);
  drive->UpdateFree(leg, state.rates, d);
}

Eigen::Vector3d HexapodParts::FreeRotorAcceleration(int leg, const Eigen::VectorXd& x,
                                                    const DriveState& d,
                                                    double implicit_period) const {
  PinnedLeg joints;
  joints.theta = RotorInertia::Angles(x, leg);
  joints.rates = RotorInertia::Rates(x, leg);
  const Eigen::Vector3d torque = drive->Torques(leg, joints, d);
  if (implicit_period <= 0.0) return torque.cwiseQuotient(rotors->inertia());
  const Eigen::Vector3d slope = drive->RateSensitivity(leg, joints, d);
  return torque.cwiseQuotient(rotors->inertia() - implicit_period * slope);
}

Vector6d HexapodParts::CoupleRotors(const Eigen::VectorXd& x,
                                    const std::array<PinnedLeg*, kLegs>& pinned,
                                    RotorState& rotor_state, Eigen::Vector3d& force,
                                    Eigen::Vector3d& moment, Matrix6d* mass) const {
  std::array<PinnedMotion, kLegs> motions;
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (pinned[n] != nullptr) motions[n] = RotorInertia::Motion(legs[n], *pinned[n], x);
  }
  return rotors->Couple(body, x, pinned, motions, rotor_state.acceleration, force, moment, mass);
}

std::optional<std::string> HexapodParts::TouchdownImpact(Eigen::VectorXd& x,
                                                         const std::array<LegState, kLegs>& states,
                                                         const std::array<bool, kLegs>& touching,
                                                         RotorState& rotor_state) const {
  std::array<PinnedLeg, kLegs> pinned;
  std::array<const PinnedLeg*, kLegs> in_contact{};
  std::array<PinnedMotion, kLegs> motions;
  for (std::size_t n = 0; n < kLegs; ++n) {
    if (!states[n].pinned) continue;
    std::string why;
    if (!PinnedKinematics(legs[n], states[n].pin, x, omega_cross_r, pinned[n], &why)) {
      return "leg " + std::to_string(n + 1) + " at touchdown: " + why;
    }
    motions[n] = RotorInertia::Motion(legs[n], pinned[n], x);
    in_contact[n] = &pinned[n];
  }
  rotor_state.impact_energy += rotors->Impact(x, in_contact, motions, touching);
  return std::nullopt;
}

void HexapodParts::ReleaseRotors(int leg, const LegState& state, Eigen::VectorXd& x) const {
  PinnedLeg pinned;
  std::string why;
  // Out of reach: the rotors keep their states.
  if (PinnedKinematics(legs[static_cast<std::size_t>(leg)], state.pin, x, omega_cross_r, pinned,
                       &why)) {
    RotorInertia::SetRotors(x, leg, pinned.theta, pinned.rates);
  }
}

void HexapodParts::HoldFree(int leg, LegState& state, const Eigen::VectorXd& x, double t) const {
  state.theta =
      rotors ? Eigen::Vector3d(RotorInertia::Angles(x, leg)) : commander->Orders(leg, t, state);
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

void HexapodParts::TouchdownEvents(int leg, double t, const Eigen::Vector3d& pin,
                                   std::vector<sim::Event>& events) const {
  events.push_back(sim::Event::Touchdown(t, leg + 1, pin[0]));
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
