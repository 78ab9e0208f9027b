// What a model records and measures, declared with its values
// (sim/model_layout.h, hexapod_layout.h): slots and rows, a layout learned
// without building the robot, one layout shared by a sweep's runs, and
// every column that is never NaN written by a run of each kind.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "common/errors.h"
#include "config/experiment_loader.h"
#include "models/hexapod/hexapod_layout.h"
#include "models/hexapod/hexapod_parts.h"
#include "runner/run_experiment.h"
#include "sim/metrics.h"

namespace aquasim {
namespace {

TEST(MetricsLayout, ADeclaredColumnsSlotIsItsPlaceAndRowsStartAsNaN) {
  sim::MetricsLayout layout;
  const sim::MetricSlot a = layout.AddRun({"a", "1", "first"});
  const sim::MetricSlot b = layout.AddRun({"b", "m", "second"});
  const sim::MetricSlot item = layout.AddItem({"c", "s", "an item's"});
  EXPECT_EQ(a.index, 0);
  EXPECT_EQ(b.index, 1);
  EXPECT_EQ(item.index, 0);
  ASSERT_EQ(layout.run[static_cast<std::size_t>(b.index)].name, "b");
  const sim::RunMetrics rows = sim::RunMetrics::Rows(layout, 3);
  ASSERT_EQ(rows.run.size(), 2u);
  ASSERT_EQ(rows.items.size(), 3u);
  for (const double v : rows.run) EXPECT_TRUE(std::isnan(v));
  for (const auto& row : rows.items) {
    ASSERT_EQ(row.size(), 1u);
    EXPECT_TRUE(std::isnan(row[0]));
  }
}

// A gait the planner refuses (neither a cycle time nor a stride length):
// its layout is still learned, because learning it builds no robot and no
// plan; building the parts, which plans the gait, refuses it.
TEST(HexapodLayout, AGaitsLayoutIsLearnedWithoutPlanningTheGait) {
  hexapod::HexapodParams p;
  p.update_period = 0.001;
  hexapod::ServoJoints joints;
  joints.gait.emplace();
  p.joints = joints;
  EXPECT_THROW(hexapod::HexapodParts parts(p), InvalidParameter);
  const auto layout = hexapod::MakeHexapodLayout(p);
  const auto has_signal = [&](const std::string& name) {
    for (const auto& c : layout->channels) {
      if (c.name == name) return true;
    }
    return false;
  };
  const auto has_metric = [&](const std::string& name) {
    for (const auto& c : layout->metrics.run) {
      if (c.name == name) return true;
    }
    return false;
  };
  EXPECT_TRUE(has_signal("stability_margin"));
  EXPECT_TRUE(has_signal("leg6_planned_support"));
  EXPECT_TRUE(has_metric("cost_of_transport"));
  EXPECT_TRUE(has_metric("electrical_energy"));
  EXPECT_EQ(hexapod::HexapodLayoutKey(p), "servo gait");
}

TEST(HexapodLayout, TheRunsOfASweepShareOneLayoutLearnedOnce) {
  const config::Experiment experiment = config::Experiment::LoadText(
      "model: {type: hexapod}\n"
      "stop: {time: 0.1}\n"
      "sweep: {grid: {model.initial.drop_height: [0.0, 0.05, 0.1]}}\n",
      "sweep.yaml");
  const config::LoadedRun first = experiment.LoadRun(0);
  for (std::uint64_t i = 0; i < experiment.RunCount(); ++i) {
    EXPECT_EQ(experiment.LoadRun(i).layout.get(), first.layout.get()) << "run " << i;
  }
  EXPECT_EQ(&experiment.layout(), first.layout.get());
}

// Each kind of hexapod run (springs, servos, rotors, a walk): every run
// column that the layout says is never NaN (no nan_when) has a value, so
// no declared slot is left unwritten.
TEST(HexapodLayout, EveryColumnThatIsNeverNaNIsWrittenByARunOfEachKind) {
  const char* kinds[] = {
      "{type: hexapod, initial: {drop_height: 0.05}}",
      "{type: hexapod, update_period: 0.0001, joints: {type: servo, control_period: 0.0001}}",
      "{type: hexapod, update_period: 0.0001, joints: {type: servo, control_period: 0.0001, "
      "rotor_inertia: {}}}",
      "{type: hexapod, update_period: 0.001, leg_forces: held_implicit, joints: {type: servo, "
      "control_period: 0.001, gait: {pattern: tripod, stride_length: 0.2, start_time: 0.1, "
      "ramp_time: 0.2}}}",
  };
  for (const char* model : kinds) {
    const config::Experiment experiment = config::Experiment::LoadText(
        std::string("model: ") + model + "\nstop: {time: 0.6}\n", "kind.yaml");
    const config::LoadedRun run = experiment.LoadRun(0);
    const sim::RunResult result = runner::RunExperiment(run.config, run.layout);
    ASSERT_EQ(result.status, sim::RunStatus::kOk) << model << ": " << result.message;
    const sim::MetricsLayout& layout = experiment.layout().metrics;
    ASSERT_EQ(result.metrics.run.size(), layout.run.size()) << model;
    for (std::size_t k = 0; k < layout.run.size(); ++k) {
      if (!layout.run[k].nan_when.empty()) continue;
      EXPECT_FALSE(std::isnan(result.metrics.run[k])) << model << ": " << layout.run[k].name;
    }
    for (const auto& row : result.metrics.items) {
      ASSERT_EQ(row.size(), layout.item.size()) << model;
      for (std::size_t k = 0; k < layout.item.size(); ++k) {
        if (!layout.item[k].nan_when.empty()) continue;
        EXPECT_FALSE(std::isnan(row[k])) << model << ": " << layout.item[k].name;
      }
    }
  }
}

}  // namespace
}  // namespace aquasim
