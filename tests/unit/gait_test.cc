// The walking hexapod (docs/model.md "Hexapod, the gait"): the support
// polygon's margin against hand-computed stances; the plan's foot paths,
// footholds and turning path against their closed forms; and walks of the
// servo robot: pinned feet where their legs' angles put them, lift-offs at
// the planned phases and the planned duty factor realised, no drift from a
// symmetric gait, the commanded speed reached, the electrical energy
// accounted for, Euler converging to CVODE, gaits the legs cannot walk
// refused at load (a body height at knee 1's limit stands, one just below
// it does not), terrain failures with their reasons, early and late
// touchdowns recorded.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "common/errors.h"
#include "common/units.h"
#include "config/experiment_loader.h"
#include "config/number_format.h"
#include "convergence.h"
#include "integrators/cvode_integrator.h"
#include "integrators/explicit_euler.h"
#include "models/hexapod/flat_ground.h"
#include "models/hexapod/gait_commander.h"
#include "models/hexapod/hexapod.h"
#include "models/hexapod/pinned_leg.h"
#include "models/hexapod/rotation.h"
#include "models/hexapod/step_ground.h"
#include "models/hexapod/support_polygon.h"
#include "sim/simulator.h"

namespace aquasim::hexapod {
namespace {

using Eigen::Vector2d;
using Eigen::Vector3d;

// --- the stability margin -------------------------------------------------

std::vector<Vector2d> Ring(double radius, std::initializer_list<int> legs) {
  std::vector<Vector2d> feet;
  for (const int n : legs) {
    const double a = (n - 1) * units::kPi / 3.0;
    feet.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return feet;
}

TEST(StabilityMargin, HandComputedStances) {
  const double r = 1.046;
  // Six feet on a regular hexagon: the apothem r·cos 30°.
  EXPECT_NEAR(StabilityMargin(Ring(r, {1, 2, 3, 4, 5, 6}), {0, 0}), r * std::sqrt(3.0) / 2, 1e-12);
  // A tripod (an equilateral triangle in the same circle): r·cos 60° = r/2.
  EXPECT_NEAR(StabilityMargin(Ring(r, {1, 3, 5}), {0, 0}), r / 2, 1e-12);
  // The centre moved 0.2 m towards foot 1: the far edge (feet 3, 5) at
  // x = −r/2 is now r/2 + 0.2 away, the near edges closer: the distance to
  // the line through feet 1 and 3, |(c − p1) × (p3 − p1)| / |p3 − p1|.
  const std::vector<Vector2d> tripod = Ring(r, {1, 3, 5});
  const Vector2d c(0.2, 0.0);
  const Vector2d e = tripod[1] - tripod[0], d = c - tripod[0];
  const double to_edge = std::abs(e[0] * d[1] - e[1] * d[0]) / e.norm();
  EXPECT_NEAR(StabilityMargin(tripod, c), to_edge, 1e-12);
  EXPECT_NEAR(to_edge, (r - 0.2) / 2, 1e-12);  // the same by similar triangles
  // Outside: negative, the distance to the nearest edge.
  EXPECT_NEAR(StabilityMargin(tripod, {-r, 0.0}), -(r - r / 2), 1e-12);
  // Two feet: no polygon, minus the distance to the segment between them.
  EXPECT_NEAR(StabilityMargin(Ring(r, {2, 6}), {0, 0}), -r / 2, 1e-12);
  // One foot: minus the distance to it; none: NaN.
  EXPECT_NEAR(StabilityMargin(Ring(r, {4}), {0, 0}), -r, 1e-12);
  EXPECT_TRUE(std::isnan(StabilityMargin({}, {0, 0})));
  // Collinear feet make no polygon either (the hull drops the middle one).
  EXPECT_NEAR(StabilityMargin({{-1, 0}, {0, 0}, {1, 0}}, {0, 0.5}), -0.5, 1e-12);
}

// --- the plan --------------------------------------------------------------

GaitParams Tripod(double speed = 0.05, double stride = 0.2) {
  GaitParams g;
  g.pattern = "tripod";
  g.forward_speed = speed;
  g.stride_length = stride;
  g.step_height = 0.08;
  return g;
}

HexapodParams Walk(const GaitParams& gait) {
  HexapodParams p;
  ServoJoints servo;
  servo.control_period = 0.001;
  servo.gait = gait;
  p.joints = servo;
  p.update_period = 0.001;
  p.leg_forces = LegForces::kHeldImplicit;
  return p;
}

const GaitCommander& CommanderOf(const HexapodParts& parts) {
  return dynamic_cast<const GaitCommander&>(*parts.commander);
}

// A pattern is one row of kGaitPatterns (gait_patterns.h): every row is a
// keyword an experiment file can name (its documentation listing it), and
// the plan walks it with the row's duty factor and phases.
TEST(GaitPatterns, EveryRowIsAKeywordAndWalksWithItsDutyFactorAndPhases) {
  const std::string doc = GaitPatternDoc();
  for (const GaitPattern& row : kGaitPatterns) {
    const std::vector<std::string> keywords = GaitPatternKeywords();
    EXPECT_NE(std::find(keywords.begin(), keywords.end(), row.name), keywords.end()) << row.name;
    EXPECT_NE(doc.find(std::string(row.name) + " ("), std::string::npos) << doc;
    const config::Experiment experiment = config::Experiment::LoadText(
        std::string("model: {type: hexapod, update_period: 0.001, joints: {type: servo, gait: "
                    "{stride_length: 0.2, pattern: ") +
            row.name + "}}}\nstop: {time: 0.1}\n",
        "pattern.yaml");
    const auto& model = std::get<config::HexapodModel>(experiment.first().model);
    const ResolvedGait gait = ResolveGait(*std::get<ServoJoints>(model.joints).gait);
    EXPECT_EQ(gait.duty_factor, row.duty_factor) << row.name;
    for (std::size_t n = 0; n < kLegs; ++n) EXPECT_EQ(gait.phases[n], row.phases[n]) << row.name;
  }
  EXPECT_EQ(GaitPatternKeywords().back(), "free");
}

TEST(GaitPlan, FeetLeaveAndReachTheGroundAtRestAndFootholdsAreAStrideApart) {
  const HexapodParts parts(Walk(Tripod()));
  const GaitPlan& plan = CommanderOf(parts).plan();
  const ResolvedGait& g = plan.gait();
  ASSERT_DOUBLE_EQ(g.cycle_time, 4.0);  // 0.2 m at 0.05 m/s
  for (int leg = 0; leg < kLegs; ++leg) {
    for (int k = 1; k <= 3; ++k) {
      // Footholds along x, one stride apart (the first from the start's).
      const Vector3d step = plan.Foothold(leg, k + 1) - plan.Foothold(leg, k);
      EXPECT_NEAR(step[0], 0.2, 1e-12);
      EXPECT_NEAR(step[1], 0.0, 1e-12);
      EXPECT_NEAR(plan.Foothold(leg, k)[2], 0.0, 1e-15);
      // Lift-off and touch-down at rest: the world foot's speed ~ h, by
      // the cycloid's (1 − cos) at both ends.
      const double lift = (g.phases[static_cast<std::size_t>(leg)] + k) * g.cycle_time;
      const double land = plan.Landing(leg, k + 1);
      const double h = 1e-6;
      EXPECT_LT((plan.Foot(leg, lift + h) - plan.Foot(leg, lift)).norm() / h, 1e-4);
      EXPECT_LT((plan.Foot(leg, land) - plan.Foot(leg, land - h)).norm() / h, 1e-4);
      // Mid-transfer: the step height above the mean of its footholds.
      const double middle = 0.5 * (lift + land);
      EXPECT_NEAR(plan.Foot(leg, middle)[2], -0.08, 1e-12);
      EXPECT_TRUE(plan.Phase(leg, middle).transfer);
      EXPECT_FALSE(plan.Phase(leg, land + 1e-9).transfer);
    }
  }
}

TEST(GaitPlan, ATurningBodyFollowsItsCircle) {
  // 0.05 m/s at 0.1 rad/s: a circle of radius 0.5 m; after a quarter turn
  // the body is at (r, r) from the start, heading +90°.
  GaitParams g = Tripod();
  g.yaw_rate = 0.1;
  g.ramp_time = 0.0;
  g.start_time = 0.0;
  const HexapodParts parts(Walk(g));
  const GaitPlan& plan = CommanderOf(parts).plan();
  const double quarter = (units::kPi / 2) / 0.1;
  const Vector3d p = plan.BodyPosition(quarter);
  EXPECT_NEAR(p[0], 0.5, 1e-12);
  EXPECT_NEAR(p[1], 0.5, 1e-12);
  EXPECT_NEAR(plan.BodyYaw(quarter), units::kPi / 2, 1e-12);
}

// The order rates in closed form against central differences of the
// orders, for free legs over the ramp and two cycles: turning, on a step
// (footholds at different heights: the body's height rate), away from
// the plan's corners (lift-off, touch-down, the late reach's cap), where
// the orders are not smooth. Central differences with h = 1e-5 s: error
// h²/6·|θ⃛| ≲ 1e-10·(2π/1 s)³ ≈ 2.5e-8 rad/s, rounding ~1e-16/h; rates are
// O(1 rad/s).
TEST(GaitPlan, OrderRatesAreTheOrdersDerivative) {
  GaitParams g = Tripod(0.1, 0.3);
  g.yaw_rate = 0.05;
  HexapodParams p = Walk(g);
  p.ground = StepGroundParams{0.05, 0.3, 0.0, 0.0};  // a step up 0.3 m ahead
  const HexapodParts parts(p);
  const GaitCommander& commander = CommanderOf(parts);
  const GaitPlan& plan = commander.plan();
  const ResolvedGait& r = plan.gait();
  const double h = 1e-5;
  int checked = 0;
  for (int leg = 0; leg < kLegs; ++leg) {
    LegState free;  // a foot that lifted off at its start foothold
    free.landed = true;
    free.pin = plan.Foothold(leg, 0);
    for (double t = 0.013; t < r.start_time + r.ramp_time + 2.0 * r.cycle_time; t += 0.0517) {
      // Away from corners: the phase the same at t ± 2h.
      const LegPhase before = plan.Phase(leg, plan.Progress(t - 2 * h));
      const LegPhase after = plan.Phase(leg, plan.Progress(t + 2 * h));
      if (before.transfer != after.transfer || before.step != after.step) continue;
      if (!before.transfer && before.step > 0) {
        // A free foot in support reaches down at the descent speed up to
        // 2 step heights: a corner where it gets there.
        const double descent = 2 * r.step_height / ((1 - r.duty_factor) * r.cycle_time);
        const double reach_time = 2 * r.step_height / descent;
        const double since = plan.Progress(t) - plan.Landing(leg, before.step);
        if (std::abs(since - reach_time) < 4 * h) continue;
      }
      const Vector3d rates = commander.OrderRates(leg, t, free);
      const Vector3d difference =
          (commander.Orders(leg, t + h, free) - commander.Orders(leg, t - h, free)) / (2 * h);
      EXPECT_LT((difference - rates).cwiseAbs().maxCoeff(), 1e-7)
          << "leg " << leg << " t " << t << " transfer " << before.transfer;
      ++checked;
    }
  }
  EXPECT_GT(checked, 6 * 100);
}

// --- walks -------------------------------------------------------------------

struct Walked {
  sim::RunResult result;
  std::map<std::string, int> channel;
  std::map<std::string, double> metric;
  std::vector<std::vector<double>> legs;  // leg metrics, per leg
  std::vector<std::string> leg_columns;
  const std::vector<double>& operator[](const std::string& name) const {
    return result.columns[static_cast<std::size_t>(channel.at(name))];
  }
  double Leg(int leg, const std::string& name) const {
    for (std::size_t i = 0; i < leg_columns.size(); ++i) {
      if (leg_columns[i] == name) return legs[static_cast<std::size_t>(leg)][i];
    }
    ADD_FAILURE() << name;
    return 0.0;
  }
};

Walked Simulated(Hexapod& model, integrators::Integrator& integrator, double stop) {
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop / model.params().update_period);
  settings.sample_every = 1;
  Walked w;
  std::vector<int> all;
  for (std::size_t i = 0; i < model.Channels().size(); ++i) {
    all.push_back(static_cast<int>(i));
    w.channel[model.Channels()[i].name] = static_cast<int>(i);
  }
  w.result = sim::Simulate(model, integrator, settings, all);
  const sim::MetricsLayout& layout = Hexapod::MetricsFor(model.params());
  for (std::size_t i = 0; i < layout.run.size() && i < w.result.metrics.run.size(); ++i) {
    w.metric[layout.run[i].name] = w.result.metrics.run[i];
  }
  for (const auto& column : layout.item) w.leg_columns.push_back(column.name);
  w.legs = w.result.metrics.items;
  return w;
}

Walked RunWalk(const HexapodParams& p, double stop) {
  Hexapod model(p);
  const auto euler = model.MakeFixedStepIntegrator(1);
  return Simulated(model, *euler, stop);
}

// One 20 s tripod walk at 5 cm/s, shared by the tests that only read it.
const Walked& TripodWalk() {
  static const Walked walk = RunWalk(Walk(Tripod()), 20.0);
  return walk;
}

TEST(Walk, PinnedFeetAreWhereTheirLegsAnglesPutThemAndStayThere) {
  const Walked& w = TripodWalk();
  ASSERT_EQ(w.result.status, sim::RunStatus::kOk) << w.result.message;
  const HexapodParts parts(Walk(Tripod()));
  double worst = 0.0, moved = 0.0;
  int pinned_samples = 0;
  for (std::size_t k = 1; k < w.result.samples; ++k) {
    // The body's state from its recorded pose.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(RigidBody::kStateSize);
    x.segment<3>(RigidBody::kPosition) = Vector3d(w["body_x"][k], w["body_y"][k], w["body_z"][k]);
    RigidBody::SetAttitude(x, RotationZYX(w["yaw"][k], w["pitch"][k], w["roll"][k]));
    for (int n = 0; n < kLegs; ++n) {
      const std::string leg = "leg" + std::to_string(n + 1) + "_";
      if (w[leg + "contact"][k] < 0.5) continue;
      ++pinned_samples;
      const Vector3d theta(w[leg + "theta1"][k], w[leg + "theta2"][k], w[leg + "theta3"][k]);
      const Vector3d pin(w[leg + "foot_x"][k], w[leg + "foot_y"][k], w[leg + "foot_z"][k]);
      worst = std::max(
          worst, (FootInWorld(parts.legs[static_cast<std::size_t>(n)], theta, x) - pin).norm());
      if (w[leg + "contact"][k - 1] > 0.5) {
        const Vector3d before(w[leg + "foot_x"][k - 1], w[leg + "foot_y"][k - 1],
                              w[leg + "foot_z"][k - 1]);
        moved = std::max(moved, (pin - before).norm());
      }
    }
  }
  EXPECT_GT(pinned_samples, 20000 * 3);
  EXPECT_LT(worst, 1e-9);  // inverse then forward kinematics: rounding only
  EXPECT_EQ(moved, 0.0);   // a pinned foot does not slide
}

TEST(Walk, LiftOffsFollowThePhasesAndTheDutyFactorIsRealised) {
  const Walked& w = TripodWalk();
  const HexapodParts parts(Walk(Tripod()));
  const GaitPlan& plan = CommanderOf(parts).plan();
  const ResolvedGait& g = plan.gait();
  std::map<int, std::vector<double>> lifts;
  for (const sim::Event& e : w.result.events) {
    if (e.kind == sim::EventKind::kLiftOff) lifts[e.leg - 1].push_back(e.time);
  }
  for (int n = 0; n < kLegs; ++n) {
    const std::vector<double>& times = lifts[n];
    ASSERT_GE(times.size(), 4u) << "leg " << n + 1;
    for (std::size_t k = 0; k < times.size(); ++k) {
      // Lifted after the plan's lift-off, once the foot leaves the ground:
      // the body stands 1.4 mm lower on its servos than planned, and the
      // transfer's cycloid rises that much in 70 ms (at most 0.1 s).
      const double planned =
          (g.phases[static_cast<std::size_t>(n)] + static_cast<double>(k)) * g.cycle_time;
      EXPECT_GE(plan.Progress(times[k]) + 1e-12, planned) << "leg " << n + 1;
      EXPECT_LT(plan.Progress(times[k]), planned + 0.1) << "leg " << n + 1;
    }
    // The duty factor: the plan's, and longer by those late lift-offs and
    // the early touchdowns (the feet meet the ground before the end of
    // their transfers, for the same reason): at most a twentieth of a cycle.
    const double duty = w.Leg(n, "duty_factor");
    EXPECT_GE(duty, g.duty_factor) << "leg " << n + 1;
    EXPECT_LT(duty, g.duty_factor + 1.0 / 20.0) << "leg " << n + 1;
  }
}

TEST(Walk, ASymmetricStraightGaitHasNoYawOrSidewaysDrift) {
  // The tripod along x is mirror-symmetric about x: legs 2/6, 3/5 swap,
  // 1 and 4 stay, and each tripod maps onto itself.
  const Walked& w = TripodWalk();
  double worst_y = 0.0, worst_yaw = 0.0, worst_roll = 0.0;
  for (std::size_t k = 0; k < w.result.samples; ++k) {
    worst_y = std::max(worst_y, std::abs(w["body_y"][k]));
    worst_yaw = std::max(worst_yaw, std::abs(w["yaw"][k]));
    worst_roll = std::max(worst_roll, std::abs(w["roll"][k]));
  }
  EXPECT_LT(worst_y, 1e-9);
  EXPECT_LT(worst_yaw, 1e-9);
  EXPECT_LT(worst_roll, 1e-9);
  EXPECT_LT(std::abs(w.metric.at("lateral_drift")), 1e-9);
  EXPECT_LT(std::abs(w.metric.at("heading_drift")), 1e-9);
}

TEST(Walk, ReachesTheCommandedSpeedInTheSteadyState) {
  const Walked& w = TripodWalk();
  EXPECT_DOUBLE_EQ(w.metric.at("commanded_speed"), 0.05);
  EXPECT_LT(std::abs(w.metric.at("speed_error")), 0.02);
  // The whole walk: the plan's distance less what the ramp and the last
  // step leave, within a centimetre.
  EXPECT_NEAR(w.metric.at("walk_distance"), w.metric.at("planned_distance"), 0.01);
  EXPECT_GT(w.metric.at("min_stability_margin"), 0.3);
  EXPECT_EQ(w.metric.at("negative_margin_time"), 0.0);
}

TEST(Walk, TheElectricalEnergyIsAccountedFor) {
  // With the drivers sampled at every update, at each update
  //   V_s·I = (V_s − V_a)·I + I²R + K_b·ω_h·I   (the armature circuit)
  //   K_t·I·ω_h = τ_h·ω_h + friction·ω_h          (the motor's shaft)
  // so the electrical energy is the brushes', the copper's, the friction's,
  // the joints' work and the (K_b − K_t) remainder, to rounding.
  const Walked& w = TripodWalk();
  const double in = w.metric.at("electrical_energy");
  const double out = w.metric.at("brush_loss") + w.metric.at("copper_loss") +
                     w.metric.at("friction_loss") + w.metric.at("joint_work") +
                     w.metric.at("emf_constant_difference");
  EXPECT_GT(in, 1000.0);
  EXPECT_NEAR(out / in, 1.0, 1e-9);
  // Copper dominates at these slow joint speeds.
  EXPECT_GT(w.metric.at("copper_loss"), 0.5 * in);
}

TEST(Walk, EulerConvergesToCvodeAtFirstOrder) {
  // A short brisk walk to just past the first touchdowns, leg forces
  // continuous: Euler at 1/16, 1/64, 1/256 of the 1 ms update (62, 16,
  // 4 µs: plain explicit Euler is stable only below ~120 µs with the
  // servos' reflected damping on the roll and pitch modes) against CVODE at
  // rtol 1e-10 (1e-8 and 1e-12 agree with it to 3e-10 m), on the body's
  // height. First order: the smooth part's error and the touchdowns seen at
  // step ends both are; where a touchdown falls within its step makes the
  // error wobble about the line (±0.15 on the fitted order; measured 0.98).
  GaitParams g = Tripod(0.1, 0.2);
  g.start_time = 0.1;
  g.ramp_time = 0.2;
  HexapodParams p = Walk(g);
  p.leg_forces = LegForces::kContinuous;
  const double stop = 1.25;
  integrators::CvodeConfig tight;
  tight.rtol = 1e-10;
  tight.atol = 1e-11;
  Hexapod reference_model(p);
  integrators::CvodeIntegrator reference_integrator(tight);
  const Walked reference = Simulated(reference_model, reference_integrator, stop);
  ASSERT_EQ(reference.result.status, sim::RunStatus::kOk) << reference.result.message;
  const double order = testing::ObservedOrder(p.update_period, {16, 64, 256}, [&](int substeps) {
    Hexapod model(p);
    integrators::ExplicitEuler euler(substeps);
    const Walked r = Simulated(model, euler, stop);
    EXPECT_EQ(r.result.status, sim::RunStatus::kOk) << r.result.message;
    return testing::LargestDifference(r["body_z"], reference["body_z"]);
  });
  EXPECT_NEAR(order, 1.0, 0.15);
}

// The message of the InputError loading `text` raises, or "".
std::string LoadError(const std::string& text) {
  try {
    config::LoadExperimentText(text, "walk.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string WalkYaml(const std::string& gait, double stop_time = 10.0) {
  return "name: walk\nmodel:\n  type: hexapod\n  joints:\n    type: servo\n"
         "    control_period: 0.001\n    gait: " +
         gait + "\n  update_period: 0.001\n  leg_forces: held_implicit\nstop: {time: " +
         config::FormatNumber(stop_time) + "}\n";
}

TEST(Walk, GaitsTheLegsCannotWalkAreRefusedAtLoad) {
  // A reachable gait loads.
  EXPECT_EQ(LoadError(WalkYaml("{pattern: tripod, stride_length: 0.2}")), "");
  // A stride beyond the working volume: the stroke takes the foot out of
  // reach (or the shoulder beyond its ±60°) in the first cycle (60 s).
  const std::string far = LoadError(WalkYaml("{pattern: tripod, stride_length: 3.0}", 130.0));
  EXPECT_NE(far.find("walk.yaml:7:"), std::string::npos) << far;
  EXPECT_NE(far.find("model.joints.gait.stride_length"), std::string::npos) << far;
  EXPECT_NE(far.find("cannot be walked"), std::string::npos) << far;
  // The check looks no further than the run: in 10 s the same stride's
  // stroke is still within reach, and a walk that starts after the run
  // ends is never walked (the check does not step through the standing).
  EXPECT_EQ(LoadError(WalkYaml("{pattern: tripod, stride_length: 3.0}")), "");
  EXPECT_EQ(LoadError(WalkYaml("{pattern: tripod, stride_length: 3.0, start_time: 1000000}", 3.0)),
            "");
  // A body height out of range: the legs reach 0.32 to 1.54 m from joint 2.
  const std::string high =
      LoadError(WalkYaml("{pattern: tripod, stride_length: 0.2, body_height: 1.6}"));
  EXPECT_NE(high.find("model.joints.gait.body_height"), std::string::npos) << high;
  EXPECT_NE(high.find("out of the legs' range"), std::string::npos) << high;
  // A transfer faster than the knees turn (0.73 rad/s at knee 1).
  const std::string fast =
      LoadError(WalkYaml("{pattern: wave, forward_speed: 0.1, stride_length: 0.3}"));
  EXPECT_NE(fast.find("faster than the joints can turn"), std::string::npos) << fast;
  EXPECT_NE(fast.find("rad/s"), std::string::npos) << fast;
  // Inconsistent settings.
  EXPECT_NE(
      LoadError(WalkYaml("{pattern: tripod, stride_length: 0.2, cycle_time: 4}")).find("not both"),
      std::string::npos);
  EXPECT_NE(LoadError(WalkYaml("{pattern: free, stride_length: 0.2}")).find("duty factor"),
            std::string::npos);
  EXPECT_NE(LoadError(WalkYaml("{pattern: free, duty_factor: 0.5, stride_length: 0.2, "
                               "phases: [0, 0.5, 0]}"))
                .find("one phase per leg"),
            std::string::npos);
}

TEST(Walk, ABodyHeightAtTheKneesLimitStandsAndJustBelowItIsRefused) {
  // Standing lower bends knee 1 further: at the default stance (0, 25,
  // -115 deg) its foot is where a body height h puts it, and knee 1 reaches
  // its 120 deg limit at the h found here from the legs' kinematics alone.
  const LegGeometry leg(0.0, 0.375, 0.20, 0.52, 1.02);
  const Vector3d stance =
      ForwardKinematics(leg, Vector3d(0.0, 25.0 * units::kRadPerDeg, -115.0 * units::kRadPerDeg));
  const auto knee1_deg = [&](double h) {
    std::string why;
    const auto theta = InverseKinematics(leg, Vector3d(stance[0], stance[1], h), &why);
    EXPECT_TRUE(theta) << why;
    return (*theta)[1] / units::kRadPerDeg;
  };
  double low = 0.2, high = 0.3;  // 139.5 deg at 0.2 m, within at 0.3 m
  ASSERT_GT(knee1_deg(low), 120.0);
  ASSERT_LT(knee1_deg(high), 120.0);
  for (int i = 0; i < 60; ++i) {
    const double middle = 0.5 * (low + high);
    (knee1_deg(middle) > 120.0 ? low : high) = middle;
  }
  const auto walk = [](double h) {
    return LoadError(WalkYaml(
        "{pattern: tripod, stride_length: 0.05, body_height: " + config::FormatNumber(h) + "}"));
  };
  const std::string below = walk(low - 1e-4);
  EXPECT_NE(below.find("model.joints.gait.body_height"), std::string::npos) << below;
  EXPECT_NE(below.find("outside the knee1's limits [-90, 120] deg"), std::string::npos) << below;
  EXPECT_EQ(walk(high + 1e-4).find("out of the legs' range"), std::string::npos);
}

TEST(Walk, TerrainFailuresGiveTheirReasons) {
  // A step up of 0.6 m: the footholds on it are out of the legs' reach.
  HexapodParams up = Walk(Tripod());
  up.ground = StepGroundParams{0.6, 1.3, 0.0, 0.0};
  const Walked blocked = RunWalk(up, 30.0);
  ASSERT_EQ(blocked.result.status, sim::RunStatus::kFailed);
  EXPECT_NE(blocked.result.message.find("foot out of reach"), std::string::npos)
      << blocked.result.message;
  // A 1 m deep, 3 m wide ditch: the feet reach down for ground that is not
  // there and the body falls.
  HexapodParams ditch = Walk(Tripod());
  ditch.ground = StepGroundParams{-1.0, 1.3, 0.0, 3.0};
  const Walked fallen = RunWalk(ditch, 30.0);
  ASSERT_EQ(fallen.result.status, sim::RunStatus::kFailed);
  EXPECT_TRUE(fallen.result.message.find("support lost") != std::string::npos ||
              fallen.result.message.find("out of reach") != std::string::npos)
      << fallen.result.message;
}

TEST(Walk, EarlyAndLateTouchdownsAreRecorded) {
  // The plan made for flat ground, walked over a 4 cm step up and a 4 cm
  // step down 1.3 m ahead: feet meet the higher ground early, the lower late.
  for (const double height : {0.04, -0.04}) {
    const HexapodParams p = Walk(Tripod());
    HexapodParts flat(p);
    const StepGround step(StepGroundParams{height, 1.3, 0.0, 0.0});
    auto commander = std::make_unique<GaitCommander>(
        ResolveGait(*std::get<ServoJoints>(p.joints).gait), flat.legs, flat.default_angles,
        *flat.ground, Vector3d(0, 0, flat.TouchingBodyZ()), 0.0,
        GaitCommand{ResolveGait(*std::get<ServoJoints>(p.joints).gait), 500.0, 9.8});
    HexapodParts parts(p, MakeJointDrive(p), std::make_unique<StepGround>(step),
                       std::move(commander));
    Hexapod model(std::move(parts), 0.001);
    const auto euler = model.MakeFixedStepIntegrator(1);
    const Walked w = Simulated(model, *euler, 40.0);
    ASSERT_EQ(w.result.status, sim::RunStatus::kOk) << w.result.message;
    int early_on_step = 0, late_on_step = 0;
    for (const sim::Event& e : w.result.events) {
      if (e.kind != sim::EventKind::kTouchdownOffPlan) continue;
      const std::string foot = "leg" + std::to_string(e.leg) + "_foot_x";
      const auto k = static_cast<std::size_t>(std::llround(e.time / 0.001));
      if (w[foot][k] < 1.3) continue;  // before the edge: the servos' sag
      (e.value < 0 ? early_on_step : late_on_step)++;
    }
    if (height > 0) {
      EXPECT_GT(early_on_step, 3);
      EXPECT_EQ(late_on_step, 0);
    } else {
      EXPECT_GT(late_on_step, 3);
      EXPECT_EQ(early_on_step, 0);
    }
  }
}

}  // namespace
}  // namespace aquasim::hexapod
