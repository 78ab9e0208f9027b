// The load-time check of a gait against the servo joints (see
// gait_commander.h): the standing stance at the gait's body height, then
// the whole plan over the ramp and two cycles, sampled, for reach, angle
// limits and joint speed.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/errors.h"
#include "common/text_format.h"
#include "common/units.h"
#include "models/hexapod/gait_commander.h"

namespace aquasim::hexapod {
namespace {

constexpr const char* kJointTypes[3] = {"shoulder", "knee1", "knee2"};

// The fastest joint j turns unloaded: the driver's clip less the brush drop
// over the back-EMF, at the joint [rad/s].
double TopSpeed(const ServoJoints& joints, int j) {
  const ServoJointParams& p = joints.Joint(j);
  return (joints.voltage_limit - p.motor.brush_drop_max) / p.motor.BackEmf() / p.bevel_ratio;
}

// The key a stride's limit is blamed on: the one the file sets.
std::string StrideKey(const GaitParams& params) {
  return params.stride_length > 0.0 ? "joints.gait.stride_length" : "joints.gait.cycle_time";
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

}  // namespace

void CheckGaitReach(const GaitCommander& commander, const ServoJoints& joints, double run_time) {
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
  std::array<Eigen::Vector3d, kLegs> previous{};
  for (long long k = 0; k <= steps; ++k) {
    const double t = gait.start_time + static_cast<double>(k) * dt;
    for (int n = 0; n < kLegs; ++n) {
      std::string why;
      const auto theta = InverseKinematics(commander.legs()[static_cast<std::size_t>(n)],
                                           commander.plan().FootInBody(n, t), &why);
      const bool standing = t <= gait.start_time;
      const std::string key = standing ? "joints.gait.body_height" : StrideKey(params);
      if (!theta) {
        throw InvalidParameter(key, FormatText("the gait cannot be walked: at t = %.3f s leg %d's "
                                               "planned foot is out of reach (",
                                               t, n + 1) +
                                        why + ")");
      }
      const std::string angle = AngleProblem(joints, *theta);
      if (!angle.empty()) {
        throw InvalidParameter(key, FormatText("the gait cannot be walked: at t = %.3f s leg %d "
                                               "needs ",
                                               t, n + 1) +
                                        angle);
      }
      if (k > 0) {
        for (int j = 0; j < 3; ++j) {
          const double rate = std::abs((*theta)[j] - previous[static_cast<std::size_t>(n)][j]) / dt;
          const double top = TopSpeed(joints, j);
          if (rate > top) {
            throw InvalidParameter(
                StrideKey(params),
                FormatText("the gait is faster than the joints can turn: at t = %.3f s leg %d "
                           "joint %d turns at %.3g rad/s, beyond the ",
                           t, n + 1, j + 1, rate) +
                    kJointTypes[j] +
                    FormatText("'s %.3g rad/s (voltage limit less brush drop over the back-EMF); "
                               "a longer cycle, a shorter stride or a higher duty factor",
                               top));
          }
        }
      }
      previous[static_cast<std::size_t>(n)] = *theta;
    }
  }
}

}  // namespace aquasim::hexapod
