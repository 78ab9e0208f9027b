// The hexapod's parts and their shared leg operations (see hexapod_parts.h).
#include "models/hexapod/hexapod_parts.h"

#include <cmath>
#include <cstdio>
#include <variant>

#include "models/hexapod/ground_registry.h"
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

std::unique_ptr<Commander> MakeCommander(const HexapodParams& params) {
  if (const auto* servo = std::get_if<ServoJoints>(&params.joints)) {
    return std::make_unique<JointTrajectories>(servo->trajectory, DefaultAngles(params));
  }
  return std::make_unique<HoldStance>(DefaultAngles(params));
}

}  // namespace

std::unique_ptr<JointDrive> MakeJointDrive(const HexapodParams& params) {
  const DriveSetting setting{DefaultAngles(params), params.update_period};
  return std::visit([&](const auto& joints) { return MakeJointDrive(joints, setting); },
                    params.joints);
}

HexapodParts::HexapodParts(const HexapodParams& params)
    : HexapodParts(params, MakeJointDrive(params), MakeGround("flat"), MakeCommander(params)) {}

HexapodParts::HexapodParts(const HexapodParams& p, std::unique_ptr<JointDrive> d,
                           std::unique_ptr<Ground> g, std::unique_ptr<Commander> c)
    : params(p),
      body(p),
      default_angles(DefaultAngles(p)),
      drive(std::move(d)),
      ground(std::move(g)),
      commander(std::move(c)),
      omega_cross_r(drive->OmegaCrossR()) {
  for (int i = 0; i < kLegs; ++i) {
    legs[static_cast<std::size_t>(i)] =
        LegGeometry{i * units::kPi / 3.0, p.legs.l0, p.legs.l1, p.legs.l2, p.legs.l3};
  }
}

double HexapodParts::TouchingBodyZ() const {
  return params.legs.l2 * std::sin(default_angles[1]) - params.legs.l3;
}

Eigen::Vector3d HexapodParts::FreeFoot(int leg, const Eigen::VectorXd& x, double t) const {
  return FootInWorld(legs[static_cast<std::size_t>(leg)], commander->Orders(leg, t), x);
}

void HexapodParts::HoldFree(int leg, LegState& state, const Eigen::VectorXd& x, double t) const {
  state.theta = commander->Orders(leg, t);
  state.torque.setZero();
  state.force_world.setZero();
  state.foot = FootInWorld(legs[static_cast<std::size_t>(leg)], state.theta, x);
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
  drive->UpdatePinned(leg, t, *commander, out, d, events);
  ApplyTorques(drive->Torques(leg, out, d), out);
  return true;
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
