// The load-time check of a gait against the joint drive's limits (see
// gait_check.h; JointDrive::Limits): the standing stance at the gait's body height, then
// the whole plan from the ramp's start over the ramp and two cycles (or to
// the run's end), sampled, for reach, angle limits and joint speed. A joint
// faster than its top rate (the servos: ServoActuator::TopRate, unloaded,
// the driver at its clip, against the joint's friction) refuses the gait, unless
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
std::string AngleProblem(const JointLimits& limits, const Eigen::Vector3d& theta) {
  for (int j = 0; j < 3; ++j) {
    const auto k = static_cast<std::size_t>(j);
    const double deg = theta[j] / units::kRadPerDeg;
    if (deg < limits.min_angle_deg[k] || deg > limits.max_angle_deg[k]) {
      return FormatText("joint %d at %.1f deg, outside the ", j + 1, deg) + kJointTypes[j] +
             FormatText("'s limits [%g, %g] deg", limits.min_angle_deg[k], limits.max_angle_deg[k]);
    }
  }
  return "";
}

// The standing stance at the gait's body height: the feet at their stance
// points, the body that high over them.
void CheckStance(const std::array<LegGeometry, kLegs>& legs, const Eigen::Vector3d& stance_angles,
                 const JointLimits& limits, double body_height) {
  if (!(body_height > 0.0)) return;  // the stance's own height
  for (int n = 0; n < kLegs; ++n) {
    const LegGeometry& leg = legs[static_cast<std::size_t>(n)];
    Eigen::Vector3d foot = ForwardKinematics(leg, stance_angles);
    foot[2] = body_height;
    std::string why;
    const auto theta = InverseKinematics(leg, foot, &why);
    const std::string problem =
        theta ? AngleProblem(limits, *theta) : "its foot out of reach (" + why + ")";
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
// to blame) and returns its peak joint rate against the top rates.
PeakRate WalkPlan(const GaitCommander& commander, const GaitParams& params,
                  const JointLimits& limits, double run_time) {
  const Eigen::Vector3d& top = limits.top_rate;
  const GaitPlan& plan = commander.plan();
  const ResolvedGait& gait = plan.gait();
  CheckStance(commander.legs(), commander.stance_angles(), limits, gait.body_height);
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
      const std::string angle = AngleProblem(limits, solution->theta);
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

// What the check works with: the gait, the robot its commander is built
// for (on the flat ground) and the drive's limits.
struct GaitUnderCheck {
  const GaitParams& gait;
  const CommanderSetting& setting;
  const JointLimits& limits;
  double run_time;
};

// The peak rate of the gait with its speeds scaled by `factor`, or
// nothing when that gait cannot be walked at all.
std::optional<PeakRate> ScaledPeak(const GaitUnderCheck& check, double factor) {
  GaitParams gait = check.gait;
  gait.forward_speed *= factor;
  gait.sideways_speed *= factor;
  gait.yaw_rate *= factor;
  try {
    return WalkPlan(*MakeGaitCommander(gait, check.setting), gait, check.limits, check.run_time);
  } catch (const InvalidParameter&) {
    return std::nullopt;
  }
}

// The largest factor of the gait's speeds that keeps every joint within
// its top rate (bisection: the rates grow with the speeds), or 0.
double FastestSpeedFactor(const GaitUnderCheck& check) {
  double low = 0.0, high = 1.0;
  for (int i = 0; i < 20; ++i) {
    const double middle = 0.5 * (low + high);
    const auto peak = ScaledPeak(check, middle);
    (peak && peak->ratio <= 1.0 ? low : high) = middle;
  }
  return low;
}

[[noreturn]] void RefuseSpeed(const GaitUnderCheck& check, const PeakRate& peak) {
  const GaitParams& params = check.gait;
  std::string message =
      FormatText(
          "the gait is faster than the joints can turn: at t = %.3f s leg %d joint %d "
          "turns at %.3g rad/s, beyond the ",
          peak.t, peak.leg + 1, peak.joint + 1, peak.rate) +
      kJointTypes[peak.joint] +
      FormatText("'s %.3g rad/s (%s), mostly in the ", peak.top,
                 check.limits.top_rate_basis.c_str()) +
      (peak.transfer ? (peak.lift ? "transfer's lift" : "transfer's stroke") : "support stroke");
  const double factor = FastestSpeedFactor(check);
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
  const GaitParams gait = std::get<GaitParams>(flat.Command());
  const JointLimits limits = MakeJointDrive(flat)->Limits();
  const std::unique_ptr<Ground> ground = MakeGround(flat);
  const CommanderSetting setting = MakeCommanderSetting(flat, *ground);
  const GaitUnderCheck check{gait, setting, limits, run_time};
  const PeakRate peak = WalkPlan(*MakeGaitCommander(gait, setting), gait, limits, run_time);
  if (peak.ratio > 1.0 && gait.motor_limits != "lag") RefuseSpeed(check, peak);
}

}  // namespace aquasim::hexapod
