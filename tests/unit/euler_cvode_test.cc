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
  SampledJointActuator model(p, command);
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
  const double order = testing::ObservedOrder(p.control_period, {1, 2, 4, 8}, [&](int substeps) {
    integrators::ExplicitEuler euler(substeps);
    const sim::RunResult r = RunWith(p, command, 0.5, euler);
    return testing::LargestDifference(r.columns[0], reference.columns[0]);
  });
  EXPECT_NEAR(order, 1.0, 0.05);
}

TEST(EulerAgainstCvode, CvodeConvergesAsTolerancesTighten) {
  // Open loop: V_s never changes, so the solver goes on through the ticks
  // without restarting (HeldInputsChanged) and steps through the whole rise;
  // ticks every 50 ms, so that its steps are set by the tolerance and not
  // by the tick grid.
  JointActuatorParams p;
  p.load = LoadParams{0.0, 0.0, 0.0};
  p.control_period = 0.05;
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
    EXPECT_EQ(r.stats.restarts, 1u);  // the start only
    const double worst = testing::LargestDifference(r.columns[0], reference.columns[0]);
    // The error follows the tolerance, smaller at every tightening, within
    // 10·rtol of the ~272 rad/s speed (a global error of a few local ones;
    // measured 1.8, 0.25 and 0.67·rtol).
    EXPECT_LT(worst, 10 * rtol * 272.0) << "rtol " << rtol;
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
  // The solver restarts only at ticks where V_s or the mode changes: on the
  // clip and at rest V_s holds (about 15 % of the 60 000 ticks change it).
  EXPECT_LT(b.stats.restarts, 60000u / 4) << b.stats.restarts;
  EXPECT_GT(b.stats.restarts, 60000u / 20) << b.stats.restarts;
}

}  // namespace
}  // namespace aquasim::joint_actuator
