// The walking gait's commander (`joints.gait` of the servo hexapod;
// docs/model.md "Hexapod, the gait"): the joint orders of each leg are the
// inverse kinematics (leg_kinematics.h) of its planned foot (gait_plan.h)
// in the planned body frame, and go through the servos like any orders.
// A leg in the rising half of its transfer is lifted (contact intent
// kLift: its foot is released and cannot touch down); in the falling half
// contact is left to the physics, so a foot touches down where it meets
// the ground, early or late against the plan. The orders close the loop
// on where the feet are (TargetFoot): a support leg's foot is ordered to
// where it is pinned, not to the plan's foothold, so the body follows its
// planned path over the feet as they stand and errors in footholds do not
// add up from step to step. Order rates are central
// differences of the planned foot (1 µs ahead; the plan is smooth within
// every phase) through the leg's Jacobian, θ̇ = J⁻¹·ḟ.
//
// Signals: `stability_margin` (support_polygon.h, of the pinned feet about
// the body centre, the centre of mass of the massless-legged robot) and per
// leg `legN_planned_support` (1 while the plan has the foot down).
// Its metrics: gait_metrics.h.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "models/hexapod/commander.h"
#include "models/hexapod/gait_plan.h"
#include "models/hexapod/leg_kinematics.h"

namespace aquasim::hexapod {

// What the walking metrics compare with: the commanded motion.
struct GaitCommand {
  ResolvedGait gait;
  double mass = 0.0, gravity = 0.0;  // for the cost of transport
};

class GaitCommander final : public Commander {
 public:
  GaitCommander(const ResolvedGait& gait, const std::array<LegGeometry, kLegs>& legs,
                const Eigen::Vector3d& stance_angles, const Ground& ground,
                const Eigen::Vector3d& start, double start_yaw, GaitCommand command);

  Eigen::Vector3d Orders(int leg, double t, const LegState& now) const override;
  Eigen::Vector3d OrderRates(int leg, double t, const LegState& now) const override;
  ContactIntent Intent(int leg, double t) const override;
  std::optional<Eigen::Vector3d> OrderedFoot(int leg, double t, const LegState& now) const override;
  // The walk: from the gait's start time.
  MetricsWindow Window() const override;
  std::optional<double> TouchdownLateness(int leg, double t) const override;
  // Also the support lost: the body more than a step height (at least
  // 5 cm) below its planned height.
  std::optional<std::string> Problem(double t, const Eigen::VectorXd& x,
                                     const std::array<LegState, kLegs>& legs) const override;
  void WriteSignals(double t, const Eigen::VectorXd& x, const HexapodState& state,
                    const sim::PartState& signals, double* y) const override;
  std::unique_ptr<PartMetrics> MakeMetrics(const sim::PartState& declared) const override;

  const GaitPlan& plan() const { return plan_; }
  const std::array<LegGeometry, kLegs>& legs() const { return legs_; }
  const Eigen::Vector3d& stance_angles() const { return stance_angles_; }
  // Where leg n's foot is meant to be at t (world), the leg being as `now`:
  // a pinned foot stays where it stands (the plan's foothold once it
  // lands, early or on time); a lifted one flies from where it lifted off
  // to its next foothold; a foot late for its foothold reaches down for
  // the ground at the transfer's descent speed (up to 2 step heights).
  // With `velocity`, also its rate (world, m/s).
  Eigen::Vector3d TargetFoot(int leg, double t, const LegState& now,
                             Eigen::Vector3d* velocity = nullptr) const;
  // Leg n's joint angles for its target foot at t, or nothing (`why`).
  std::optional<Eigen::Vector3d> PlannedAngles(int leg, double t, const LegState& now,
                                               std::string* why) const;

 private:
  std::array<LegGeometry, kLegs> legs_;
  Eigen::Vector3d stance_angles_;
  GaitPlan plan_;
  GaitCommand command_;
  // A memo per leg of the last inverse kinematics (an update asks for a
  // leg's orders several times at one time: its outputs, its drive, the
  // reach check); the same values with or without it.
  // Keyed by what the target depends on: the time and the leg's contact
  // and pin.
  struct AnglesMemo {
    bool set = false;
    double t = 0.0;
    bool pinned = false, landed = false;
    Eigen::Vector3d pin = Eigen::Vector3d::Zero();
    Eigen::Vector3d foot = Eigen::Vector3d::Zero();      // in the planned body frame
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // the target's, world
    std::optional<Eigen::Vector3d> angles;
    Eigen::Matrix3d jacobian = Eigen::Matrix3d::Zero();  // at the angles
    std::string why;
  };
  mutable std::array<AnglesMemo, kLegs> angles_{};
};

// What gait commanders record and measure: the signals above, the walking
// metrics (gait_metrics.h), over the walk.
CommanderDeclarations Declarations(const GaitParams& gait);

// The gait's commander for the robot of `setting` (the gait check builds
// it alone, the parts through MakeCommander).
std::unique_ptr<GaitCommander> MakeGaitCommander(const GaitParams& gait,
                                                 const CommanderSetting& setting);
inline std::unique_ptr<Commander> MakeCommander(const GaitParams& gait,
                                                const CommanderSetting& setting) {
  return MakeGaitCommander(gait, setting);
}

}  // namespace aquasim::hexapod
