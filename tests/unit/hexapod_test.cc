// The hexapod against independent truths: IK∘FK identity, the Jacobian
// against finite differences, force balance at rest, symmetry of a level
// drop, free-fall touchdown time, energy with and without damping, the
// ω × r ablation's limit cycle, clean failures, and tumbling in the air
// (a rotation at constant rate, torque-free invariants).
#include "models/hexapod/hexapod.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "convergence.h"
#include "integrators/cvode_integrator.h"
#include "integrators/explicit_euler.h"
#include "models/hexapod/leg_kinematics.h"
#include "models/hexapod/rotation.h"
#include "models/joint_actuator/brush_drop.h"
#include "sim/simulator.h"

namespace aquasim::hexapod {
namespace {

constexpr double kDeg = units::kRadPerDeg;

LegGeometry Leg(int n) { return {n * units::kPi / 3.0, 0.375, 0.20, 0.52, 1.02}; }

TEST(LegKinematics, InverseUndoesForwardOverTheReachableRange) {
  int checked = 0;
  for (int n = 0; n < 6; ++n) {
    for (double t1 = -60; t1 <= 60; t1 += 15) {
      for (double t2 = -20; t2 <= 70; t2 += 10) {
        for (double t3 = -150; t3 <= -40; t3 += 10) {
          const Eigen::Vector3d theta(t1 * kDeg, t2 * kDeg, t3 * kDeg);
          const Eigen::Vector3d foot = ForwardKinematics(Leg(n), theta);
          std::string why;
          const auto back = InverseKinematics(Leg(n), foot, &why);
          ASSERT_TRUE(back.has_value()) << why;
          ASSERT_LT((*back - theta).norm(), 1e-9) << "leg " << n << " " << theta.transpose() / kDeg;
          ASSERT_LT((ForwardKinematics(Leg(n), *back) - foot).norm(), 1e-12);
          ++checked;
        }
      }
    }
  }
  EXPECT_EQ(checked, 6 * 9 * 10 * 12);
}

TEST(LegKinematics, DefaultStanceHasTheFeet0_8002mBelowTheBody) {
  const Eigen::Vector3d theta(0, 25 * kDeg, -115 * kDeg);
  const Eigen::Vector3d foot = ForwardKinematics(Leg(0), theta);
  EXPECT_NEAR(foot[2], 1.02 - 0.52 * std::sin(25 * kDeg), 1e-15);
  EXPECT_NEAR(foot[0], 0.375 + 0.20 + 0.52 * std::cos(25 * kDeg), 1e-15);
}

TEST(LegKinematics, UnreachableFootIsReportedNotNaN) {
  std::string why;
  EXPECT_FALSE(InverseKinematics(Leg(0), Eigen::Vector3d(0.575, 0, 1.6), &why).has_value());
  EXPECT_NE(why.find("out of reach"), std::string::npos);
  EXPECT_FALSE(InverseKinematics(Leg(0), Eigen::Vector3d(0.6, 0, 0.05), &why).has_value());
}

TEST(LegKinematics, JacobianMatchesFiniteDifferences) {
  for (int n = 0; n < 6; ++n) {
    for (const Eigen::Vector3d& deg : {Eigen::Vector3d(0, 25, -115), Eigen::Vector3d(30, 10, -80),
                                       Eigen::Vector3d(-45, 60, -140)}) {
      const Eigen::Vector3d theta = deg * kDeg;
      const Eigen::Matrix3d j = Jacobian(Leg(n), theta);
      const double h = 1e-6;
      for (int c = 0; c < 3; ++c) {
        Eigen::Vector3d up = theta, down = theta;
        up[c] += h;
        down[c] -= h;
        const Eigen::Vector3d fd =
            (ForwardKinematics(Leg(n), up) - ForwardKinematics(Leg(n), down)) / (2 * h);
        // Central differences: error O(h²·|FK'''|) ≈ 1e-12, rounding ≈ 1e-10.
        EXPECT_LT((j.col(c) - fd).norm(), 1e-8) << "leg " << n << " column " << c;
      }
    }
  }
}

// The inverse with its Jacobian (the gait's orders): the same angles as the
// inverse, and the Jacobian at them from the triangle's sides equal to the
// one from the angles' sines and cosines. Entries are O(1 m); the sides
// carry a few ulps and the sines from √(1 − cos²) amplify them by 1/sin² ≤ 4
// over these angles (inner knee angle 30-140°), so 1e-12 m bounds rounding.
TEST(LegKinematics, InverseWithJacobianAgreesWithTheAnglesJacobian) {
  int checked = 0;
  const auto check = [&](int n, const Eigen::Vector3d& foot) {
    std::string why;
    const auto angles = InverseKinematics(Leg(n), foot, &why);
    const auto solution = InverseKinematicsWithJacobian(Leg(n), foot, &why);
    ASSERT_EQ(angles.has_value(), solution.has_value());
    if (!angles) return;
    EXPECT_EQ(solution->theta, *angles);  // the same computation
    EXPECT_LT((solution->jacobian - Jacobian(Leg(n), *angles)).cwiseAbs().maxCoeff(), 1e-12)
        << "leg " << n << " foot " << foot.transpose();
    ++checked;
  };
  for (int n = 0; n < 6; ++n) {
    for (double t1 = -60; t1 <= 60; t1 += 30) {
      for (double t2 = -20; t2 <= 70; t2 += 15) {
        for (double t3 = -150; t3 <= -40; t3 += 20) {
          check(n, ForwardKinematics(Leg(n), Eigen::Vector3d(t1, t2, t3) * kDeg));
        }
      }
    }
    // Feet behind joint 1 (x < 0: the listing's flipped θ1) and inside
    // joint 2 (x2 < 0: π − asin), in leg n's frame rotated to the body.
    const double a = n * units::kPi / 3.0;
    for (const Eigen::Vector2d& radial_side :
         {Eigen::Vector2d(0.2, 0.1), Eigen::Vector2d(0.45, -0.1), Eigen::Vector2d(0.5, 0.05)}) {
      const Eigen::Vector2d planar(std::cos(a) * radial_side[0] - std::sin(a) * radial_side[1],
                                   std::sin(a) * radial_side[0] + std::cos(a) * radial_side[1]);
      check(n, Eigen::Vector3d(planar[0], planar[1], 0.9));
    }
  }
  EXPECT_EQ(checked, 6 * (5 * 7 * 6 + 3));
}

struct Drop {
  sim::RunResult result;
  std::vector<double> energy;  // per update
};

Drop RunDrop(const HexapodParams& p, double stop_time) {
  Hexapod model(p);
  // `integrator: euler`: the model's fixed-step scheme (held forces: the
  // listing's semi-implicit update).
  const auto euler = model.MakeFixedStepIntegrator(1);
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop_time / p.update_period);
  settings.sample_every = 1;
  std::vector<int> all(Hexapod::ChannelsFor(HexapodParams{}).size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  Drop drop;
  drop.result = sim::Simulate(model, *euler, settings, all);
  return drop;
}

HexapodParams Params(double drop, double k, double d, double dt = 0.001) {
  HexapodParams p;
  p.joints = SpringDamperJoints{k, d, true};
  p.initial.drop_height = drop;
  p.update_period = dt;
  return p;
}

int Channel(const std::string& name) {
  const auto& c = Hexapod::ChannelsFor(HexapodParams{});
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << name;
  return 0;
}

TEST(Hexapod, AtRestTheFeetCarryTheWeightEquallyAndTheDropStaysLevel) {
  const HexapodParams p = Params(0.1, 500, 50);
  const Drop drop = RunDrop(p, 40.0);
  const auto& r = drop.result;
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  const std::size_t last = r.samples - 1;
  const double weight = p.body.mass * p.gravity;
  double total = 0.0;
  for (int n = 1; n <= 6; ++n) {
    const double up = -r.columns[Channel("leg" + std::to_string(n) + "_force_z")][last];
    total += up;
    // Every leg carries a sixth (level drop, symmetric legs).
    EXPECT_NEAR(up / (weight / 6), 1.0, 1e-9) << "leg " << n;
  }
  EXPECT_NEAR(total / weight, 1.0, 1e-9);
  // Level and centred throughout.
  for (const char* name : {"roll", "pitch", "body_x", "body_y"}) {
    for (std::size_t k = 0; k < r.samples; ++k) {
      ASSERT_LE(std::abs(r.columns[Channel(name)][k]), 1e-9) << name << " at sample " << k;
    }
  }
}

TEST(Hexapod, FirstTouchdownComesAfterAFreeFall) {
  for (const double h : {0.05, 0.2, 0.8}) {
    const HexapodParams p = Params(h, 500, 50);
    const Drop drop = RunDrop(p, 2.0);
    double touchdown = -1;
    for (const auto& e : drop.result.events) {
      if (e.kind == sim::EventKind::kTouchdown) {
        touchdown = e.time;
        break;
      }
    }
    // The semi-implicit fall runs ahead of the exact one by half a step of
    // velocity (z_n = g·h²·n(n+1)/2), and touchdown is detected at an
    // update: within one step of √(2h/g).
    const double exact = std::sqrt(2 * h / p.gravity);
    EXPECT_NEAR(touchdown, exact, p.update_period) << "drop " << h;
  }
}

// Total energy (kinetic, potential, springs) from the recorded signals.
std::vector<double> EnergyOf(const sim::RunResult& r, const HexapodParams& p) {
  const double m = p.body.mass, ixx = p.Ixx(), izz = p.Izz();
  const double k = std::get<SpringDamperJoints>(p.joints).stiffness;
  const double theta0[3] = {0, 25 * kDeg, -115 * kDeg};
  std::vector<double> energy(r.samples);
  for (std::size_t s = 0; s < r.samples; ++s) {
    const auto at = [&](const std::string& name) { return r.columns[Channel(name)][s]; };
    double e = 0.5 * m * (at("u") * at("u") + at("v") * at("v") + at("w") * at("w")) +
               0.5 * (ixx * at("p") * at("p") + ixx * at("q") * at("q") + izz * at("r") * at("r")) +
               m * p.gravity * at("height");
    for (int n = 1; n <= 6; ++n) {
      const std::string leg = "leg" + std::to_string(n);
      if (at(leg + "_contact") < 0.5) continue;
      for (int j = 1; j <= 3; ++j) {
        const double d = at(leg + "_theta" + std::to_string(j)) - theta0[j - 1];
        e += 0.5 * k * d * d;
      }
    }
    energy[s] = e;
  }
  return energy;
}

TEST(Hexapod, WithoutDampingTheEnergyErrorStaysBoundedOver100s) {
  const HexapodParams p = Params(0.0, 500, 0);
  const Drop drop = RunDrop(p, 100.0);
  ASSERT_EQ(drop.result.status, sim::RunStatus::kOk) << drop.result.message;
  const std::vector<double> e = EnergyOf(drop.result, p);
  double early = 0, late = 0;
  for (std::size_t s = 0; s < e.size(); ++s) {
    (s < e.size() / 2 ? early : late) =
        std::max(s < e.size() / 2 ? early : late, std::abs(e[s] - e[0]));
  }
  // The semi-implicit scheme's error oscillates with the motion: bounded
  // (well below the 600 J of potential energy exchanged) and not drifting.
  EXPECT_LT(early, 60.0);
  EXPECT_LT(late, 1.5 * early);
}

TEST(Hexapod, WithDampingTheEnergyNeverRisesAfterTouchdown) {
  const HexapodParams p = Params(0.1, 500, 50);
  const Drop drop = RunDrop(p, 10.0);
  ASSERT_EQ(drop.result.status, sim::RunStatus::kOk);
  const std::vector<double> e = EnergyOf(drop.result, p);
  const std::size_t touchdown =
      static_cast<std::size_t>(std::sqrt(2 * 0.1 / p.gravity) / p.update_period) + 2;
  double worst_rise = 0.0;
  for (std::size_t s = touchdown + 1; s < e.size(); ++s)
    worst_rise = std::max(worst_rise, e[s] - e[s - 1]);
  // The scheme's own per-step energy error at h = 1 ms is of order
  // h·(force·velocity): under 0.5 J here; dissipation is about 100 J/s.
  EXPECT_LT(worst_rise, 0.5);
  EXPECT_LT(e.back(), e[touchdown] - 100.0);
}

TEST(Hexapod, TiltedDropsRollDecaysButNotWithoutTheOmegaCrossRTerm) {
  HexapodParams p = Params(0.05, 500, 50);
  p.initial.roll_deg = 5;
  const Drop with = RunDrop(p, 20.0);
  std::get<SpringDamperJoints>(p.joints).omega_cross_r = false;
  const Drop without = RunDrop(p, 20.0);
  ASSERT_EQ(with.result.status, sim::RunStatus::kOk);
  ASSERT_EQ(without.result.status, sim::RunStatus::kOk);
  const double decay_with = with.result.metrics.run[8];
  const double decay_without = without.result.metrics.run[8];
  EXPECT_LT(decay_with, 0.1);     // rocking dies out
  EXPECT_GT(decay_without, 0.5);  // the thesis's limit cycle (Chapter VII.A)
}

TEST(Hexapod, CvodeAgreesWithEulerOnATiltedDrop) {
  HexapodParams p = Params(0.05, 500, 50, 0.01);
  p.initial.roll_deg = 9;
  Hexapod model(p);
  integrators::CvodeConfig c;
  c.rtol = 1e-8;
  c.atol = 1e-10;
  integrators::CvodeIntegrator cvode(c);
  sim::SimulationSettings settings;
  settings.ticks = 1000;  // 10 s
  settings.sample_every = 100;
  const sim::RunResult r =
      sim::Simulate(model, cvode, settings, {Channel("height"), Channel("roll")});
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  // Euler's semi-implicit update at the same 10 ms: the same stance.
  const Drop euler = RunDrop(p, 10.0);
  EXPECT_NEAR(r.columns[0].back(), euler.result.columns[Channel("height")].back(), 5e-3);
  EXPECT_NEAR(r.columns[1].back(), euler.result.columns[Channel("roll")].back(), 0.05);
  EXPECT_GT(r.stats.steps, settings.ticks);
}

TEST(Hexapod, ProjectionRestoresARotation) {
  const Hexapod model(Params(0.0, 500, 50));
  Eigen::VectorXd x = model.InitialState();
  // A drifted attitude: a rotation plus a small non-orthogonal error.
  const Eigen::Matrix3d r = RotationZYX(0.3, -0.2, 0.5);
  for (int i = 0; i < 9; ++i) x[3 + i] = r(i / 3, i % 3) + 1e-6 * std::sin(i + 1.0);
  model.Project(x);
  Eigen::Matrix3d projected;
  for (int i = 0; i < 9; ++i) projected(i / 3, i % 3) = x[3 + i];
  EXPECT_LT((projected.transpose() * projected - Eigen::Matrix3d::Identity()).norm(), 1e-15);
  EXPECT_NEAR(projected.determinant(), 1.0, 1e-15);
  EXPECT_LT((projected - r).norm(), 1e-5);
}

TEST(Hexapod, ImpossibleDropsFailCleanly) {
  // A spring too weak to stand: the legs fold until the body is on the ground.
  const Drop weak = RunDrop(Params(0.0, 20, 50), 20.0);
  EXPECT_EQ(weak.result.status, sim::RunStatus::kFailed);
  EXPECT_NE(weak.result.message.find("below the ground"), std::string::npos) << weak.result.message;
  EXPECT_LT(weak.result.end_time, 20.0);
  // Dropped on its side: the body ends up below the ground.
  HexapodParams side = Params(0.0, 500, 50);
  side.initial.roll_deg = 80;
  const Drop tipped = RunDrop(side, 20.0);
  EXPECT_EQ(tipped.result.status, sim::RunStatus::kFailed);
  EXPECT_NE(tipped.result.message.find("below the ground"), std::string::npos)
      << tipped.result.message;
  for (const auto& column : tipped.result.columns) {
    for (const double value : column) ASSERT_TRUE(std::isfinite(value));
  }
}

// Continuous leg forces (leg_forces: continuous): touchdown and release are
// CVODE root functions, the forces follow the state inside every step.
namespace continuous {

sim::RunResult RunContinuous(HexapodParams p, integrators::Integrator& integrator, double stop) {
  p.leg_forces = LegForces::kContinuous;
  Hexapod model(p);
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop / p.update_period);
  settings.sample_every = 1;
  std::vector<int> all(Hexapod::ChannelsFor(HexapodParams{}).size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return sim::Simulate(model, integrator, settings, all);
}

integrators::CvodeConfig Tolerance(double rtol) {
  integrators::CvodeConfig c;
  c.rtol = rtol;
  c.atol = rtol * 0.1;
  return c;
}

TEST(HexapodContinuousForces, TouchdownIsLocatedAtTheFreeFallTime) {
  for (const double h : {0.05, 0.2, 0.8}) {
    integrators::CvodeIntegrator cvode(Tolerance(1e-10));
    const sim::RunResult r = RunContinuous(Params(h, 500, 50, 0.01), cvode, 1.0);
    ASSERT_NE(r.status, sim::RunStatus::kFailed) << r.message;
    ASSERT_FALSE(r.events.empty());
    // Free fall from rest over h: every foot lands at sqrt(2h/g), located
    // to the root finder's precision (not to the 10 ms update grid).
    const double expected = std::sqrt(2.0 * h / 9.80);
    int touchdowns = 0;
    for (const sim::Event& e : r.events) {
      if (e.kind != sim::EventKind::kTouchdown) continue;
      ++touchdowns;
      EXPECT_NEAR(e.time, expected, 1e-8) << "h " << h << " leg " << e.leg;
    }
    EXPECT_EQ(touchdowns, 6) << "h " << h;
  }
}

TEST(HexapodContinuousForces, LevelDropStaysLevelAndStandsOnEqualLegs) {
  integrators::CvodeIntegrator cvode(Tolerance(1e-8));
  const HexapodParams p = Params(0.1, 500, 50, 0.01);
  const sim::RunResult r = RunContinuous(p, cvode, 20.0);
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  const std::size_t last = r.samples - 1;
  const double weight = p.body.mass * p.gravity;
  for (int n = 1; n <= 6; ++n) {
    // At rest each leg carries a sixth; to the tolerance of the solver's
    // residual motion after 20 s (measured ~1e-9).
    EXPECT_NEAR(-r.columns[Channel("leg" + std::to_string(n) + "_force_z")][last] / (weight / 6),
                1.0, 1e-6)
        << "leg " << n;
  }
  // Symmetric to the solver's absolute tolerance (atol 1e-9 rad, m): its
  // difference-quotient Jacobian perturbs one component at a time, which
  // breaks the exact symmetry Euler keeps; allowed: 10 atol of global error.
  for (const char* name : {"roll", "pitch", "body_x", "body_y"}) {
    for (std::size_t k = 0; k < r.samples; ++k) {
      ASSERT_LE(std::abs(r.columns[Channel(name)][k]), 1e-8) << name << " at sample " << k;
    }
  }
}

TEST(HexapodContinuousForces, EulerConvergesToCvodeAtFirstOrder) {
  HexapodParams p = Params(0.1, 500, 50, 0.1);
  p.initial.roll_deg = 5.0;
  integrators::CvodeIntegrator reference_integrator(Tolerance(1e-11));
  const sim::RunResult reference = RunContinuous(p, reference_integrator, 3.0);
  ASSERT_EQ(reference.status, sim::RunStatus::kOk) << reference.message;
  const int height = Channel("height");
  // dt 1 ms ... 0.125 ms
  const double order =
      testing::ObservedOrder(p.update_period, {100, 200, 400, 800}, [&](int substeps) {
        integrators::ExplicitEuler euler(substeps);
        const sim::RunResult r = RunContinuous(p, euler, 3.0);
        EXPECT_EQ(r.status, sim::RunStatus::kOk) << r.message;
        return testing::LargestDifference(r.columns[height], reference.columns[height]);
      });
  EXPECT_NEAR(order, 1.0, 0.1);
}

// Tumbling in the air (issue 5 item 4): the attitude is a rotation matrix,
// so orientations where roll-pitch-yaw angles are singular (pitch ±90°)
// are nothing special. Dropped from 30 m the feet stay in the air for the
// 2 s of these tests: the body is a torque-free rigid body in free fall.
HexapodParams Tumbling(double p_rate, double q_rate, double r_rate) {
  HexapodParams p = Params(30.0, 500, 50, 0.01);
  p.initial.roll_rate = p_rate;
  p.initial.pitch_rate = q_rate;
  p.initial.yaw_rate = r_rate;
  return p;
}

Eigen::Vector3d Column3(const sim::RunResult& r, const std::string& prefix, std::size_t k) {
  return {r.columns[Channel(prefix + "x")][k], r.columns[Channel(prefix + "y")][k],
          r.columns[Channel(prefix + "z")][k]};
}

TEST(HexapodTumbling, SpinAboutAPrincipalAxisIsARotationAtConstantRate) {
  // q = 2 rad/s about body y: R(t) = Ry(2t), through pitch 90° at 0.785 s
  // and upside down at 1.571 s; the centre falls as in vacuum. Checked on
  // the feet (free legs at their default angles, so fixed in the body):
  // foot(t) = centre(t) + R(t)·(foot(0) − centre(0)), no angles involved.
  const HexapodParams p = Tumbling(0.0, 2.0, 0.0);
  integrators::CvodeIntegrator cvode(Tolerance(1e-10));
  const sim::RunResult cv = RunContinuous(p, cvode, 2.0);
  const Drop euler = RunDrop(p, 2.0);  // the listing's scheme, 10 ms
  for (const sim::RunResult* r : {&cv, &euler.result}) {
    ASSERT_EQ(r->status, sim::RunStatus::kOk) << r->message;
    ASSERT_TRUE(r->events.empty());  // no touchdown
    double attitude_error = 0.0;
    for (int n = 1; n <= 6; ++n) {
      const std::string foot = "leg" + std::to_string(n) + "_foot_";
      const Eigen::Vector3d arm = Column3(*r, foot, 0) - Column3(*r, "body_", 0);
      for (std::size_t k = 0; k < r->samples; ++k) {
        const double t = 0.01 * static_cast<double>(k);
        const Eigen::Vector3d expected =
            Column3(*r, "body_", k) + RotationZYX(0.0, 2.0 * t, 0.0) * arm;
        attitude_error = std::max(attitude_error, (Column3(*r, foot, k) - expected).norm());
      }
    }
    // CVODE over 2 s (4 rad) at rtol 1e-10: measured 3.4e-9 m on arms of
    // 1.5 m; Euler's update composes exact Ry increments at a constant rate
    // (measured 4e-15 m).
    EXPECT_LT(attitude_error, 1e-8);
    for (std::size_t k = 0; k < r->samples; ++k)
      ASSERT_NEAR(r->columns[Channel("q")][k], 2.0, 1e-12);
  }
  // The centre falls as in vacuum, z − z0 = g t²/2 (down): CVODE to its
  // tolerance (measured 5e-8 m); the listing's scheme at first order in its
  // step (it steps the position with the attitude at the step's start while
  // the body frame turns): measured 0.36, 0.18, 0.090 m at 10, 5, 2.5 ms.
  const auto fall_error = [&](const sim::RunResult& r) {
    return r.columns[Channel("body_z")][r.samples - 1] - r.columns[Channel("body_z")][0] -
           0.5 * p.gravity * 4.0;
  };
  EXPECT_LT(std::abs(fall_error(cv)), 1e-7);
  std::vector<double> errors;
  for (const double dt : {0.01, 0.005, 0.0025}) {
    HexapodParams finer = p;
    finer.update_period = dt;
    errors.push_back(std::abs(fall_error(RunDrop(finer, 2.0).result)));
  }
  EXPECT_NEAR(errors[1] / errors[0], 0.5, 0.05);
  EXPECT_NEAR(errors[2] / errors[1], 0.5, 0.05);
}

TEST(HexapodTumbling, TorqueFreeTumbleKeepsEnergyAndAngularMomentum) {
  // A general spin of the symmetric body (I_xx = I_yy ≠ I_zz): the body
  // rates precess, ω_x + iω_y = (ω_x0 + iω_y0)·exp(iΩt) with
  // Ω = (I_zz − I_xx)/I_xx·ω_z, ω_z constant; the world angular momentum
  // R·I·ω and the rotational energy stay constant, and R stays a rotation.
  // Read from the state itself (the attitude matrix), every 10 ms.
  const double p0 = 0.2, q0 = 3.0, r0 = 0.3;
  HexapodParams p = Tumbling(p0, q0, r0);
  p.leg_forces = LegForces::kContinuous;
  Hexapod model(p);
  integrators::CvodeIntegrator cvode(Tolerance(1e-10));
  Eigen::VectorXd x = model.InitialState();
  const Eigen::Vector3d inertia(p.Ixx(), p.Ixx(), p.Izz());
  const auto attitude = [&] {
    Eigen::Matrix3d r;
    for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = x[3 + i];
    return r;
  };
  const Eigen::Vector3d momentum0 = attitude() * inertia.cwiseProduct(x.segment<3>(15));
  const double energy0 = 0.5 * inertia.dot(x.segment<3>(15).cwiseAbs2());
  const double precession = (p.Izz() - p.Ixx()) / p.Ixx() * r0;
  double largest_pitch = 0.0, momentum_error = 0.0, energy_error = 0.0, rate_error = 0.0,
         orthogonality = 0.0;
  integrators::IntegratorStats stats;
  for (int k = 1; k <= 200; ++k) {
    const double t = 0.01 * k;
    cvode.Advance(model, t - 0.01, t, x, stats, false);
    model.Project(x);
    const Eigen::Matrix3d r = attitude();
    const Eigen::Vector3d w = x.segment<3>(15);
    momentum_error = std::max(momentum_error,
                              (r * inertia.cwiseProduct(w) - momentum0).norm() / momentum0.norm());
    energy_error =
        std::max(energy_error, std::abs(0.5 * inertia.dot(w.cwiseAbs2()) - energy0) / energy0);
    const double c = std::cos(precession * t), s = std::sin(precession * t);
    rate_error =
        std::max(rate_error, (w - Eigen::Vector3d(p0 * c - q0 * s, p0 * s + q0 * c, r0)).norm());
    orthogonality =
        std::max(orthogonality, (r.transpose() * r - Eigen::Matrix3d::Identity()).norm());
    largest_pitch = std::max(largest_pitch, std::abs(std::asin(-r(2, 0))));
  }
  EXPECT_EQ(stats.root_events, 0u);  // no touchdown
  // Measured over the 2 s at rtol 1e-10: momentum 9e-11 relative, energy
  // 7e-14, rates 1e-13 rad/s (their precession is slow, 0.012 rad/s), the
  // attitude's drift from a rotation 5e-9 (projected past 1e-7). Allowed:
  // 100 × rtol for the invariants, the projection threshold for the drift.
  EXPECT_LT(momentum_error, 1e-8);
  EXPECT_LT(energy_error, 1e-8);
  EXPECT_LT(rate_error, 1e-8);
  EXPECT_LT(orthogonality, 1e-7);
  // It comes within 3.2° of pitch 90° (asserted: 5°), where roll-pitch-yaw
  // rates would be 1/cos(86.8°) = 18 times the body rates (the
  // principal-axis test above goes through 90°).
  EXPECT_GT(largest_pitch, 85.0 * kDeg);
}

TEST(HexapodContinuousForces, AgreesWithTheHeldListingSchemeAtASmallUpdateStep) {
  // The held scheme converges to the continuous model as its update step
  // shrinks: at 1 ms the height agrees within 1 mm (first order in the step:
  // measured ~0.5 mm; the sag to 0.1 mm).
  HexapodParams p = Params(0.2, 500, 50, 0.01);
  p.initial.roll_deg = 5.0;
  integrators::CvodeIntegrator cvode(Tolerance(1e-8));
  const sim::RunResult a = RunContinuous(p, cvode, 5.0);
  p.update_period = 0.001;
  const Drop held = RunDrop(p, 5.0);
  ASSERT_EQ(a.status, sim::RunStatus::kOk) << a.message;
  ASSERT_EQ(held.result.status, sim::RunStatus::kOk) << held.result.message;
  const int height = Channel("height");
  for (std::size_t k = 0; k < a.samples; ++k) {
    EXPECT_NEAR(a.columns[height][k], held.result.columns[height][10 * k], 1e-3) << "sample " << k;
  }
}

}  // namespace continuous

// The servo-driven hexapod (docs/model.md "Servos", issue 8).
namespace servo {

HexapodParams ServoParams(double drop, double dt = 1e-4) {
  HexapodParams p;
  p.joints = ServoJoints{};
  p.initial.drop_height = drop;
  p.update_period = dt;
  return p;
}

sim::RunResult RunServo(const HexapodParams& p, integrators::Integrator& integrator, double stop) {
  Hexapod model(p);
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop / p.update_period);
  settings.sample_every = 10;
  std::vector<int> all(model.Channels().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return sim::Simulate(model, integrator, settings, all);
}

// The same with `integrator: euler` (the model's own fixed-step scheme).
sim::RunResult RunServo(const HexapodParams& p, double stop) {
  Hexapod model(p);
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop / p.update_period);
  settings.sample_every = 10;
  std::vector<int> all(model.Channels().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  const auto euler = model.MakeFixedStepIntegrator(1);
  return sim::Simulate(model, *euler, settings, all);
}

int ServoChannel(const std::string& name) {
  HexapodParams servo;
  servo.joints = ServoJoints{};
  const auto& c = Hexapod::ChannelsFor(servo);
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].name == name) return static_cast<int>(i);
  }
  ADD_FAILURE() << name;
  return 0;
}

// V_s whose brush-dropped armature voltage is `applied` (bisection on the
// increasing eq 4.27).
double SourceFor(double applied, const ServoMotorParams& m) {
  joint_actuator::MotorParams brush;
  brush.brush_drop_max = m.brush_drop_max;
  brush.brush_drop_half_voltage = m.brush_drop_half_voltage;
  double lo = -200.0, hi = 200.0;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (joint_actuator::AppliedVoltage(brush, mid) > applied ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(ServoHexapod, StandingEquilibriumMatchesTheServoSteadyState) {
  const HexapodParams p = ServoParams(0.0);
  const sim::RunResult r = RunServo(p, 3.0);
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  const std::size_t last = r.samples - 1;
  const ServoJoints servo;
  double up = 0.0;
  for (int n = 1; n <= 6; ++n) {
    const std::string leg = "leg" + std::to_string(n);
    up -= r.columns[ServoChannel(leg + "_force_z")][last];
    for (int j = 0; j < 3; ++j) {
      const std::string k = std::to_string(j + 1);
      const ServoJointParams& joint = servo.Joint(j);
      // At rest (no rate: no back-EMF, friction or F/V signal) the motor's
      // developed torque carries the joint's static torque: I_a = τ/(b K_t),
      // V_a = R I_a, V_s from the brush drop, and the driver's sum
      // V_s = G_e V_da + G_i I_a gives the D/A volts, hence the count.
      const double torque = r.columns[ServoChannel(leg + "_torque" + k)][last];
      const double current = torque / (joint.bevel_ratio * joint.motor.torque_constant);
      const double source = SourceFor(joint.motor.armature_resistance * current, joint.motor);
      const double da = (source - joint.current_gain * current) / joint.error_gain;
      const double count = da * servo.counter_limit / servo.da_full_scale;
      const double simulated = r.columns[ServoChannel(leg + "_count" + k)][last];
      // The residual creep after 3 s leaves a rate of ~1e-7 rad/s; the
      // count is a few pulses: agreement to 1e-3 pulses.
      EXPECT_NEAR(simulated, count, 1e-3) << leg << " joint " << k;
      EXPECT_NEAR(r.columns[ServoChannel(leg + "_current" + k)][last], current, 1e-4);
    }
  }
  EXPECT_NEAR(up / (p.body.mass * p.gravity), 1.0, 1e-6);
}

TEST(ServoHexapod, LevelDropKeepsAllLegsEqual) {
  const HexapodParams p = ServoParams(0.2);
  const sim::RunResult r = RunServo(p, 1.0);
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  for (std::size_t k = 0; k < r.samples; ++k) {
    for (const char* what : {"_force_z", "_count2", "_count3", "_current2", "_voltage3"}) {
      const double first = r.columns[ServoChannel(std::string("leg1") + what)][k];
      for (int n = 2; n <= 6; ++n) {
        // Equal to rounding amplified by the drives' stiffness (the legs'
        // sin/cos of multiples of 60 deg differ in the last bit):
        // 1e-6 of the value plus 1e-6 absolute.
        const double other = r.columns[ServoChannel("leg" + std::to_string(n) + what)][k];
        ASSERT_NEAR(other, first, 1e-6 * std::abs(first) + 1e-6)
            << what << " leg " << n << " sample " << k;
      }
    }
  }
}

TEST(ServoHexapod, EulerConvergesToCvodeAtFirstOrder) {
  HexapodParams p = ServoParams(0.01);
  p.initial.roll_deg = 2.0;  // legs touch down one after another
  p.leg_forces = LegForces::kContinuous;
  integrators::CvodeConfig tight;
  tight.rtol = 1e-10;
  tight.atol = 1e-11;
  integrators::CvodeIntegrator reference_integrator(tight);
  const sim::RunResult reference = RunServo(p, reference_integrator, 0.1);
  ASSERT_EQ(reference.status, sim::RunStatus::kOk) << reference.message;
  const int height = ServoChannel("height");
  // dt 12.5 ... 1.6 µs
  const double order = testing::ObservedOrder(p.update_period, {8, 16, 32, 64}, [&](int substeps) {
    integrators::ExplicitEuler euler(substeps);
    const sim::RunResult r = RunServo(p, euler, 0.1);
    EXPECT_EQ(r.status, sim::RunStatus::kOk) << r.message;
    return testing::LargestDifference(r.columns[height], reference.columns[height]);
  });
  EXPECT_NEAR(order, 1.0, 0.1);
}

TEST(ServoHexapod, CounterOverflowIsAnEventOrByOptionAFailure) {
  // Ordering joint 2 to lift the body faster than its motors can (85 deg
  // in 0.5 s, 3 rad/s; the no-load speed is 25 RPM / 3 = 0.87 rad/s) while
  // standing: the error passes 6144 pulses (0.80 rad at 7 639 pulses/rad).
  // (An inertialess servo cannot be overflowed by a drop: back-EMF braking
  // stops the body within ~1 cm even from 2 m, measured.)
  HexapodParams p = ServoParams(0.0);
  ServoJoints servo;
  servo.trajectory.times = {0.1, 0.6};
  servo.trajectory.theta1_deg = {0, 0};
  servo.trajectory.theta2_deg = {25, -60};
  servo.trajectory.theta3_deg = {-115, -115};
  p.joints = servo;
  const sim::RunResult r = RunServo(p, 0.6);
  int overflows = 0;
  for (const sim::Event& e : r.events) {
    if (e.kind != sim::EventKind::kCounterOverflow) continue;
    ++overflows;
    EXPECT_EQ(e.joint, 2) << "joint 2 overflows";
    EXPECT_GT(std::abs(e.value), 6144.0);
  }
  EXPECT_GE(overflows, 1);
  servo.overflow_fails = true;
  p.joints = servo;
  const sim::RunResult failed = RunServo(p, 0.6);
  EXPECT_EQ(failed.status, sim::RunStatus::kFailed);
  EXPECT_NE(failed.message.find("pulse counter overflow"), std::string::npos) << failed.message;
}

TEST(ServoHexapod, AViolentDropOverflowsACounterOfSmallRange) {
  // From 2 m the knees deflect up to 0.017 rad at impact (132 pulses at
  // joint 2): within the real ±6144, beyond a ±100-pulse counter, whose
  // overflows are reported at the impact, one per leg.
  HexapodParams p = ServoParams(2.0);
  ServoJoints servo;
  servo.control_period = 1e-4;
  servo.counter_limit = 100.0;
  p.joints = servo;
  const sim::RunResult r = RunServo(p, 1.0);
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  const double impact = std::sqrt(2.0 * 2.0 / 9.80);
  std::vector<int> legs;
  for (const sim::Event& e : r.events) {
    if (e.kind != sim::EventKind::kCounterOverflow) continue;
    legs.push_back(e.leg);
    EXPECT_NEAR(e.time, impact, 0.02) << "at the impact";
    EXPECT_GT(std::abs(e.value), 100.0);
  }
  std::sort(legs.begin(), legs.end());
  legs.erase(std::unique(legs.begin(), legs.end()), legs.end());
  EXPECT_EQ(legs, (std::vector<int>{1, 2, 3, 4, 5, 6}));
  // The real counter range does not overflow in the same drop.
  p.joints = ServoJoints{};
  std::get<ServoJoints>(p.joints).control_period = 1e-4;
  const sim::RunResult real = RunServo(p, 1.0);
  for (const sim::Event& e : real.events) EXPECT_NE(e.kind, sim::EventKind::kCounterOverflow);
}

TEST(ServoHexapod, ALiftedLegComesDownAndStays) {
  // Leg 1 lifts its foot (joint 2 to 40 deg), holds, and lowers it again:
  // one release, one touchdown, then six feet on the ground; the free leg
  // sits at its orders (tracking error zero while it is lifted).
  HexapodParams p = ServoParams(0.0);
  ServoJoints servo;
  servo.control_period = 1e-4;
  servo.trajectory.times = {0.5, 1.5, 2.5, 3.5};
  servo.trajectory.theta1_deg = {0, 0, 0, 0};
  servo.trajectory.theta2_deg = {25, 40, 40, 25};
  servo.trajectory.theta3_deg = {-115, -115, -115, -115};
  servo.trajectory.legs = {1};
  p.joints = servo;
  const sim::RunResult r = RunServo(p, 5.0);
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  int releases = 0, touchdowns = 0;
  for (const sim::Event& e : r.events) {
    if (e.leg != 1 || e.time < 0.1) continue;
    releases += e.kind == sim::EventKind::kRelease;
    touchdowns += e.kind == sim::EventKind::kTouchdown;
  }
  EXPECT_EQ(releases, 1);
  EXPECT_EQ(touchdowns, 1);
  const std::size_t last = r.samples - 1;
  for (int n = 1; n <= 6; ++n) {
    EXPECT_EQ(r.columns[ServoChannel("leg" + std::to_string(n) + "_contact")][last], 1.0);
  }
  // At 2 s the leg is up: actual = ordered.
  const std::size_t up = 2000;  // samples every 10 updates of 0.1 ms: 2 s
  EXPECT_DOUBLE_EQ(r.columns[ServoChannel("leg1_theta2")][up],
                   r.columns[ServoChannel("leg1_ordered2")][up]);
  EXPECT_NEAR(r.columns[ServoChannel("leg1_ordered2")][up], 40.0 * units::kRadPerDeg, 1e-12);
}

}  // namespace servo
}  // namespace
}  // namespace aquasim::hexapod
