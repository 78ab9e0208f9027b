// The hexapod against independent truths: IK∘FK identity, the Jacobian
// against finite differences, force balance at rest, symmetry of a level
// drop, free-fall touchdown time, energy with and without damping, the
// ω × r ablation's limit cycle, and clean failures.
#include "models/hexapod/hexapod.h"

#include <gtest/gtest.h>

#include <cmath>

#include "integrators/cvode_integrator.h"
#include "integrators/explicit_euler.h"
#include "models/hexapod/leg_kinematics.h"
#include "models/hexapod/rotation.h"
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

struct Drop {
  sim::RunResult result;
  std::vector<double> energy;  // per update
};

Drop RunDrop(const HexapodParams& p, double stop_time) {
  Hexapod model(p);
  integrators::ExplicitEuler euler(1);
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop_time / p.update_period);
  settings.sample_every = 1;
  std::vector<int> all(Hexapod::OutputChannels().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  Drop drop;
  drop.result = sim::Simulate(model, euler, settings, all);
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
  const auto& c = Hexapod::OutputChannels();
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
      if (e.kind == "touchdown") {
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
  std::vector<int> all(Hexapod::OutputChannels().size());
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
      if (e.kind != "touchdown") continue;
      ++touchdowns;
      EXPECT_NEAR(e.time, expected, 1e-8) << "h " << h << " leg " << e.index;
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
  std::vector<double> log_h, log_error;
  for (const int substeps : {100, 200, 400, 800}) {  // dt 1 ms ... 0.125 ms
    integrators::ExplicitEuler euler(substeps);
    const sim::RunResult r = RunContinuous(p, euler, 3.0);
    ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
    double worst = 0.0;
    for (std::size_t k = 0; k < r.samples; ++k) {
      worst = std::max(worst, std::abs(r.columns[height][k] - reference.columns[height][k]));
    }
    log_h.push_back(std::log(p.update_period / substeps));
    log_error.push_back(std::log(worst));
  }
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 0; i < 4; ++i) {
    sx += log_h[i];
    sy += log_error[i];
    sxx += log_h[i] * log_h[i];
    sxy += log_h[i] * log_error[i];
  }
  EXPECT_NEAR((4 * sxy - sx * sy) / (4 * sxx - sx * sx), 1.0, 0.1);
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
}  // namespace
}  // namespace aquasim::hexapod
