// The walking gait's plan (see gait_plan.h).
#include "models/hexapod/gait_plan.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "common/errors.h"
#include "common/text_format.h"
#include "common/units.h"

namespace aquasim::hexapod {
namespace {

std::string Number(double value) { return FormatText("%.6g", value); }

double DutyFactor(const GaitParams& p, const GaitPattern* pattern, double speed) {
  if (p.duty_factor > 0.0) return p.duty_factor;
  if (p.transfer_speed > 0.0) {
    if (!(speed > 0.0)) {
      throw InvalidParameter("joints.gait.transfer_speed",
                             "gives the duty factor v_t / (v_t + v_b) only for a moving body; "
                             "give duty_factor for a gait on the spot");
    }
    return p.transfer_speed / (p.transfer_speed + speed);
  }
  if (pattern == nullptr) {
    throw InvalidParameter("joints.gait.duty_factor",
                           "a free pattern needs its duty factor (or transfer_speed)");
  }
  return pattern->duty_factor;
}

double CycleTime(const GaitParams& p, double speed) {
  if (p.cycle_time > 0.0 && p.stride_length > 0.0) {
    throw InvalidParameter("joints.gait.stride_length",
                           "give cycle_time or stride_length, not both (stride = speed x cycle "
                           "time)");
  }
  if (p.cycle_time > 0.0) return p.cycle_time;
  if (!(p.stride_length > 0.0)) {
    throw InvalidParameter("joints.gait.cycle_time", "give cycle_time or stride_length");
  }
  if (!(speed > 0.0)) {
    throw InvalidParameter("joints.gait.stride_length",
                           "a stride length needs a body speed; give cycle_time for a gait on "
                           "the spot");
  }
  return p.stride_length / speed;
}

// ∫₀ˢ (cos, sin)(ψ₀ + ωσ) dσ = s·sinc(ωs/2)·(cos, sin)(ψ₀ + ωs/2).
Eigen::Vector2d TurnIntegral(double yaw0, double rate, double s) {
  const double half = 0.5 * rate * s;
  const double sinc = std::abs(half) < 1e-4 ? 1.0 - half * half / 6.0 : std::sin(half) / half;
  const double mid = yaw0 + half;
  return s * sinc * Eigen::Vector2d(std::cos(mid), std::sin(mid));
}

// Smoothstep and its integral.
double Smooth(double tau) { return tau * tau * (3.0 - 2.0 * tau); }

}  // namespace

ResolvedGait ResolveGait(const GaitParams& p) {
  const GaitPattern* pattern = FindGaitPattern(p.pattern);
  ResolvedGait g;
  g.velocity = Eigen::Vector2d(p.forward_speed, p.sideways_speed);
  const double speed = g.velocity.norm();
  g.duty_factor = DutyFactor(p, pattern, speed);
  if (!(g.duty_factor > 0.0 && g.duty_factor < 1.0)) {
    throw InvalidParameter("joints.gait.duty_factor",
                           "duty factor " + Number(g.duty_factor) + " is not within (0, 1)");
  }
  if (!p.phases.empty()) {
    if (p.phases.size() != kLegs) {
      throw InvalidParameter("joints.gait.phases",
                             "needs one phase per leg (6), got " + std::to_string(p.phases.size()));
    }
    for (std::size_t n = 0; n < kLegs; ++n) {
      if (!(p.phases[n] < 1.0)) {
        throw InvalidParameter(
            "joints.gait.phases[" + std::to_string(n) + "]",
            "a phase is a fraction of the cycle in [0, 1), got " + Number(p.phases[n]));
      }
      g.phases[n] = p.phases[n];
    }
  } else if (pattern != nullptr) {
    g.phases = pattern->phases;
  } else {
    throw InvalidParameter("joints.gait.phases", "a free pattern needs the six legs' phases");
  }
  g.cycle_time = CycleTime(p, speed);
  g.yaw_rate = p.yaw_rate;
  g.step_height = p.step_height;
  g.body_height = p.body_height;
  g.start_time = p.start_time;
  g.ramp_time = p.ramp_time;
  g.timing_tolerance = p.timing_tolerance;
  return g;
}

GaitPlan::GaitPlan(const ResolvedGait& gait, const std::array<Eigen::Vector3d, kLegs>& stance,
                   const Ground& ground, const Eigen::Vector3d& start, double start_yaw,
                   double stance_body_height)
    : gait_(gait), stance_(stance), ground_(ground), start_(start), start_yaw_(start_yaw) {
  start_ground_z_ = MeanGroundZ(0.0);
  const double height = gait_.body_height > 0.0 ? gait_.body_height : stance_body_height;
  target_offset_ = -height;
}

double GaitPlan::Progress(double t) const {
  const double since = t - gait_.start_time;
  if (!(since > 0.0)) return 0.0;
  const double ramp = gait_.ramp_time;
  if (since >= ramp) return 0.5 * ramp + (since - ramp);
  const double tau = since / ramp;
  return ramp * tau * tau * tau * (1.0 - 0.5 * tau);  // ∫ 3τ² − 2τ³
}

double GaitPlan::ProgressRate(double t) const {
  const double since = t - gait_.start_time;
  if (!(since > 0.0)) return 0.0;
  if (since >= gait_.ramp_time) return 1.0;
  return Smooth(since / gait_.ramp_time);
}

LegPhase GaitPlan::Phase(int leg, double s) const {
  const double sigma = s / gait_.cycle_time - gait_.phases[static_cast<std::size_t>(leg)];
  LegPhase phase;
  if (!(sigma > 0.0)) return phase;  // the start's stance
  const double k = std::floor(sigma);
  const double w = sigma - k;
  const double flight = 1.0 - gait_.duty_factor;
  phase.step = static_cast<int>(k) + 1;
  if (w < flight) {
    phase.transfer = true;
    phase.fraction = w / flight;
  }
  return phase;
}

Eigen::Vector2d GaitPlan::PlanarPosition(double s) const {
  const Eigen::Vector2d along = TurnIntegral(start_yaw_, gait_.yaw_rate, s);
  const Eigen::Vector2d v = gait_.velocity;
  // ∫ Rz(ψ) v = (v_x·∫cos − v_y·∫sin, v_x·∫sin + v_y·∫cos).
  return start_.head<2>() +
         Eigen::Vector2d(v[0] * along[0] - v[1] * along[1], v[0] * along[1] + v[1] * along[0]);
}

Eigen::Vector3d GaitPlan::Foothold(int leg, int k) const {
  FootholdMemo& memo = footholds_[static_cast<std::size_t>(leg)];
  for (std::size_t i = 0; i < memo.step.size(); ++i) {
    if (memo.step[i] == k) return memo.at[i];
  }
  const std::size_t slot = memo.next;
  memo.next = (memo.next + 1) % memo.step.size();
  memo.step[slot] = k;
  memo.at[slot] = ComputeFoothold(leg, k);
  return memo.at[slot];
}

Eigen::Vector3d GaitPlan::ComputeFoothold(int leg, int k) const {
  const Eigen::Vector3d& point = stance_[static_cast<std::size_t>(leg)];
  // The start's foothold: under the start pose; then at mid-support.
  const double s =
      k == 0 ? 0.0
             : (gait_.phases[static_cast<std::size_t>(leg)] + k - 0.5 * gait_.duty_factor) *
                   gait_.cycle_time;
  const double yaw = start_yaw_ + gait_.yaw_rate * s;
  const double c = std::cos(yaw), sn = std::sin(yaw);
  const Eigen::Vector2d at = PlanarPosition(s) + Eigen::Vector2d(c * point[0] - sn * point[1],
                                                                 sn * point[0] + c * point[1]);
  return {at[0], at[1], ground_.SurfaceZ(at[0], at[1])};
}

double GaitPlan::Landing(int leg, int k) const {
  return (gait_.phases[static_cast<std::size_t>(leg)] + (k - 1) + (1.0 - gait_.duty_factor)) *
         gait_.cycle_time;
}

Eigen::Vector3d GaitPlan::Foot(int leg, double s) const {
  const LegPhase phase = Phase(leg, s);
  if (!phase.transfer) return Foothold(leg, phase.step);
  return TransferFoot(leg, phase, Foothold(leg, phase.step - 1));
}

double GaitPlan::Cycloid(double u) {
  return u - std::sin(2.0 * units::kPi * u) / (2.0 * units::kPi);
}

double GaitPlan::CycloidRate(double u) { return 1.0 - std::cos(2.0 * units::kPi * u); }

Eigen::Vector3d GaitPlan::TransferFoot(int leg, const LegPhase& phase, const Eigen::Vector3d& from,
                                       Eigen::Vector3d* rate) const {
  const Eigen::Vector3d to = Foothold(leg, phase.step);
  const double u = phase.fraction;
  const double sine = std::sin(2.0 * units::kPi * u), cosine = std::cos(2.0 * units::kPi * u);
  Eigen::Vector3d foot = from + (to - from) * (u - sine / (2.0 * units::kPi));  // Cycloid(u)
  foot[2] -= gait_.step_height * 0.5 * (1.0 - cosine);                          // z down
  if (rate != nullptr) {
    *rate = (to - from) * (1.0 - cosine);  // CycloidRate(u)
    (*rate)[2] -= gait_.step_height * units::kPi * sine;
    *rate *= TransferRate();
  }
  return foot;
}

double GaitPlan::MeanGroundZ(double s, double* rate) const {
  double sum = 0.0, sum_rate = 0.0;
  for (int n = 0; n < kLegs; ++n) {
    const LegPhase phase = Phase(n, s);
    if (!phase.transfer) {
      sum += Foothold(n, phase.step)[2];
      continue;
    }
    const double c = Cycloid(phase.fraction);
    const double from = Foothold(n, phase.step - 1)[2], to = Foothold(n, phase.step)[2];
    sum += (1.0 - c) * from + c * to;
    if (rate != nullptr) sum_rate += CycloidRate(phase.fraction) * TransferRate() * (to - from);
  }
  if (rate != nullptr) *rate = sum_rate / kLegs;
  return sum / kLegs;
}

Eigen::Vector3d GaitPlan::VelocityInBody(double t, const Eigen::Vector3d& in_body,
                                         const Eigen::Vector3d& velocity) const {
  // b = Rz(ψ)ᵀ(w − p): ḃ = Rz(ψ)ᵀ(ẇ − ṗ) − ψ̇ ẑ × b.
  const Pose& pose = PoseAt(t);
  const Eigen::Vector3d relative = velocity - pose.velocity;
  const double c = pose.cos_yaw, s = pose.sin_yaw;
  return {c * relative[0] + s * relative[1] + pose.yaw_rate * in_body[1],
          -s * relative[0] + c * relative[1] - pose.yaw_rate * in_body[0], relative[2]};
}

const GaitPlan::Pose& GaitPlan::PoseAt(double t) const {
  for (std::size_t i = 0; i < poses_.size(); ++i) {
    if (pose_set_[i] && poses_[i].t == t) return poses_[i];
  }
  const std::size_t slot = next_pose_;
  next_pose_ = (next_pose_ + 1) % poses_.size();
  poses_[slot] = ComputePose(t);
  pose_set_[slot] = true;
  return poses_[slot];
}

GaitPlan::Pose GaitPlan::ComputePose(double t) const {
  Pose pose;
  pose.t = t;
  const double s = Progress(t);
  const double s_rate = ProgressRate(t);
  pose.yaw = start_yaw_ + gait_.yaw_rate * s;
  pose.yaw_rate = gait_.yaw_rate * s_rate;
  pose.cos_yaw = std::cos(pose.yaw);
  pose.sin_yaw = std::sin(pose.yaw);
  const Eigen::Vector2d planar = PlanarPosition(s);
  // The height: the ground under the feet, and the offset ramped from the
  // start's to the target's, offset + (target − offset)·Smooth(τ).
  const double start_offset = start_[2] - start_ground_z_;
  const double since = t - gait_.start_time;
  const double tau = gait_.ramp_time > 0.0 ? std::clamp(since / gait_.ramp_time, 0.0, 1.0)
                                           : (since > 0.0 ? 1.0 : 0.0);
  const double offset = start_offset + (target_offset_ - start_offset) * Smooth(tau);
  double ground_rate = 0.0;
  pose.position = Eigen::Vector3d(planar[0], planar[1], MeanGroundZ(s, &ground_rate) + offset);
  // Its velocity: ṡ·Rz(ψ)·v along the path; dSmooth/dτ = 6τ(1 − τ).
  const double offset_rate =
      gait_.ramp_time > 0.0 && tau > 0.0 && tau < 1.0
          ? (target_offset_ - start_offset) * 6.0 * tau * (1.0 - tau) / gait_.ramp_time
          : 0.0;
  const Eigen::Vector2d v = gait_.velocity;
  const double c = pose.cos_yaw, sn = pose.sin_yaw;
  pose.velocity = Eigen::Vector3d(s_rate * (c * v[0] - sn * v[1]), s_rate * (sn * v[0] + c * v[1]),
                                  s_rate * ground_rate + offset_rate);
  return pose;
}

Eigen::Vector3d GaitPlan::BodyPosition(double t) const { return PoseAt(t).position; }

Eigen::Vector3d GaitPlan::FootInBody(int leg, double t) const {
  return InBody(t, Foot(leg, Progress(t)));
}

Eigen::Vector3d GaitPlan::InBody(double t, const Eigen::Vector3d& world) const {
  const Pose& pose = PoseAt(t);
  const Eigen::Vector3d relative = world - pose.position;
  const double c = pose.cos_yaw, s = pose.sin_yaw;
  return {c * relative[0] + s * relative[1], -s * relative[0] + c * relative[1], relative[2]};
}

}  // namespace aquasim::hexapod
