// The load-time check of a gait against the servo joints (see
// gait_commander.h): the standing stance at the gait's body height, then
// the whole plan from the ramp's start over the ramp and two cycles (or to
// the run's end), sampled, for reach, angle limits and joint speed. A joint
// faster than its motor's top rate (ServoActuator::TopRate: unloaded, the
// driver at its clip, against the joint's friction) refuses the gait, unless
// `motor_limits: lag`: the refusal names the key whose motion turns the joint
// (the transfer's lift: step_height; the feet's stroke: the body's speed, or
// the transfer speed) and the fastest speed at which this gait, all else
// kept, stays within the motors.
#include "models/hexapod/gait_check.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <variant>

#include "common/errors.h"
#include "common/text_format.h"
#include "common/units.h"
#include "models/hexapod/gait_commander.h"
#include "models/hexapod/hexapod_parts.h"
#include "models/hexapod/servo_actuator.h"

namespace aquasim::hexapod {
namespace {

constexpr const char* kJointTypes[3] = {"shoulder", "knee1", "knee2"};

// The fastest joint rate of a plan against the motors' top rates.
struct PeakRate {
  double ratio = 0.0;  // largest |rate| / top rate over the joints and samples
  double t = 0.0;
  int leg = 0, joint = 0;
  double rate = 0.0, top = 0.0;  // [rad/s]
  bool transfer = false;         // the leg is in transfer then
  bool lift = false;             // the foot's vertical motion turns the joint most
};

// The key a stride's reach is blamed on: the one the file sets.
std::string StrideKey(const GaitParams& params) {
  return params.stride_length > 0.0 ? "joints.gait.stride_length" : "joints.gait.cycle_time";
}

// The key whose motion turns the joint at its peak rate.
std::string SpeedKey(const GaitParams& params, const PeakRate& peak) {
  if (peak.transfer && peak.lift) return "joints.gait.step_height";
  if (peak.transfer && params.transfer_speed > 0.0) return "joints.gait.transfer_speed";
  if (params.forward_speed == 0.0 && params.sideways_speed == 0.0 && params.yaw_rate != 0.0) {
    return "joints.gait.yaw_rate";
  }
  return "joints.gait.forward_speed";
}

// Angle limits of joint types at the angles θ; the first broken, or "".
std::string AngleProblem(const ServoJoints& joints, const Eigen::Vector3d& theta) {
  for (int j = 0; j < 3; ++j) {
    const ServoJointParams& p = joints.Joint(j);
    const double deg = theta[j] / units::kRadPerDeg;
    if (deg < p.min_angle_deg || deg > p.max_angle_deg) {
      return FormatText("joint %d at %.1f deg, outside the ", j + 1, deg) + kJointTypes[j] +
             FormatText("'s limits [%g, %g] deg", p.min_angle_deg, p.max_angle_deg);
    }
  }
  return "";
}

// The standing stance at the gait's body height: the feet at their stance
// points, the body that high over them.
void CheckStance(const std::array<LegGeometry, kLegs>& legs, const Eigen::Vector3d& stance_angles,
                 const ServoJoints& joints, double body_height) {
  if (!(body_height > 0.0)) return;  // the stance's own height
  for (int n = 0; n < kLegs; ++n) {
    const LegGeometry& leg = legs[static_cast<std::size_t>(n)];
    Eigen::Vector3d foot = ForwardKinematics(leg, stance_angles);
    foot[2] = body_height;
    std::string why;
    const auto theta = InverseKinematics(leg, foot, &why);
    const std::string problem =
        theta ? AngleProblem(joints, *theta) : "its foot out of reach (" + why + ")";
    if (!problem.empty()) {
      throw InvalidParameter(
          "joints.gait.body_height",
          FormatText("body height %g m is out of the legs' range: standing on the "
                     "stance footholds, leg %d has ",
                     body_height, n + 1) +
              problem);
    }
  }
}

// Whether the vertical part of the foot's motion `step` (body frame) turns
// joint j more than its horizontal part, through the leg's Jacobian.
bool LiftTurnsMost(const Eigen::Matrix3d& jacobian, const Eigen::Vector3d& step, int j) {
  const Eigen::PartialPivLU<Eigen::Matrix3d> lu(jacobian);
  const Eigen::Vector3d vertical = lu.solve(Eigen::Vector3d(0.0, 0.0, step[2]));
  const Eigen::Vector3d horizontal = lu.solve(Eigen::Vector3d(step[0], step[1], 0.0));
  return std::abs(vertical[j]) > std::abs(horizontal[j]);
}

// Samples the plan for reach and angle limits (InvalidParameter at the key
// to blame) and returns its peak joint rate against `top`.
PeakRate WalkPlan(const GaitCommander& commander, const ServoJoints& joints, double run_time,
                  const Eigen::Vector3d& top) {
  const GaitParams& params = *joints.gait;
  const GaitPlan& plan = commander.plan();
  const ResolvedGait& gait = plan.gait();
  CheckStance(commander.legs(), commander.stance_angles(), joints, gait.body_height);
  // From the start of the ramp (standing before it, the plan stands still)
  // over the ramp and two cycles, or until the run ends.
  const double horizon =
      std::min(gait.start_time + gait.ramp_time + 2.0 * gait.cycle_time, run_time);
  // Samples 1/200 of a cycle apart (at most 20 ms): the secant rates
  // between them are within (2π/200/(1 − β))²/24 ≈ 2e-4 of the peak rate
  // of a cycloid transfer at β = ½.
  const double dt = std::min(0.02, gait.cycle_time / 200.0);
  const long long steps =
      static_cast<long long>(std::ceil(std::max(horizon - gait.start_time, 0.0) / dt));
  std::array<Eigen::Vector3d, kLegs> previous{}, previous_foot{};
  PeakRate peak;
  for (long long k = 0; k <= steps; ++k) {
    const double t = gait.start_time + static_cast<double>(k) * dt;
    for (int n = 0; n < kLegs; ++n) {
      const auto leg = static_cast<std::size_t>(n);
      std::string why;
      const Eigen::Vector3d foot = plan.FootInBody(n, t);
      const auto solution = InverseKinematicsWithJacobian(commander.legs()[leg], foot, &why);
      const bool standing = t <= gait.start_time;
      const std::string key = standing ? "joints.gait.body_height" : StrideKey(params);
      if (!solution) {
        throw InvalidParameter(key, FormatText("the gait cannot be walked: at t = %.3f s leg %d's "
                                               "planned foot is out of reach (",
                                               t, n + 1) +
                                        why + ")");
      }
      const std::string angle = AngleProblem(joints, solution->theta);
      if (!angle.empty()) {
        throw InvalidParameter(key, FormatText("the gait cannot be walked: at t = %.3f s leg %d "
                                               "needs ",
                                               t, n + 1) +
                                        angle);
      }
      for (int j = 0; k > 0 && j < 3; ++j) {
        const double rate = std::abs(solution->theta[j] - previous[leg][j]) / dt;
        if (rate / top[j] <= peak.ratio) continue;
        peak = PeakRate{rate / top[j],
                        t,
                        n,
                        j,
                        rate,
                        top[j],
                        plan.Phase(n, plan.Progress(t)).transfer,
                        LiftTurnsMost(solution->jacobian, foot - previous_foot[leg], j)};
      }
      previous[leg] = solution->theta;
      previous_foot[leg] = foot;
    }
  }
  return peak;
}

// The motors' top joint rates, shoulder, knee1, knee2 [rad/s].
Eigen::Vector3d TopRates(const ServoJoints& joints) {
  Eigen::Vector3d top;
  for (int j = 0; j < 3; ++j) top[j] = ServoActuator(joints, j).TopRate(1.0);
  return top;
}

// The peak rate of the gait of `flat` with its speeds scaled by `factor`,
// or nothing when that gait cannot be walked at all.
std::optional<PeakRate> ScaledPeak(const HexapodParams& flat, double factor, double run_time) {
  HexapodParams scaled = flat;
  ServoJoints& joints = std::get<ServoJoints>(scaled.joints);
  GaitParams& gait = *joints.gait;
  gait.forward_speed *= factor;
  gait.sideways_speed *= factor;
  gait.yaw_rate *= factor;
  try {
    const HexapodParts parts(scaled);
    return WalkPlan(static_cast<const GaitCommander&>(*parts.commander), joints, run_time,
                    TopRates(joints));
  } catch (const InvalidParameter&) {
    return std::nullopt;
  }
}

// The largest factor of the gait's speeds that keeps every joint within
// its top rate (bisection: the rates grow with the speeds), or 0.
double FastestSpeedFactor(const HexapodParams& flat, double run_time) {
  double low = 0.0, high = 1.0;
  for (int i = 0; i < 20; ++i) {
    const double middle = 0.5 * (low + high);
    const auto peak = ScaledPeak(flat, middle, run_time);
    (peak && peak->ratio <= 1.0 ? low : high) = middle;
  }
  return low;
}

[[noreturn]] void RefuseSpeed(const HexapodParams& flat, const PeakRate& peak, double run_time) {
  const ServoJoints& joints = std::get<ServoJoints>(flat.joints);
  const GaitParams& params = *joints.gait;
  std::string message =
      FormatText(
          "the gait is faster than the joints can turn: at t = %.3f s leg %d joint %d "
          "turns at %.3g rad/s, beyond the ",
          peak.t, peak.leg + 1, peak.joint + 1, peak.rate) +
      kJointTypes[peak.joint] +
      FormatText(
          "'s %.3g rad/s (its motor unloaded at the %g V clip, against its friction), "
          "mostly in the ",
          peak.top, joints.voltage_limit) +
      (peak.transfer ? (peak.lift ? "transfer's lift" : "transfer's stroke") : "support stroke");
  const double factor = FastestSpeedFactor(flat, run_time);
  const double speed = std::hypot(params.forward_speed, params.sideways_speed);
  if (factor > 1e-3 && speed > 0.0) {
    message += FormatText(
        "; with its pattern, duty factor, step height and %s kept, it can be "
        "walked up to %.3g m/s",
        params.stride_length > 0.0 ? "stride" : "cycle time", factor * speed);
  } else if (factor > 1e-3) {
    message += FormatText("; all else kept, it can be walked up to a yaw rate of %.3g rad/s",
                          factor * params.yaw_rate);
  } else {
    message += "; no slower speed helps: lower the step height or lengthen the cycle";
  }
  throw InvalidParameter(SpeedKey(params, peak),
                         message +
                             "; or set joints.gait.motor_limits: lag to walk it with the "
                             "legs lagging where their drivers clip");
}

}  // namespace

void CheckGait(const HexapodParams& flat, double run_time) {
  const ServoJoints& joints = std::get<ServoJoints>(flat.joints);
  const HexapodParts parts(flat);
  const PeakRate peak = WalkPlan(static_cast<const GaitCommander&>(*parts.commander), joints,
                                 run_time, TopRates(joints));
  if (peak.ratio > 1.0 && joints.gait->motor_limits != "lag") RefuseSpeed(flat, peak, run_time);
}

}  // namespace aquasim::hexapod
