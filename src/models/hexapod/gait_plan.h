// The walking gait's plan (docs/model.md "Hexapod, the gait"): where the
// body and each foot are meant to be at time t, as pure functions of t.
//
// A gait clock s(t) (the progress, [s]) stands still until start_time,
// then speeds up smoothly over ramp_time (ṡ = 3τ² − 2τ³, τ the fraction
// of the ramp) and runs at ṡ = 1 after it; the whole periodic plan runs on
// s, so the ramp slows body and feet alike. The body's planned pose is
// level, yawed by ψ(s) = ψ₀ + ω·s, at p(s) = p₀ + ∫₀ˢ Rz(ψ) v dσ (closed
// form), its height ramped in t from the start to body_height over the
// mean ground under the feet's footholds.
//
// Leg n lifts off at s = (φ_n + k)·T, k = 0, 1, …, flies for (1 − β)·T and
// stands for β·T. Its k-th foothold is its stance point (the foot at the
// default joint angles, body frame) placed by the body's planned pose at
// the middle of the k-th support, on the ground's surface; the 0-th is
// where the foot stands at the start. In transfer the foot goes from one
// foothold to the next along a cycloid, c(u) = u − sin(2πu)/(2π), u the
// fraction of the transfer (zero speed at lift-off and touch-down), lifted
// by step_height·(1 − cos 2πu)/2.
#pragma once

#include <Eigen/Core>
#include <array>

#include "models/hexapod/gait_params.h"
#include "models/hexapod/ground.h"
#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/leg_kinematics.h"

namespace aquasim::hexapod {

// The gait's parameters with the defaults resolved; InvalidParameter
// (key paths under joints.gait) when they do not make a gait.
struct ResolvedGait {
  double duty_factor = 0.5;                  // β
  double cycle_time = 1.0;                   // T [s]
  std::array<double, kLegs> phases{};        // φ_n [cycles]
  Eigen::Vector2d velocity{0.0, 0.0};        // body frame [m/s]
  double yaw_rate = 0.0;                     // [rad/s]
  double step_height = 0.1;                  // [m]
  double body_height = 0.0;                  // [m], 0: the stance's
  double start_time = 0.0, ramp_time = 0.0;  // [s]
  double timing_tolerance = 0.01;            // [s]
};
ResolvedGait ResolveGait(const GaitParams& params);

// Where a leg is in its cycle.
struct LegPhase {
  bool transfer = false;  // in the air by plan
  double fraction = 0.0;  // u, the fraction of the transfer done (transfer only)
  int step = 0;           // the foothold it stands on (support) or flies to (transfer)
};

class GaitPlan {
 public:
  // `stance`: each leg's stance point (body frame); `start` and
  // `start_yaw`: the body's pose at t = 0; `ground`: where the footholds
  // are (it must outlive the plan).
  GaitPlan(const ResolvedGait& gait, const std::array<Eigen::Vector3d, kLegs>& stance,
           const Ground& ground, const Eigen::Vector3d& start, double start_yaw,
           double stance_body_height);

  double Progress(double t) const;      // s(t) [s]
  double ProgressRate(double t) const;  // ṡ(t)
  LegPhase Phase(int leg, double s) const;
  // The planned foot of leg n at progress s (world), and its k-th foothold.
  Eigen::Vector3d Foot(int leg, double s) const;
  Eigen::Vector3d Foothold(int leg, int k) const;
  // The foot of a leg in transfer `phase`, lifted off at `from` (world);
  // with `rate`, also its d/ds (world, per unit progress).
  Eigen::Vector3d TransferFoot(int leg, const LegPhase& phase, const Eigen::Vector3d& from,
                               Eigen::Vector3d* rate = nullptr) const;
  // The planned body position (world) and yaw at time t.
  Eigen::Vector3d BodyPosition(double t) const;
  double BodyYaw(double t) const { return start_yaw_ + gait_.yaw_rate * Progress(t); }
  // The planned foot of leg n at time t in the planned body frame, and a
  // world point in it.
  Eigen::Vector3d FootInBody(int leg, double t) const;
  Eigen::Vector3d InBody(double t, const Eigen::Vector3d& world) const;
  // d/dt of InBody(t, w(t)) for a world point w at `in_body` (InBody(t,
  // w)) moving at `velocity`.
  Eigen::Vector3d VelocityInBody(double t, const Eigen::Vector3d& in_body,
                                 const Eigen::Vector3d& velocity) const;
  // Progress at which the transfer to foothold k of leg n ends (k ≥ 1).
  double Landing(int leg, int k) const;
  const ResolvedGait& gait() const { return gait_; }

 private:
  // The planned body pose at t: position, yaw and its cosine and sine.
  struct Pose {
    double t = 0.0;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // world [m/s]
    double yaw = 0.0, cos_yaw = 1.0, sin_yaw = 0.0;
    double yaw_rate = 0.0;  // [rad/s]
  };
  const Pose& PoseAt(double t) const;
  Pose ComputePose(double t) const;
  // The body's planned horizontal position and yaw at progress s.
  Eigen::Vector2d PlanarPosition(double s) const;
  Eigen::Vector3d ComputeFoothold(int leg, int k) const;
  // The feet's mean base height (footholds interpolated, no lift) at s,
  // and its d/ds (into `rate`).
  double MeanGroundZ(double s, double* rate = nullptr) const;
  // The cycloid's advance c(u) and dc/du, and du/ds in a transfer.
  static double Cycloid(double u);
  static double CycloidRate(double u);
  double TransferRate() const { return 1.0 / ((1.0 - gait_.duty_factor) * gait_.cycle_time); }

  // Memos of pure functions of their arguments (the last poses asked for,
  // a few footholds per leg): an update asks for the same pose and
  // footholds for every leg. Values are the same with or without them; one
  // plan serves one run.
  struct FootholdMemo {
    std::array<int, 3> step{-1, -1, -1};
    std::array<Eigen::Vector3d, 3> at{};
    std::size_t next = 0;
  };
  mutable std::array<Pose, 4> poses_{};
  mutable std::array<bool, 4> pose_set_{};
  mutable std::size_t next_pose_ = 0;
  mutable std::array<FootholdMemo, kLegs> footholds_{};
  ResolvedGait gait_;
  std::array<Eigen::Vector3d, kLegs> stance_;
  const Ground& ground_;
  Eigen::Vector3d start_;
  double start_yaw_;
  double start_ground_z_;  // MeanGroundZ(0)
  double target_offset_;   // planned body z over the mean ground after the ramp
};

}  // namespace aquasim::hexapod
