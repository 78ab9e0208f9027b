// Euler against CVODE on the joint actuator: Euler converges to the CVODE
// solution at first order as the step shrinks, and the two agree on the
// thesis experiment's metrics.
#include <gtest/gtest.h>

#include <cmath>

#include "convergence.h"
#include "integrators/cvode_integrator.h"
#include "integrators/explicit_euler.h"
#include "models/joint_actuator/joint_actuator.h"
#include "sim/simulator.h"

namespace aquasim::joint_actuator {
namespace {

sim::RunResult RunWith(const JointActuatorParams& p, const JointCommand& command, double stop,
                       integrators::Integrator& integrator) {
  JointActuator model(p, command);
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop / p.control_period);
  settings.sample_every = 1;
  return sim::Simulate(model, integrator, settings, {1});  // motor speed
}

integrators::CvodeConfig Tight() {
  integrators::CvodeConfig c;
  c.rtol = 1e-11;
  c.atol = 1e-12;
  return c;
}

TEST(EulerAgainstCvode, OpenLoopRiseConvergesAtFirstOrder) {
  JointActuatorParams p;
  p.load = LoadParams{0.0, 0.0, 0.0};
  const OpenLoopCommand command{75.0};
  integrators::CvodeIntegrator reference_integrator(Tight());
  const sim::RunResult reference = RunWith(p, command, 0.5, reference_integrator);
  ASSERT_EQ(reference.status, sim::RunStatus::kOk) << reference.message;
  // Largest difference over the rise, for Euler at dt = 1, 1/2, 1/4, 1/8 ms.
  std::vector<double> log_h, log_error;
  for (const int substeps : {1, 2, 4, 8}) {
    integrators::ExplicitEuler euler(substeps);
    const sim::RunResult r = RunWith(p, command, 0.5, euler);
    log_h.push_back(std::log(p.control_period / substeps));
    log_error.push_back(std::log(testing::LargestDifference(r.columns[0], reference.columns[0])));
  }
  // Least-squares slope of log error against log step.
  EXPECT_NEAR(testing::FittedSlope(log_h, log_error), 1.0, 0.05);
}

TEST(EulerAgainstCvode, CvodeConvergesAsTolerancesTighten) {
  JointActuatorParams p;
  p.load = LoadParams{0.0, 0.0, 0.0};
  const OpenLoopCommand command{75.0};
  integrators::CvodeIntegrator reference_integrator(Tight());
  const sim::RunResult reference = RunWith(p, command, 0.5, reference_integrator);
  double previous = 1e300;
  for (const double rtol : {1e-4, 1e-6, 1e-8}) {
    integrators::CvodeConfig c;
    c.rtol = rtol;
    c.atol = rtol * 1e-3;
    integrators::CvodeIntegrator cvode(c);
    const sim::RunResult r = RunWith(p, command, 0.5, cvode);
    const double worst = testing::LargestDifference(r.columns[0], reference.columns[0]);
    // The error follows the tolerance, smaller at every tightening. Each of
    // the 500 control intervals restarts the solver (the held V_s changes) and
    // may add about rtol of relative error: the bound is 1000·rtol of the
    // ~272 rad/s speed (measured: 3.6e-4, 5.8e-5, 1.4e-6 relative).
    EXPECT_LT(worst, 1000 * rtol * 272.0) << "rtol " << rtol;
    EXPECT_LT(worst, previous) << "rtol " << rtol;
    previous = worst;
  }
}

TEST(EulerAgainstCvode, AgreeOnTheMoveListMetrics) {
  JointActuatorParams p;
  p.gear.viscous_reflection = ViscousReflection::kListing;
  const MoveListCommand command;
  integrators::ExplicitEuler euler(1);  // the thesis's scheme
  integrators::CvodeIntegrator cvode(Tight());
  const sim::RunResult a = RunWith(p, command, 60.0, euler);
  const sim::RunResult b = RunWith(p, command, 60.0, cvode);
  ASSERT_EQ(a.status, sim::RunStatus::kOk) << a.message;
  ASSERT_EQ(b.status, sim::RunStatus::kOk) << b.message;
  // The sequence ends within a few control periods of each other (Euler's
  // error at 1 ms shifts the completion test by a tick or so per move).
  EXPECT_NEAR(a.metrics.run[0], b.metrics.run[0], 0.02);
  for (std::size_t i = 0; i < a.metrics.items.size(); ++i) {
    EXPECT_NEAR(a.metrics.items[i][2], b.metrics.items[i][2], 0.01) << "completion of move " << i;
  }
  EXPECT_GT(b.stats.root_events, 0u);  // the shaft stuck at rest at least once
}

}  // namespace
}  // namespace aquasim::joint_actuator
