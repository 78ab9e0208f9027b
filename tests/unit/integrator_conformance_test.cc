// One conformance suite for every integrator (Drake's generic integrator
// test): exponential decay and a harmonic oscillator against their closed
// forms, each integrator to the accuracy its order or tolerance promises,
// over many control intervals; and for integrators with root finding, a
// free fall whose ground contact must be located to 1e-9 s. CVODE runs both
// ways: restarting at every control tick (systems held over intervals) and
// stepping through the ticks with dense output (continuous systems), with
// Newton or fixed-point iteration; a held system restarts the solver only at
// the ticks where its held inputs change.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "integrators/cvode_integrator.h"
#include "integrators/explicit_euler.h"

namespace aquasim::integrators {
namespace {

// Whether the test systems declare themselves continuous through ticks.
struct Continuity {
  bool continuous = false;
};

class Decay final : public ContinuousSystem, public Continuity {
 public:
  bool HeldOverIntervals() const override { return !continuous; }
  int StateSize() const override { return 1; }
  Evaluation Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    xdot[0] = -2.0 * x[0];
    return {};
  }
};

class Oscillator final : public ContinuousSystem, public Continuity {
 public:
  bool HeldOverIntervals() const override { return !continuous; }
  int StateSize() const override { return 2; }
  Evaluation Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    xdot[0] = x[1];
    xdot[1] = -4.0 * x[0];  // ω = 2 rad/s
    return {};
  }
};

// A ball falling from h: z up, v; the ground z = 0 is a guard.
class FallingBall final : public ContinuousSystem, public Continuity {
 public:
  bool HeldOverIntervals() const override { return !continuous; }
  int StateSize() const override { return 2; }
  Evaluation Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    xdot[0] = landed ? 0.0 : x[1];
    xdot[1] = landed ? 0.0 : -9.8;
    return {};
  }
  FallingBall() {
    guards_.Add(
        "ground", Crossing::kEither,
        [this](double, const Eigen::VectorXd& x) { return landed ? 1.0 : x[0]; },
        [this](double t, Eigen::VectorXd& x) {
          contact_time = t;
          landed = true;  // a perfectly plastic ground: it lands and stays
          x[0] = 0.0;
          x[1] = 0.0;
          return true;
        });
  }
  const std::vector<Guard*>& Guards() override { return guards_.views(); }
  GuardSet guards_;
  double contact_time = -1.0;
  bool landed = false;
};

struct EulerFine {
  static std::unique_ptr<Integrator> Make() { return std::make_unique<ExplicitEuler>(1000); }
  static constexpr double kTolerance = 2e-3;  // first order, h = 1e-5 s over 1 s
  static constexpr bool kLocatesRoots = false;
  static constexpr bool kContinuous = false;
  static constexpr double kStep = 0.01 / 1000;  // [s]
};
struct CvodeBdf {
  static std::unique_ptr<Integrator> Make() {
    CvodeConfig c;
    c.rtol = 1e-10;
    c.atol = 1e-12;
    return std::make_unique<CvodeIntegrator>(c);
  }
  static constexpr double kTolerance = 1e-7;  // rtol 1e-10, error growth over 100 intervals
  static constexpr bool kLocatesRoots = true;
  static constexpr bool kContinuous = false;
};
struct CvodeAdams {
  static std::unique_ptr<Integrator> Make() {
    CvodeConfig c;
    c.method = CvodeConfig::Method::kAdams;
    c.rtol = 1e-10;
    c.atol = 1e-12;
    return std::make_unique<CvodeIntegrator>(c);
  }
  static constexpr double kTolerance = 1e-7;
  static constexpr bool kLocatesRoots = true;
  static constexpr bool kContinuous = false;
};

// The same solvers stepping through the ticks (continuous systems).
struct CvodeBdfThroughTicks : CvodeBdf {
  static constexpr bool kContinuous = true;
};
struct CvodeAdamsFixedPointThroughTicks : CvodeAdams {
  static std::unique_ptr<Integrator> Make() {
    CvodeConfig c;
    c.method = CvodeConfig::Method::kAdams;
    c.nonlinear_solver = CvodeConfig::NonlinearSolver::kFixedPoint;
    c.rtol = 1e-10;
    c.atol = 1e-12;
    return std::make_unique<CvodeIntegrator>(c);
  }
  static constexpr bool kContinuous = true;
};

template <class T>
class IntegratorConformance : public ::testing::Test {};
using Integrators = ::testing::Types<EulerFine, CvodeBdf, CvodeAdams, CvodeBdfThroughTicks,
                                     CvodeAdamsFixedPointThroughTicks>;
TYPED_TEST_SUITE(IntegratorConformance, Integrators);

// Integrates over 100 control intervals of 10 ms.
template <class T>
Eigen::VectorXd Integrate(ContinuousSystem& system, Eigen::VectorXd x, IntegratorStats& stats) {
  auto integrator = T::Make();
  // A held system's inputs change at every tick (the safe default); a
  // continuous one's right-hand side does not change at ticks.
  const bool rhs_changed = system.HeldOverIntervals();
  for (int k = 0; k < 100; ++k) {
    integrator->Advance(system, 0.01 * k, 0.01 * (k + 1), x, stats, rhs_changed);
  }
  return x;
}

TYPED_TEST(IntegratorConformance, ExponentialDecay) {
  Decay decay;
  decay.continuous = TypeParam::kContinuous;
  IntegratorStats stats;
  const Eigen::VectorXd x = Integrate<TypeParam>(decay, Eigen::VectorXd::Ones(1), stats);
  EXPECT_NEAR(x[0] / std::exp(-2.0), 1.0, TypeParam::kTolerance);
  EXPECT_GT(stats.steps, 0u);
  EXPECT_GE(stats.rhs_evaluations, stats.steps);
}

TYPED_TEST(IntegratorConformance, HarmonicOscillator) {
  Oscillator oscillator;
  oscillator.continuous = TypeParam::kContinuous;
  IntegratorStats stats;
  Eigen::VectorXd x0(2);
  x0 << 1.0, 0.0;
  const Eigen::VectorXd x = Integrate<TypeParam>(oscillator, x0, stats);
  EXPECT_NEAR(x[0], std::cos(2.0), TypeParam::kTolerance);
  EXPECT_NEAR(x[1], -2.0 * std::sin(2.0), 2 * TypeParam::kTolerance);
}

TYPED_TEST(IntegratorConformance, FreeFallContactIsLocated) {
  FallingBall ball;
  ball.continuous = TypeParam::kContinuous;
  IntegratorStats stats;
  Eigen::VectorXd x0(2);
  x0 << 0.5, 0.0;
  const Eigen::VectorXd x = Integrate<TypeParam>(ball, x0, stats);
  const double exact = std::sqrt(2 * 0.5 / 9.8);
  if constexpr (!TypeParam::kLocatesRoots) {
    // A fixed step sees the crossing at the end of the step that crossed.
    // Explicit Euler's height x_n = x0 − g h² n(n−1)/2 reaches 0 at about
    // exact + h/2, so the guard acts at a step end in [exact, exact + 2h]
    // (h = 1e-5 s); the action lands the ball exactly.
    constexpr double h = TypeParam::kStep;
    EXPECT_GE(ball.contact_time, exact);
    EXPECT_LE(ball.contact_time, exact + 2 * h);
    EXPECT_EQ(x[0], 0.0);
    EXPECT_EQ(x[1], 0.0);
    return;
  }
  EXPECT_NEAR(ball.contact_time, exact, 1e-9);
  EXPECT_EQ(stats.root_events, 1u);
  EXPECT_NEAR(x[0], 0.0, 1e-9);
  // Through ticks the solver restarts only at the contact (held: at every
  // one of the 100 ticks).
  if (TypeParam::kContinuous) {
    EXPECT_LE(stats.restarts, 2u);
  }
}

// A first-order lag behind a held input, x' = u − x, u = floor(k/25) held
// from tick k (a staircase: it changes at ticks 25, 50, 75 only); its
// tick says whether the held input changed.
class HeldStaircase final : public ContinuousSystem {
 public:
  int StateSize() const override { return 1; }
  Evaluation Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) override {
    xdot[0] = input - x[0];
    return {};
  }
  void Tick(int k) {
    const double next = std::floor(k / 25.0);
    changed = k == 0 || next != input;
    input = next;
  }
  double input = 0.0;
  bool changed = true;
};

TEST(CvodeIntegrator, HeldSystemsRestartOnlyWhereTheirInputsChange) {
  for (const auto method : {CvodeConfig::Method::kBdf, CvodeConfig::Method::kAdams}) {
    CvodeConfig c;
    c.method = method;
    c.rtol = 1e-10;
    c.atol = 1e-12;
    CvodeIntegrator cvode(c);
    HeldStaircase system;
    Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
    IntegratorStats stats;
    double exact = 1.0, worst = 0.0;
    for (int k = 0; k < 100; ++k) {
      system.Tick(k);
      cvode.Advance(system, 0.01 * k, 0.01 * (k + 1), x, stats, system.changed);
      // The closed form over one interval: u + (x − u)·e^(−h).
      exact = system.input + (exact - system.input) * std::exp(-0.01);
      worst = std::max(worst, std::abs(x[0] - exact));
    }
    EXPECT_EQ(stats.restarts, 4u);  // the start and the three steps of u
    EXPECT_LT(worst, 1e-8);         // rtol 1e-10 over 100 intervals, as above
  }
}

TEST(CvodeIntegrator, FailureNamesTheFlag) {
  Decay decay;
  CvodeConfig c;
  c.max_steps = 1;
  c.rtol = 1e-12;
  CvodeIntegrator cvode(c);
  Eigen::VectorXd x = Eigen::VectorXd::Ones(1);
  IntegratorStats stats;
  try {
    cvode.Advance(decay, 0.0, 10.0, x, stats, true);
    FAIL() << "no failure";
  } catch (const IntegrationFailure& e) {
    EXPECT_NE(std::string(e.what()).find("CV_TOO_MUCH_WORK"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace aquasim::integrators
