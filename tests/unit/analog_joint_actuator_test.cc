// The continuous (analog) controller form of the joint actuator
// (analog_controller.h; docs/model.md "Joint actuator"): the driver's current loop solved exactly
// (checked against its own equation and an independent bisection), move completion located as an
// event (the completion test holds with equality there), Euler converging to
// CVODE at first order in this form, CVODE converging as tolerances
// tighten, and the two controller forms agreeing on Figure 6.5b's metrics to
// within what the sampled form's one-tick delays explain.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/errors.h"
#include "convergence.h"
#include "integrators/cvode_integrator.h"
#include "integrators/explicit_euler.h"
#include "models/joint_actuator/analog_driver.h"
#include "models/joint_actuator/joint_actuator.h"
#include "sim/signal_layout.h"
#include "sim/simulator.h"

namespace aquasim::joint_actuator {
namespace {

// The loop's fixed point by bisection on V − clip(u + G_i·I_a(V)), which is
// increasing in V: independent of Newton and of the clip shortcut.
double BisectedSourceVoltage(const DriverParams& d, const MotorParams& m, double u, double w) {
  const auto residual = [&](double v) {
    const double current = (AppliedVoltage(m, v) - m.back_emf_constant * w) / m.armature_resistance;
    return v - std::clamp(u + d.current_gain * current, -d.voltage_limit, d.voltage_limit);
  };
  double lo = -d.voltage_limit, hi = d.voltage_limit;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0.0 ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

TEST(AnalogDriver, SolvesTheCurrentLoopExactly) {
  JointActuatorParams p;
  const double clip = AppliedVoltage(p.motor, p.driver.voltage_limit);
  for (const double gain : {0.0, 0.3, 0.5, 0.9}) {
    p.driver.current_gain = gain;
    for (double u = -120.0; u <= 120.0; u += 0.37) {
      for (const double w : {-300.0, -20.0, 0.0, 5.0, 250.0}) {
        const AnalogDrive drive = SolveAnalogDriver(p.driver, p.motor, 1.0, clip, u, w);
        // The equation itself, to rounding (volts of order 100).
        const double current =
            (AppliedVoltage(p.motor, drive.source_voltage) - p.motor.back_emf_constant * w);
        EXPECT_NEAR(drive.current, current, 1e-12) << "u " << u << " w " << w;
        EXPECT_NEAR(drive.source_voltage,
                    std::clamp(u + gain * current, -p.driver.voltage_limit, p.driver.voltage_limit),
                    1e-11)
            << "u " << u << " w " << w << " G_i " << gain;
        // The same root as bisection (unique: the loop's slope is < 1).
        EXPECT_NEAR(drive.source_voltage, BisectedSourceVoltage(p.driver, p.motor, u, w), 1e-11);
        EXPECT_DOUBLE_EQ(drive.demand, u + gain * drive.current);
      }
    }
  }
}

TEST(AnalogDriver, WarmStartsFindTheSameRoot) {
  // From any start inside the clip (and from outside, which is ignored) the
  // same solution to rounding as the cold start; the warm start is updated.
  JointActuatorParams p;
  const double clip = AppliedVoltage(p.motor, p.driver.voltage_limit);
  for (const double gain : {0.3, 0.5, 0.9}) {
    p.driver.current_gain = gain;
    for (double u = -90.0; u <= 90.0; u += 1.3) {
      const AnalogDrive cold = SolveAnalogDriver(p.driver, p.motor, 1.0, clip, u, 20.0);
      for (double start = -80.0; start <= 80.0; start += 2.9) {
        double warm_start = start;
        const AnalogDrive warm =
            SolveAnalogDriver(p.driver, p.motor, 1.0, clip, u, 20.0, &warm_start);
        EXPECT_NEAR(warm.source_voltage, cold.source_voltage, 1e-12)
            << "u " << u << " start " << start << " G_i " << gain;
        EXPECT_NEAR(warm.current, cold.current, 1e-12) << "u " << u << " start " << start;
        if (std::abs(cold.source_voltage) < p.driver.voltage_limit) {
          EXPECT_EQ(warm_start, warm.source_voltage);
        }
      }
    }
  }
}

TEST(AnalogDriver, ClipMarginChangesSignWhereTheDriverClips) {
  JointActuatorParams p;
  const double clip = AppliedVoltage(p.motor, p.driver.voltage_limit);
  for (double u = -120.0; u <= 120.0; u += 0.5) {
    const AnalogDrive drive = SolveAnalogDriver(p.driver, p.motor, 1.0, clip, u, 10.0);
    const bool clipped = std::abs(drive.source_voltage) >= p.driver.voltage_limit;
    const double margin = ClipMargin(p.driver, p.motor, 1.0, clip, u, 10.0);
    EXPECT_EQ(margin <= 0.0, clipped) << "u " << u;
  }
}

JointActuatorParams Bench() {
  JointActuatorParams p;
  p.gear.viscous_reflection = ViscousReflection::kListing;
  p.controller = ControllerForm::kContinuous;
  p.control_period = 0.01;
  return p;
}

sim::RunResult Simulated(sim::HybridModel& model, integrators::Integrator& integrator, double stop,
                         double period, std::vector<int> channels = {2}) {
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop / period);
  settings.sample_every = 1;
  return sim::Simulate(model, integrator, settings, channels);
}

integrators::CvodeConfig Tolerance(double rtol) {
  integrators::CvodeConfig c;
  c.rtol = rtol;
  c.atol = rtol * 1e-3;
  return c;
}

double WorstDifference(const sim::RunResult& a, const sim::RunResult& b) {
  return testing::LargestDifference(a.columns[0], b.columns[0]);
}

TEST(AnalogJointActuator, CompletionIsLocatedWhereTheTestHoldsWithEquality) {
  const JointActuatorParams p = Bench();
  AnalogJointActuator model(p, MoveListCommand{});
  integrators::CvodeIntegrator cvode(Tolerance(1e-10));
  const sim::RunResult r = Simulated(model, cvode, 60.0, p.control_period);
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  int completions = 0;
  for (const sim::Event& e : r.events) {
    if (e.kind != sim::EventKind::kMoveComplete) continue;
    ++completions;
    // Re-run to the event's time with a fresh model and read the state
    // there: one of the two bounds is met with equality (|count| = 0.05 rad
    // or |ω_m| = 10 rad/s) to the root finder's precision.
    AnalogJointActuator probe(p, MoveListCommand{});
    integrators::CvodeIntegrator solver(Tolerance(1e-10));
    Eigen::VectorXd x = probe.InitialState();
    std::vector<sim::Event> events;
    probe.ControlTick(0.0, x, events);
    integrators::IntegratorStats stats;
    // Integrate to just before the event, then read the completion margin.
    solver.Advance(probe, 0.0, e.time - 1e-9, x, stats, true);
    std::vector<double> y(probe.Channels().size());
    probe.Outputs(e.time - 1e-9, x, y.data());
    const auto& channels = probe.Channels();
    const double count_margin = 0.05 - std::abs(y[*sim::FindSignal(channels, "position_error")]);
    const double speed_margin = 10.0 - std::abs(y[*sim::FindSignal(channels, "motor_speed")]);
    EXPECT_NEAR(std::min(count_margin, speed_margin), 0.0, 1e-6) << "move " << e.move;
  }
  EXPECT_EQ(completions, 6);
}

TEST(AnalogJointActuator, EulerConvergesToCvodeAtFirstOrder) {
  JointActuatorParams p = Bench();
  p.control_period = 0.05;
  const RepeatMoveCommand command{0.25, 1, {}};
  AnalogJointActuator reference_model(p, command);
  integrators::CvodeIntegrator reference_integrator(Tolerance(1e-11));
  const sim::RunResult reference = Simulated(reference_model, reference_integrator, 1.5, 0.05);
  ASSERT_NE(reference.status, sim::RunStatus::kFailed) << reference.message;
  // Joint position error over the first 1.5 s (ramp, clip, deceleration)
  // for Euler at dt = 250, 125, 62.5, 31.25 µs.
  const double order =
      testing::ObservedOrder(p.control_period, {200, 400, 800, 1600}, [&](int substeps) {
        AnalogJointActuator model(p, command);
        integrators::ExplicitEuler euler(substeps);
        return WorstDifference(Simulated(model, euler, 1.5, 0.05), reference);
      });
  EXPECT_NEAR(order, 1.0, 0.1);
}

TEST(AnalogJointActuator, CvodeConvergesAsTolerancesTighten) {
  const JointActuatorParams p = Bench();
  AnalogJointActuator reference_model(p, MoveListCommand{});
  integrators::CvodeIntegrator reference_integrator(Tolerance(1e-12));
  const sim::RunResult reference = Simulated(reference_model, reference_integrator, 60.0, 0.01);
  double previous = 1e300;
  for (const double rtol : {1e-4, 1e-6, 1e-8}) {
    AnalogJointActuator model(p, MoveListCommand{});
    integrators::CvodeIntegrator cvode(Tolerance(rtol));
    const sim::RunResult r = Simulated(model, cvode, 60.0, 0.01);
    ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
    const double worst = WorstDifference(r, reference);
    // Relative to the 20 rad of travel, within 100·rtol (global error of a
    // 60 s run with 29 restarts), and smaller at every tightening.
    EXPECT_LT(worst, 100 * rtol * 20.0) << "rtol " << rtol;
    EXPECT_LT(worst, previous) << "rtol " << rtol;
    previous = worst;
  }
}

TEST(AnalogJointActuator, AgreesWithTheSampledFormOnFigure65b) {
  JointActuatorParams sampled = Bench();
  sampled.controller = ControllerForm::kSampled;
  sampled.control_period = 0.001;
  SampledJointActuator a(sampled, MoveListCommand{});
  integrators::ExplicitEuler euler(1);
  const sim::RunResult ra = Simulated(a, euler, 60.0, sampled.control_period);
  AnalogJointActuator b(Bench(), MoveListCommand{});
  integrators::CvodeIntegrator cvode(Tolerance(1e-8));
  const sim::RunResult rb = Simulated(b, cvode, 60.0, 0.01);
  ASSERT_EQ(ra.status, sim::RunStatus::kOk) << ra.message;
  ASSERT_EQ(rb.status, sim::RunStatus::kOk) << rb.message;
  // The sampled driver feeds back the current of the previous tick and
  // enters orders a tick late in 1 ms pieces; both delay it by a few ms per
  // move and each completion test only runs on the tick grid. Measured:
  // completions within 0.02 s, the sequence within 0.1 s of 38.7 s.
  EXPECT_NEAR(ra.metrics.run[0], rb.metrics.run[0], 0.15);
  for (std::size_t i = 0; i < ra.metrics.items.size(); ++i) {
    EXPECT_NEAR(ra.metrics.items[i][2], rb.metrics.items[i][2], 0.03) << "move " << i;
  }
}

TEST(AnalogJointActuator, RejectsACurrentLoopGainOfOneOrMore) {
  JointActuatorParams p = Bench();
  p.driver.current_gain = 1.0;
  try {
    p.Validate();
    FAIL() << "G_i = R_a accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_EQ(e.key_path(), "driver.current_gain");
  }
  p.controller = ControllerForm::kSampled;
  EXPECT_NO_THROW(p.Validate());  // the sampled loop has no such equation
}

}  // namespace
}  // namespace aquasim::joint_actuator
