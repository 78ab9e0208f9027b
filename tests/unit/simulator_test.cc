// The simulation loop's divergence guards: a state that grows without bound
// is stopped in the step its energy passes the model's bound, and one that
// becomes non-finite in the step it does, each with the last good time; a
// run that stays within bounds is untouched by the guards.
#include "sim/simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "integrators/explicit_euler.h"
#include "sim/metrics.h"

namespace aquasim::sim {
namespace {

class NoMetrics final : public MetricsObserver {
 public:
  void OnTick(double, const double*, const Event*, std::size_t) override {}
  RunMetrics Finish() override { return {}; }
};

// x' = rate·x from x = 1, energy x², control period 10 ms.
class Growth final : public HybridModel {
 public:
  Growth(double rate, std::optional<double> bound)
      : HybridModel(TheChannels()), rate_(rate), bound_(bound) {}
  int StateSize() const override { return 1; }
  integrators::Evaluation Derivatives(double, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) override {
    xdot[0] = rate_ * x[0];
    return {};
  }
  Eigen::VectorXd InitialState() const override { return Eigen::VectorXd::Ones(1); }
  std::vector<integrators::StateComponent> StateComponents() const override { return {{"x"}}; }
  double ControlPeriod() const override { return 0.01; }
  TickReport ControlTick(double, Eigen::VectorXd&, std::vector<Event>&) override { return {}; }
  void Outputs(double, const Eigen::VectorXd& x, double* y) override { y[0] = x[0]; }
  std::optional<EnergyGuard> DivergenceGuard(const Eigen::VectorXd&) const override {
    if (!bound_) return std::nullopt;
    return EnergyGuard{[](const Eigen::VectorXd& x) { return x[0] * x[0]; }, *bound_};
  }
  std::unique_ptr<MetricsObserver> MakeMetricsObserver() const override {
    return std::make_unique<NoMetrics>();
  }
  // No state but the continuous one.
  std::unique_ptr<ModelState> SaveState() const override {
    return std::make_unique<StateCopy<int>>(0);
  }
  void RestoreState(const ModelState&) override {}

 private:
  static const std::vector<Channel>& TheChannels() {
    static const std::vector<Channel> channels{{"x", "1", "state"}};
    return channels;
  }

  double rate_;
  std::optional<double> bound_;
};

RunResult SimulateGrowth(Growth& model, long long ticks) {
  integrators::ExplicitEuler euler(1);
  SimulationSettings settings;
  settings.ticks = ticks;
  return Simulate(model, euler, settings, {0});
}

TEST(DivergenceGuard, StopsInTheStepTheEnergyPassesItsBound) {
  // Euler: x_k = 1.5^k; x² > 1e6 first at k = 18 (1.5^17 = 985.7).
  Growth model(50.0, 1e6);
  const RunResult result = SimulateGrowth(model, 1000);
  EXPECT_EQ(result.status, RunStatus::kFailed);
  EXPECT_NEAR(result.end_time, 0.18, 1e-12);
  EXPECT_NE(result.message.find("diverged: energy"), std::string::npos) << result.message;
  EXPECT_NE(result.message.find("last good state at t = 0.17 s"), std::string::npos)
      << result.message;
  // Samples up to the last good state are kept, every one finite.
  ASSERT_EQ(result.samples, 18u);
  for (const double x : result.columns[0]) EXPECT_TRUE(std::isfinite(x));
}

TEST(DivergenceGuard, StopsInTheStepTheStateBecomesNonFinite) {
  // x_1 = 1 + 0.01·1e308 = 1e306, x_2 = 1e306·(1 + 1e306) = inf (no energy bound).
  Growth model(1e308, std::nullopt);
  const RunResult result = SimulateGrowth(model, 1000);
  EXPECT_EQ(result.status, RunStatus::kFailed);
  EXPECT_NEAR(result.end_time, 0.02, 1e-12);
  EXPECT_NE(result.message.find("state x became non-finite (inf) at t = 0.02 s"), std::string::npos)
      << result.message;
  EXPECT_NE(result.message.find("last good state at t = 0.01 s"), std::string::npos);
}

TEST(DivergenceGuard, ARunWithinItsBoundCompletes) {
  Growth model(-5.0, 1.0);  // decays: energy only falls
  const RunResult result = SimulateGrowth(model, 100);
  EXPECT_EQ(result.status, RunStatus::kOk) << result.message;
  EXPECT_NEAR(result.end_time, 1.0, 1e-12);
}

}  // namespace
}  // namespace aquasim::sim
