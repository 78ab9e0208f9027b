// Run metrics recomputed independently from the per-tick signals, and the
// open-loop rise times against the first-order closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "integrators/explicit_euler.h"
#include "models/joint_actuator/brush_drop.h"
#include "models/joint_actuator/joint_actuator.h"
#include "models/joint_actuator/joint_actuator_metrics.h"
#include "sim/simulator.h"

namespace aquasim::joint_actuator {
namespace {

enum { kMotorSpeed = 1, kJointPos = 2, kError = 5, kDemand = 7, kCurrent = 9 };
enum { kSequence, kPeakVoltage, kClipped, kPeakCurrent, kRms, kFinalSpeed, kT63, kT95 };
enum { kSize, kStart, kCompletion, kOvershoot, kOvershootPercent, kSettling, kSignChanges };

sim::RunResult RunEveryTick(const JointActuatorParams& p, const JointCommand& command,
                            double stop_time, int substeps = 1) {
  SampledJointActuator model(p, command);
  integrators::ExplicitEuler euler(substeps);
  sim::SimulationSettings settings;
  settings.ticks = std::llround(stop_time / p.control_period);
  settings.sample_every = 1;
  std::vector<int> all(JointMechanics::Channels().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  return sim::Simulate(model, euler, settings, all);
}

TEST(JointActuatorMetrics, OpenLoopRiseTimesMatchTheTimeConstant) {
  JointActuatorParams p;
  p.load = LoadParams{0.0, 0.0, 0.0};
  const sim::RunResult r = RunEveryTick(p, OpenLoopCommand{75.0}, 8.0, 100);
  ASSERT_EQ(r.status, sim::RunStatus::kOk);
  const double ktr = p.motor.torque_constant / p.motor.armature_resistance;
  const double damping = p.motor.viscous_friction + ktr * p.motor.back_emf_constant;
  const double tau = p.motor.inertia / damping;
  const double steady = (ktr * AppliedVoltage(p.motor, 75.0) - p.motor.coulomb_friction) / damping;
  const auto& m = r.metrics.run;
  EXPECT_NEAR(m[kFinalSpeed] / steady, 1.0, 1e-6);
  // 63.2 % at t = τ and 95 % at t = τ·ln 20, to the 1 ms tick (interpolated)
  // plus Euler's error (h = 10 µs).
  EXPECT_NEAR(m[kT63], tau, 1e-3);
  EXPECT_NEAR(m[kT95], tau * std::log(20.0), 1e-3);
  EXPECT_TRUE(std::isnan(m[kSequence]));
  EXPECT_TRUE(r.metrics.items.empty());
}

TEST(JointActuatorMetrics, MoveMetricsAgreeWithTheSignalsAndEvents) {
  JointActuatorParams p;
  p.gear.viscous_reflection = ViscousReflection::kListing;
  p.driver.velocity_gain = 3;
  p.driver.current_gain = 0;  // the Figure 6.3a setting: some overshoot
  const MoveListCommand command;
  const sim::RunResult r = RunEveryTick(p, command, 60.0);
  ASSERT_EQ(r.status, sim::RunStatus::kOk) << r.message;
  ASSERT_EQ(r.metrics.items.size(), 6u);

  // Completion times are the move_complete events' durations; the sequence
  // time is the command_complete time.
  std::vector<double> completions;
  double complete_time = -1;
  for (const auto& e : r.events) {
    if (e.kind == sim::EventKind::kMoveComplete) completions.push_back(e.value);
    if (e.kind == sim::EventKind::kCommandComplete) complete_time = e.time;
  }
  ASSERT_EQ(completions.size(), 6u);
  EXPECT_EQ(r.metrics.run[kSequence], complete_time);

  // Recompute each move's overshoot, settling and sign changes from the
  // joint position at every tick.
  const double dt = p.control_period;
  double target = 0.0;
  for (std::size_t i = 0; i < 6; ++i) {
    const auto& row = r.metrics.items[i];
    EXPECT_EQ(row[kCompletion], completions[i]);
    EXPECT_DOUBLE_EQ(row[kSize], command.moves_rev[i]);
    const double size = units::RevToRad(command.moves_rev[i]);
    target += size;
    const std::size_t begin = static_cast<std::size_t>(std::llround(row[kStart] / dt));
    const std::size_t end =
        i + 1 < 6 ? static_cast<std::size_t>(std::llround(r.metrics.items[i + 1][kStart] / dt))
                  : r.samples - 1;
    double overshoot = 0.0, last_outside = -1.0;
    int changes = 0, last_sign = 0;
    for (std::size_t k = begin; k <= end; ++k) {
      const double x = r.columns[kJointPos][k];
      overshoot = std::max(overshoot, (x - target) * (size > 0 ? 1 : -1));
      if (std::abs(x - target) > 0.02 * std::abs(size)) last_outside = k * dt;
      const int sign = (target - x) > 0 ? 1 : ((target - x) < 0 ? -1 : 0);
      if (sign != 0 && last_sign != 0 && sign != last_sign) ++changes;
      if (sign != 0) last_sign = sign;
    }
    EXPECT_NEAR(row[kOvershoot], units::RadToRev(overshoot), 1e-12) << "move " << i;
    EXPECT_NEAR(row[kOvershootPercent], 100 * overshoot / std::abs(size), 1e-9) << "move " << i;
    EXPECT_EQ(row[kSignChanges], changes) << "move " << i;
    if (!std::isnan(row[kSettling])) {
      EXPECT_NEAR(row[kSettling], last_outside + dt - row[kStart], 1e-9) << "move " << i;
    }
  }
  // G_v = 3 without current feedback overshoots (the thesis: "lower allows overshoot").
  EXPECT_GT(r.metrics.items[0][kOvershootPercent], 1.0);

  // Run-level: peaks, clipped fraction and RMS error from the signals.
  double peak_current = 0, squares = 0;
  long long clipped = 0;
  for (std::size_t k = 0; k < r.samples; ++k) {
    peak_current = std::max(peak_current, std::abs(r.columns[kCurrent][k]));
    squares += r.columns[kError][k] * r.columns[kError][k];
    clipped += std::abs(r.columns[kDemand][k]) > 75.0;
  }
  EXPECT_EQ(r.metrics.run[kPeakCurrent], peak_current);
  EXPECT_NEAR(r.metrics.run[kRms], std::sqrt(squares / r.samples), 1e-12);
  EXPECT_NEAR(r.metrics.run[kClipped], static_cast<double>(clipped) / r.samples, 1e-15);
  EXPECT_EQ(r.metrics.run[kPeakVoltage], 75.0);
}

TEST(JointActuatorMetrics, HighVelocityFeedbackDoesNotOvershoot) {
  JointActuatorParams p;
  p.driver.velocity_gain = 20;
  p.driver.current_gain = 0;
  const sim::RunResult r = RunEveryTick(p, MoveListCommand{}, 60.0);
  ASSERT_EQ(r.status, sim::RunStatus::kOk);
  for (const auto& row : r.metrics.items) EXPECT_EQ(row[kOvershoot], 0.0);
}

}  // namespace
}  // namespace aquasim::joint_actuator
