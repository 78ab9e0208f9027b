// The walking gait's commander (see gait_commander.h).
#include "models/hexapod/gait_commander.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "common/errors.h"
#include "common/text_format.h"
#include "common/units.h"
#include "models/hexapod/gait_metrics.h"
#include "models/hexapod/hexapod_signals.h"
#include "models/hexapod/rigid_body.h"
#include "models/hexapod/support_polygon.h"

namespace aquasim::hexapod {
namespace {

std::array<Eigen::Vector3d, kLegs> StancePoints(const std::array<LegGeometry, kLegs>& legs,
                                                const Eigen::Vector3d& angles) {
  std::array<Eigen::Vector3d, kLegs> points;
  for (std::size_t n = 0; n < kLegs; ++n) points[n] = ForwardKinematics(legs[n], angles);
  return points;
}

}  // namespace

std::unique_ptr<GaitCommander> MakeGaitCommander(const GaitParams& gait,
                                                 const CommanderSetting& setting) {
  const ResolvedGait resolved = ResolveGait(gait);
  return std::make_unique<GaitCommander>(resolved, setting.legs, setting.default_angles,
                                         *setting.ground, setting.start, setting.start_yaw,
                                         GaitCommand{resolved, setting.mass, setting.gravity});
}

GaitCommander::GaitCommander(const ResolvedGait& gait, const std::array<LegGeometry, kLegs>& legs,
                             const Eigen::Vector3d& stance_angles, const Ground& ground,
                             const Eigen::Vector3d& start, double start_yaw, GaitCommand command)
    : legs_(legs),
      stance_angles_(stance_angles),
      plan_(gait, StancePoints(legs, stance_angles), ground, start, start_yaw,
            ForwardKinematics(legs[0], stance_angles)[2]),
      command_(std::move(command)) {}

Eigen::Vector3d GaitCommander::TargetFoot(int leg, double t, const LegState& now,
                                          Eigen::Vector3d* velocity) const {
  const double s = plan_.Progress(t);
  const double s_rate = plan_.ProgressRate(t);
  const LegPhase phase = plan_.Phase(leg, s);
  if (velocity != nullptr) velocity->setZero();
  if (now.pinned && (!phase.transfer || phase.fraction >= 0.5)) return now.pin;
  if (phase.transfer) {
    const Eigen::Vector3d from = now.landed ? now.pin : plan_.Foothold(leg, 0);
    const Eigen::Vector3d foot = plan_.TransferFoot(leg, phase, from, velocity);
    if (velocity != nullptr) *velocity *= s_rate;
    return foot;
  }
  Eigen::Vector3d foot = plan_.Foothold(leg, phase.step);
  if (phase.step > 0 && !now.pinned) {
    // Late: reach down at the descent's mean speed, 2·step height per
    // transfer time.
    const ResolvedGait& g = plan_.gait();
    const double descent = 2.0 * g.step_height / ((1.0 - g.duty_factor) * g.cycle_time);
    const double reach = descent * (s - plan_.Landing(leg, phase.step));
    foot[2] += std::min(reach, 2.0 * g.step_height);
    if (velocity != nullptr && reach < 2.0 * g.step_height) (*velocity)[2] = descent * s_rate;
  }
  return foot;
}

std::optional<Eigen::Vector3d> GaitCommander::PlannedAngles(int leg, double t, const LegState& now,
                                                            std::string* why) const {
  AnglesMemo& memo = angles_[static_cast<std::size_t>(leg)];
  if (!memo.set || memo.t != t || memo.pinned != now.pinned || memo.landed != now.landed ||
      memo.pin != now.pin) {
    memo.set = true;
    memo.t = t;
    memo.pinned = now.pinned;
    memo.landed = now.landed;
    memo.pin = now.pin;
    memo.foot = plan_.InBody(t, TargetFoot(leg, t, now, &memo.velocity));
    memo.why.clear();
    memo.angles.reset();
    if (const auto solution = InverseKinematicsWithJacobian(legs_[static_cast<std::size_t>(leg)],
                                                            memo.foot, &memo.why)) {
      memo.angles = solution->theta;
      memo.jacobian = solution->jacobian;
    }
  }
  if (why != nullptr) *why = memo.why;
  return memo.angles;
}

Eigen::Vector3d GaitCommander::Orders(int leg, double t, const LegState& now) const {
  // Out of reach (terrain the check did not see): the stance angles; the
  // run ends at the update (Problem).
  return PlannedAngles(leg, t, now, nullptr).value_or(stance_angles_);
}

Eigen::Vector3d GaitCommander::OrderRates(int leg, double t, const LegState& now) const {
  if (!PlannedAngles(leg, t, now, nullptr)) return Eigen::Vector3d::Zero();
  // θ̇ = J⁻¹·ḃ, ḃ the rate of the target foot in the planned body frame.
  const AnglesMemo& memo = angles_[static_cast<std::size_t>(leg)];
  return memo.jacobian.partialPivLu().solve(plan_.VelocityInBody(t, memo.foot, memo.velocity));
}

std::optional<Eigen::Vector3d> GaitCommander::OrderedFoot(int leg, double t,
                                                          const LegState& now) const {
  if (!PlannedAngles(leg, t, now, nullptr)) return std::nullopt;  // ordered to the stance
  return angles_[static_cast<std::size_t>(leg)].foot;
}

ContactIntent GaitCommander::Intent(int leg, double t) const {
  const LegPhase phase = plan_.Phase(leg, plan_.Progress(t));
  return phase.transfer && phase.fraction < 0.5 ? ContactIntent::kLift : ContactIntent::kAny;
}

std::optional<double> GaitCommander::TouchdownLateness(int leg, double t) const {
  const double s = plan_.Progress(t);
  const LegPhase phase = plan_.Phase(leg, s);
  if (phase.step == 0) return std::nullopt;  // the start's stance: no plan
  // Early: the plan's landing still ahead; late: since the plan's landing.
  // Progress to time: after the ramp ṡ = 1; in it, by the rate now.
  const double rate = std::max(plan_.ProgressRate(t), 1e-6);
  const double late = (s - plan_.Landing(leg, phase.step)) / rate;
  if (std::abs(late) <= plan_.gait().timing_tolerance) return std::nullopt;
  return late;
}

std::optional<std::string> GaitCommander::Problem(double t, const Eigen::VectorXd& x,
                                                  const std::array<LegState, kLegs>& legs) const {
  for (int n = 0; n < kLegs; ++n) {
    std::string why;
    const LegState& now = legs[static_cast<std::size_t>(n)];
    if (!PlannedAngles(n, t, now, &why)) {
      const Eigen::Vector3d foot = TargetFoot(n, t, now);
      return "leg " + std::to_string(n + 1) + ": the gait's foot at" +
             FormatText(" (%.3f, %.3f, %.3f) m: ", foot[0], foot[1], foot[2]) + why;
    }
  }
  const double sunk = x[RigidBody::kPosition + 2] - plan_.BodyPosition(t)[2];  // z down
  const double limit = std::max(plan_.gait().step_height, 0.05);
  if (sunk > limit) {
    return FormatText(
        "support lost: the body is %.3f m below its planned height (more than %.3f m)", sunk,
        limit);
  }
  return std::nullopt;
}

namespace {

// The window of a gait's totals, in their descriptions.
constexpr const char* kWalkWindow = "in the walk";

// Where the gait's signals are.
struct GaitSignals {
  int margin = -1;
  std::array<int, kLegs> planned_support{};
};

GaitSignals DeclareGaitSignals(sim::SignalLayout& layout) {
  GaitSignals at;
  at.margin = layout.Add("stability_margin", "m",
                         "static stability margin: distance of the body centre's ground "
                         "projection inside (> 0) or outside the pinned feet's support polygon");
  for (int n = 0; n < kLegs; ++n) {
    at.planned_support[static_cast<std::size_t>(n)] = layout.Add(
        LegSignalName(n, "planned_support"), "1", "1 while the gait plans the foot on the ground");
  }
  return at;
}

}  // namespace

CommanderDeclarations Declarations(const GaitParams&) {
  CommanderDeclarations declared{"gait", kWalkWindow};
  declared.signals = [](sim::SignalLayout& layout) {
    return sim::PartState::Of(DeclareGaitSignals(layout));
  };
  declared.metrics = [](const std::vector<sim::Channel>& channels, sim::MetricsLayout& layout) {
    return sim::PartState::Of(GaitMetrics::Declare(channels, layout));
  };
  return declared;
}

void GaitCommander::WriteSignals(double t, const Eigen::VectorXd& x, const HexapodState& state,
                                 const sim::PartState& signals, double* y) const {
  const GaitSignals& at = signals.As<GaitSignals>();
  std::vector<Eigen::Vector2d> feet;
  for (const LegState& leg : state.legs) {
    if (leg.pinned) feet.emplace_back(leg.pin[0], leg.pin[1]);
  }
  const Eigen::Vector2d centre(x[RigidBody::kPosition], x[RigidBody::kPosition + 1]);
  y[at.margin] = StabilityMargin(std::move(feet), centre);
  const double s = plan_.Progress(t);
  for (int n = 0; n < kLegs; ++n) {
    y[at.planned_support[static_cast<std::size_t>(n)]] = plan_.Phase(n, s).transfer ? 0.0 : 1.0;
  }
}

MetricsWindow GaitCommander::Window() const { return {plan_.gait().start_time, kWalkWindow}; }

std::unique_ptr<PartMetrics> GaitCommander::MakeMetrics(const sim::PartState& declared) const {
  return std::make_unique<GaitMetrics>(declared.As<GaitMetrics::Declared>(), plan_, command_);
}

}  // namespace aquasim::hexapod
