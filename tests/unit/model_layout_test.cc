// What a model records and measures, declared with its values
// (sim/model_layout.h, hexapod_layout.h): slots and rows, a layout learned
// without building the robot, one layout shared by a sweep's runs, and
// every column that is never NaN written by a run of each kind.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "common/errors.h"
#include "common/units.h"
#include "config/experiment_loader.h"
#include "models/hexapod/flat_ground.h"
#include "models/hexapod/hexapod.h"
#include "models/hexapod/hexapod_layout.h"
#include "models/hexapod/hexapod_parts.h"
#include "models/hexapod/spring_damper_drive.h"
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

// A metric added the documented way (docs/design-notes.md, "What adding a
// part takes"): a part declares its column, keeps the slot it got, and
// writes the slot. Here a drive that is the springs plus one metric of its
// own, the time of the last update its metrics saw, defined in the test.
class SpringsWithAClock final : public hexapod::JointDrive {
 public:
  explicit SpringsWithAClock(const hexapod::HexapodParams& p)
      : springs_(std::get<hexapod::SpringDamperJoints>(p.joints),
                 Eigen::Vector3d(p.legs.theta1_deg, p.legs.theta2_deg, p.legs.theta3_deg) *
                     units::kRadPerDeg) {}
  std::string Kind() const override { return "springs_with_a_clock"; }
  hexapod::ReleaseRule Release() const override { return springs_.Release(); }
  Eigen::Vector3d Torques(int leg, const hexapod::PinnedLeg& pinned,
                          const hexapod::DriveState& drive) const override {
    return springs_.Torques(leg, pinned, drive);
  }
  Eigen::Vector3d RateSensitivity(int leg, const hexapod::PinnedLeg& pinned,
                                  const hexapod::DriveState& drive) const override {
    return springs_.RateSensitivity(leg, pinned, drive);
  }
  double AddStoredEnergy(double energy,
                         const std::array<hexapod::LegState, hexapod::kLegs>& legs) const override {
    return springs_.AddStoredEnergy(energy, legs);
  }
  // The springs' declaration, then the clock's column: its slot.
  struct Declared {
    sim::PartState springs;
    sim::MetricSlot last_update;
  };
  sim::PartState DeclareMetrics(const std::vector<sim::Channel>& channels,
                                sim::MetricsLayout& layout,
                                const std::string& window) const override {
    Declared d{springs_.DeclareMetrics(channels, layout, window), {}};
    d.last_update = layout.AddRun({"last_update", "s", "time of the last update seen"});
    return sim::PartState::Of(d);
  }
  std::unique_ptr<hexapod::PartMetrics> MakeMetrics(
      const sim::PartState& declared, const hexapod::MetricsWindow& window) const override {
    const Declared& d = declared.As<Declared>();
    return std::make_unique<Clock>(springs_.MakeMetrics(d.springs, window), d.last_update);
  }

 private:
  class Clock final : public hexapod::PartMetrics {
   public:
    Clock(std::unique_ptr<hexapod::PartMetrics> springs, sim::MetricSlot slot)
        : springs_(std::move(springs)), slot_(slot) {}
    void OnTick(double t, const double* y, const sim::Event* events, std::size_t n) override {
      springs_->OnTick(t, y, events, n);
      last_ = t;
    }
    double AddStoredEnergy(double energy, const double* y) const override {
      return springs_->AddStoredEnergy(energy, y);
    }
    void WriteRunMetrics(std::vector<double>& run) const override {
      springs_->WriteRunMetrics(run);
      const sim::SlotWriter row(run);
      row[slot_] = last_;
    }

   private:
    std::unique_ptr<hexapod::PartMetrics> springs_;
    sim::MetricSlot slot_;
    double last_ = std::numeric_limits<double>::quiet_NaN();
  };
  hexapod::SpringDamperDrive springs_;
};

TEST(HexapodLayout, AMetricAddedByAPartIsDeclaredWrittenAndReported) {
  hexapod::HexapodParams p;
  p.initial.drop_height = 0.05;
  hexapod::Hexapod model(hexapod::HexapodParts(p, std::make_unique<SpringsWithAClock>(p),
                                               std::make_unique<hexapod::FlatGround>(), nullptr),
                         0.001);
  const sim::MetricsLayout& layout = model.layout().metrics;
  ASSERT_EQ(layout.run.back().name, "last_update");
  const auto euler = model.MakeFixedStepIntegrator(1);
  sim::SimulationSettings settings;
  settings.ticks = 50;
  const sim::RunResult result = sim::Simulate(model, *euler, settings, {});
  ASSERT_EQ(result.status, sim::RunStatus::kOk) << result.message;
  ASSERT_EQ(result.metrics.run.size(), layout.run.size());
  EXPECT_NEAR(result.metrics.run.back(), 50 * p.update_period, 1e-12);
  // The springs' own part still counts: the energy with the springs' store.
  const hexapod::Hexapod plain(p, 0.001);
  EXPECT_EQ(layout.run.size(), plain.layout().metrics.run.size() + 1);
}

}  // namespace
}  // namespace aquasim
