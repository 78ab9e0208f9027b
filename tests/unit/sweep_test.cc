// Sweep expansion: grid order, ranges, zip, cases, random draws (uniform and
// Latin hypercube), their product, run ids, and the errors of bad specs.
#include "config/sweep.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "config/experiment_loader.h"

namespace aquasim::config {
namespace {

const char* const kBase =
    "model: {type: joint_actuator}\n"
    "command: {type: move_list, moves_rev: [0.25]}\n"
    "stop: {time: 4}\n";

Experiment Load(const std::string& sweep, const LoadOptions& options = {}) {
  return Experiment::LoadText(std::string(kBase) + sweep, "sweep.yaml", options);
}

std::vector<std::string> Column(const Experiment& e, std::size_t key) {
  std::vector<std::string> values;
  for (std::uint64_t i = 0; i < e.RunCount(); ++i) values.push_back(e.LoadRun(i).swept_values[key]);
  return values;
}

TEST(Sweep, GridIsACartesianProductWithTheLastKeyFastest) {
  const Experiment e = Load(
      "sweep:\n  grid:\n    model.driver.velocity_gain: [3, 5]\n"
      "    model.driver.current_gain: [0, 0.3, 0.5]\n");
  ASSERT_EQ(e.RunCount(), 6u);
  EXPECT_EQ(Column(e, 0), (std::vector<std::string>{"3", "3", "3", "5", "5", "5"}));
  EXPECT_EQ(Column(e, 1), (std::vector<std::string>{"0", "0.3", "0.5", "0", "0.3", "0.5"}));
  const LoadedRun run = e.LoadRun(4);
  const auto& model = std::get<JointActuatorModel>(run.config.model);
  EXPECT_EQ(model.driver.velocity_gain, 5.0);
  EXPECT_EQ(model.driver.current_gain, 0.3);
}

TEST(Sweep, LinspaceAndLogspaceHitTheirEndPoints) {
  const Experiment e = Load(
      "sweep:\n  grid:\n    model.driver.error_gain: {linspace: [100, 250, 4]}\n"
      "    model.load.inertia: {logspace: [0.1, 10, 3]}\n");
  ASSERT_EQ(e.RunCount(), 12u);
  std::set<double> gains, inertias;
  for (std::uint64_t i = 0; i < e.RunCount(); ++i) {
    const LoadedRun run = e.LoadRun(i);
    const auto& m = std::get<JointActuatorModel>(run.config.model);
    gains.insert(m.driver.error_gain);
    inertias.insert(m.load.inertia);
  }
  EXPECT_EQ(gains, (std::set<double>{100, 150, 200, 250}));
  ASSERT_EQ(inertias.size(), 3u);
  EXPECT_DOUBLE_EQ(*inertias.begin(), 0.1);
  EXPECT_NEAR(*std::next(inertias.begin()), 1.0, 1e-15);
  EXPECT_DOUBLE_EQ(*inertias.rbegin(), 10.0);
}

TEST(Sweep, ZipPairsListsAndRefusesUnequalLengths) {
  const Experiment e = Load(
      "sweep:\n  zip:\n    model.driver.velocity_gain: [3, 5, 7]\n"
      "    model.driver.current_gain: [0.1, 0.2, 0.3]\n");
  ASSERT_EQ(e.RunCount(), 3u);
  EXPECT_EQ(Column(e, 1), (std::vector<std::string>{"0.1", "0.2", "0.3"}));
  try {
    Load(
        "sweep:\n  zip:\n    model.driver.velocity_gain: [3, 5, 7]\n"
        "    model.driver.current_gain: [0.1, 0.2]\n");
    FAIL();
  } catch (const InputError& err) {
    EXPECT_EQ(err.where().line, 7);
    EXPECT_EQ(err.key_path(), "sweep.zip.model.driver.current_gain");
    EXPECT_NE(err.message().find("has 3 values"), std::string::npos) << err.what();
  }
}

TEST(Sweep, CasesTimesGrid) {
  const Experiment e = Load(
      "sweep:\n"
      "  cases:\n"
      "    - {model.driver.current_gain: 0}\n"
      "    - {model.driver.current_gain: 0.5, model.gear.viscous_reflection: listing}\n"
      "  grid:\n    model.driver.velocity_gain: [3, 5, 7]\n");
  ASSERT_EQ(e.RunCount(), 6u);
  // Cases outermost; a case that does not set a key leaves it resolved.
  EXPECT_EQ(Column(e, 1), (std::vector<std::string>{"physical", "physical", "physical", "listing",
                                                    "listing", "listing"}));
  EXPECT_EQ(Column(e, 2), (std::vector<std::string>{"3", "5", "7", "3", "5", "7"}));
  EXPECT_FALSE(e.sweep().keys()[1].numeric);
  EXPECT_TRUE(e.sweep().keys()[2].numeric);
}

TEST(Sweep, RandomDrawsAreSeededAndInRange) {
  const std::string spec =
      "sweep:\n  random:\n    count: 50\n    seed: 7\n    method: latin_hypercube\n"
      "    parameters:\n      model.driver.error_gain: [100, 250]\n";
  const Experiment a = Load(spec);
  const Experiment b = Load(spec);
  ASSERT_EQ(a.RunCount(), 50u);
  std::vector<int> strata(50, 0);
  for (std::uint64_t i = 0; i < 50; ++i) {
    const double g = std::get<JointActuatorModel>(a.LoadRun(i).config.model).driver.error_gain;
    EXPECT_EQ(a.LoadRun(i).id, b.LoadRun(i).id);  // same seed, same draws
    ASSERT_GE(g, 100.0);
    ASSERT_LT(g, 250.0);
    ++strata[static_cast<std::size_t>((g - 100.0) / 3.0)];  // 50 strata of width 3
  }
  // Latin hypercube: exactly one draw in each stratum.
  for (const int count : strata) EXPECT_EQ(count, 1);
  std::string reseeded = spec;
  reseeded.replace(reseeded.find("seed: 7"), 7, "seed: 8");
  const Experiment other = Load(reseeded);
  EXPECT_NE(other.LoadRun(0).id, a.LoadRun(0).id);
}

TEST(Sweep, RunIdsAreStableWhenTheGridGrows) {
  const Experiment small = Load("sweep:\n  grid:\n    model.driver.velocity_gain: [3, 5]\n");
  const Experiment large = Load("sweep:\n  grid:\n    model.driver.velocity_gain: [3, 5, 7]\n");
  EXPECT_EQ(small.LoadRun(0).id, large.LoadRun(0).id);
  EXPECT_EQ(small.LoadRun(1).id, large.LoadRun(1).id);
  EXPECT_NE(large.LoadRun(1).id, large.LoadRun(2).id);
  EXPECT_NE(small.LoadRun(0).seed, small.LoadRun(1).seed);
}

TEST(Sweep, PatchedRunsEqualRunsReadFromTheirDocument) {
  const std::vector<std::string> sweeps{
      "sweep:\n  grid:\n    model.driver.velocity_gain: [3, 5]\n"
      "    command.moves_rev: [[0.25], [0.5, -1]]\n",
      "sweep:\n  cases:\n    - {model.driver.current_gain: 0}\n"
      "    - {command: {type: repeat_move, move_rev: 0.1, repeat: 2}}\n"
      "    - {command: {type: open_loop, source_voltage: 10}}\n",
      "sweep:\n  random: {count: 5, seed: 3, parameters: {model.load.inertia: [1, 9]}}\n",
  };
  for (const std::string& sweep : sweeps) {
    const Experiment e = Load(sweep);
    for (std::uint64_t i = 0; i < e.RunCount(); ++i) {
      const LoadedRun patched = e.LoadRun(i);
      const LoadedRun whole = e.LoadRunFromDocument(i);
      EXPECT_EQ(patched.resolved_text, whole.resolved_text) << sweep << " run " << i;
      EXPECT_EQ(patched.swept_values, whole.swept_values) << sweep << " run " << i;
      EXPECT_EQ(patched.id, whole.id);
    }
  }
  // Runs that only set values take the fast (patch) path; the whole
  // document is read only for runs that switch a type or set a mapping.
  const Experiment values = Load(sweeps[0]);
  for (std::uint64_t i = 0; i < values.RunCount(); ++i) {
    EXPECT_TRUE(values.LoadRun(i).read_as_patch) << "run " << i;
  }
  const Experiment cases = Load(sweeps[1]);
  EXPECT_TRUE(cases.LoadRun(0).read_as_patch);
  EXPECT_FALSE(cases.LoadRun(1).read_as_patch);
  EXPECT_FALSE(cases.LoadRun(2).read_as_patch);
}

struct BadSweep {
  std::string spec;
  int line;
  std::string key;
  std::string fragment;
};

TEST(Sweep, BadSpecsAreLocated) {
  const std::vector<BadSweep> cases{
      {"sweep:\n  gird: {}\n", 5, "sweep.gird", "did you mean 'grid'?"},
      {"sweep:\n  grid: {}\n", 5, "sweep.grid", "empty grid"},
      {"sweep:\n  grid:\n    model.driver.velocity_gain: []\n", 6,
       "sweep.grid.model.driver.velocity_gain", "empty list"},
      {"sweep:\n  grid:\n    model.driver.velocty_gain: [3, 5]\n", 6, "model.driver.velocty_gain",
       "did you mean 'velocity_gain'?"},
      {"sweep:\n  grid:\n    model.driver.velocity_gain: [3, -5]\n", 6,
       "model.driver.velocity_gain", "out of range"},
      {"sweep:\n  grid:\n    model.driver.velocity_gain: {linspace: [1, 2]}\n", 6,
       "sweep.grid.model.driver.velocity_gain.linspace", "[first, last, count]"},
      {"sweep:\n  grid:\n    output.sample_period: [0.01, 0.02]\n", 6, "output.sample_period",
       "cannot be swept"},
      {"sweep:\n  random: {count: 3, parameters: {model.driver.error_gain: [5, 1]}}\n", 5,
       "sweep.random.parameters.model.driver.error_gain", "low < high"},
      {"sweep:\n  cases: []\n", 5, "sweep.cases", "non-empty list"},
      // One key from two parts of the sweep (one would silently win).
      {"sweep:\n  grid:\n    model.driver.error_gain: [100, 150]\n  zip:\n"
       "    model.driver.error_gain: [1, 2]\n",
       6, "model.driver.error_gain", "swept twice: by sweep.zip (line 8) and by sweep.grid"},
      {"sweep:\n  cases: [{model.driver: {error_gain: 100}}]\n  random: {count: 2, "
       "parameters: {model.driver.error_gain: [100, 200]}}\n",
       6, "model.driver.error_gain", "overlaps 'model.driver', swept by sweep.cases"},
      {"sweep:\n  grid:\n    model.driver.error_gain: [0x10]\n", 6, "model.driver.error_gain",
       "hexadecimal"},
      {"sweep:\n  random: {count: 0x3, parameters: {model.driver.error_gain: [1, 5]}}\n", 5,
       "sweep.random.count", "hexadecimal"},
  };
  for (const BadSweep& c : cases) {
    try {
      Load(c.spec);
      ADD_FAILURE() << "no error for " << c.spec;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, "sweep.yaml") << e.what();
      EXPECT_EQ(e.where().line, c.line) << e.what();
      EXPECT_EQ(e.key_path(), c.key) << e.what();
      EXPECT_NE(e.message().find(c.fragment), std::string::npos) << e.what();
    }
  }
}

TEST(Sweep, TheErrorOfTheLowestFailingRunWhateverTheCheckingThreads) {
  // 64 runs, one value a line; runs 37 and 5 fail (a negative gain):
  // every thread count reports run 5's value, at its line.
  std::string spec = "sweep:\n  grid:\n    model.driver.error_gain:\n";
  for (int i = 0; i < 64; ++i) {
    spec += std::string("      - ") + (i == 5 ? "-5" : i == 37 ? "-37" : "150") + "\n";
  }
  const int first_value_line = 7;  // kBase's 3 lines, then the sweep's 3
  for (const int threads : {1, 2, 3, 8}) {
    LoadOptions options;
    options.check_threads = threads;
    try {
      Load(spec, options);
      ADD_FAILURE() << "no error with " << threads << " threads";
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().line, first_value_line + 5) << threads << " threads: " << e.what();
      EXPECT_EQ(e.key_path(), "model.driver.error_gain") << e.what();
      EXPECT_NE(e.message().find("-5"), std::string::npos) << e.what();
    }
  }
  // Valid, every count gives the same runs.
  std::string valid = "sweep:\n  grid:\n    model.driver.error_gain: {linspace: [100, 200, 40]}\n";
  LoadOptions four;
  four.check_threads = 4;
  const Experiment one = Load(valid), many = Load(valid, four);
  ASSERT_EQ(one.RunCount(), many.RunCount());
  EXPECT_EQ(one.max_samples(), many.max_samples());
  for (std::uint64_t i = 0; i < one.RunCount(); ++i)
    EXPECT_EQ(one.LoadRun(i).id, many.LoadRun(i).id);
}

TEST(Sweep, ASetOfASweptKeyIsRefusedWithBothPlaces) {
  const std::string spec = "sweep:\n  grid:\n    model.driver.velocity_gain: [3, 5]\n";
  LoadOptions options;
  options.sets = {"model.driver.velocity_gain=4"};
  try {
    Load(spec, options);
    ADD_FAILURE() << "a --set the runs would not use was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "--set model.driver.velocity_gain=4") << e.what();
    EXPECT_EQ(e.key_path(), "model.driver.velocity_gain") << e.what();
    EXPECT_NE(e.message().find("sweep.yaml:6:5"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("never used"), std::string::npos) << e.what();
  }
  // Other keys, and the sweep itself, can be set.
  options.sets = {"model.driver.error_gain=120", "sweep.grid={model.driver.current_gain: [0, 1]}"};
  const Experiment e = Load(spec, options);
  EXPECT_EQ(e.RunCount(), 2u);
  EXPECT_EQ(e.sweep().keys().front().path, "model.driver.current_gain");
}

TEST(Sweep, LargeSweepsNeedAllowLarge) {
  // 1001 × 1000 runs: refused before any run is expanded.
  const std::string spec =
      "sweep:\n  grid:\n    model.driver.error_gain: {linspace: [100, 200, 1001]}\n"
      "    model.driver.velocity_gain: {linspace: [1, 10, 1000]}\n";
  try {
    Load(spec);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("1001000 runs"), std::string::npos) << e.what();
    EXPECT_NE(e.message().find("--allow-large"), std::string::npos) << e.what();
  }
  const YAML::Node node = YAML::Load(spec)["sweep"];
  EXPECT_EQ(Sweep(node, "x.yaml").RunCount(), 1001000u);
}

TEST(Sweep, CountsAreExactAndAProductBeyond64BitsIsRefused) {
  // 10^7 × 10^7 × 10^5: exact (no saturation at 10^18), though refused
  // without --allow-large; one more factor of 10^5 overflows 64 bits.
  std::string spec =
      "sweep:\n  grid:\n    model.driver.error_gain: {linspace: [1, 2, 10000000]}\n"
      "    model.driver.velocity_gain: {linspace: [1, 2, 10000000]}\n"
      "    model.driver.current_gain: {linspace: [0, 1, 100000]}\n";
  EXPECT_EQ(Sweep(YAML::Load(spec)["sweep"], "x.yaml").RunCount(), 10000000000000000000u);
  spec += "    model.load.inertia: {linspace: [1, 2, 100000]}\n";
  try {
    Sweep(YAML::Load(spec)["sweep"], "x.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("more than 2^64 runs (10000000 x 10000000 x 100000 x 100000)"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace aquasim::config
