// Every class of bad experiment input gives an InputError with the right
// line, column and key path (the CLI maps it to exit code 2).
#include "config/experiment_loader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "common/errors.h"

namespace aquasim::config {
namespace {

const char* const kValid =
    "model:\n"                    // 1
    "  type: joint_actuator\n"    // 2
    "  driver:\n"                 // 3
    "    error_gain: 150\n"       // 4
    "command:\n"                  // 5
    "  type: move_list\n"         // 6
    "  moves_rev: [0.25, 0.5]\n"  // 7
    "stop:\n"                     // 8
    "  time: 10\n";               // 9

struct Expected {
  int line;
  int column;
  std::string key;
  std::string fragment;
};

void ExpectError(const std::string& text, const Expected& expected) {
  try {
    LoadExperimentText(text, "bad.yaml");
    ADD_FAILURE() << "no error for:\n" << text;
  } catch (const aquasim::InputError& e) {
    EXPECT_EQ(e.where().file, "bad.yaml");
    EXPECT_EQ(e.where().line, expected.line) << e.what();
    EXPECT_EQ(e.where().column, expected.column) << e.what();
    EXPECT_EQ(e.key_path(), expected.key) << e.what();
    EXPECT_NE(e.message().find(expected.fragment), std::string::npos) << e.what();
  }
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ExperimentLoader, AcceptsTheValidFile) {
  const LoadedExperiment loaded = LoadExperimentText(kValid, "good.yaml");
  EXPECT_EQ(StopTicks(loaded.config), 10000);
  EXPECT_EQ(TicksPerSample(loaded.config), 10);
}

TEST(ExperimentLoader, ReportsEveryErrorOfAFileInOrder) {
  // Three bad keys in three places: all three, in the file's order, each
  // with its own place; the first is the error's own place.
  std::string text = Replace(kValid, "    error_gain: 150", "    error_gain: -1\n    gian: 2");
  text = Replace(text, "[0.25, 0.5]", "[0.25, x]");
  text = Replace(text, "  time: 10", "  time: -3");
  try {
    LoadExperimentText(text, "bad.yaml");
    ADD_FAILURE() << "no error";
  } catch (const aquasim::InputErrors& e) {
    ASSERT_EQ(e.errors().size(), 4u) << e.what();
    const std::vector<std::pair<int, std::string>> expected = {{4, "model.driver.error_gain"},
                                                               {5, "model.driver.gian"},
                                                               {8, "command.moves_rev[1]"},
                                                               {10, "stop.time"}};
    for (std::size_t i = 0; i < expected.size(); ++i) {
      EXPECT_EQ(e.errors()[i].where().line, expected[i].first) << e.what();
      EXPECT_EQ(e.errors()[i].key_path(), expected[i].second) << e.what();
    }
    EXPECT_EQ(e.key_path(), "model.driver.error_gain");
    EXPECT_NE(std::string(e.what()).find("bad.yaml:10:"), std::string::npos) << e.what();
  }
  // One error alone is still an InputError of its own, not a list.
  try {
    LoadExperimentText(Replace(kValid, "  time: 10", "  time: -3"), "bad.yaml");
    ADD_FAILURE() << "no error";
  } catch (const aquasim::InputErrors& e) {
    ADD_FAILURE() << "one error as a list: " << e.what();
  } catch (const aquasim::InputError& e) {
    EXPECT_EQ(e.key_path(), "stop.time");
  }
}

TEST(ExperimentLoader, ReportsAtMostTheLimitOfErrors) {
  std::string text = "model:\n  type: joint_actuator\n  driver:\n";
  for (int i = 0; i < 30; ++i) text += "    bad_key_" + std::to_string(i) + ": 1\n";
  text += "command: {type: move_list, moves_rev: [0.25]}\nstop: {time: 1}\n";
  try {
    LoadExperimentText(text, "bad.yaml");
    ADD_FAILURE() << "no error";
  } catch (const aquasim::InputErrors& e) {
    EXPECT_EQ(e.errors().size(), aquasim::kMaxInputErrors);
  }
}

TEST(ExperimentLoader, UnknownKeyWithDidYouMean) {
  ExpectError(Replace(kValid, "    error_gain", "    eror_gain"),
              {4, 5, "model.driver.eror_gain", "did you mean 'error_gain'?"});
  ExpectError(std::string(kValid) + "sweeep: {}\n", {10, 1, "sweeep", "unknown key 'sweeep'"});
}

TEST(ExperimentLoader, WrongType) {
  ExpectError(Replace(kValid, "error_gain: 150", "error_gain: high"),
              {4, 17, "model.driver.error_gain", "expected a number, got 'high'"});
  ExpectError(Replace(kValid, "error_gain: 150", "error_gain: \"150\""),
              {4, 17, "model.driver.error_gain", "quoted string"});
  ExpectError(Replace(kValid, "  driver:\n    error_gain: 150\n", "  driver: 5\n"),
              {3, 11, "model.driver", "expected a mapping"});
  ExpectError(Replace(kValid, "[0.25, 0.5]", "[0.25, half]"),
              {7, 21, "command.moves_rev[1]", "expected a number"});
}

TEST(ExperimentLoader, ValueOutOfRangeOrNotFinite) {
  ExpectError(Replace(kValid, "error_gain: 150", "error_gain: -1"),
              {4, 17, "model.driver.error_gain", "out of range: must be >= 0"});
  ExpectError(Replace(kValid, "error_gain: 150", "error_gain: .nan"),
              {4, 17, "model.driver.error_gain", "finite"});
  ExpectError(Replace(kValid, "time: 10", "time: 0"), {9, 9, "stop.time", "must be > 0"});
}

TEST(ExperimentLoader, MissingRequiredKey) {
  ExpectError(Replace(kValid, "stop:\n  time: 10\n", "stop:\n  at_completion: true\n"),
              {9, 3, "stop.time", "missing required key 'time'"});
  ExpectError(Replace(kValid, "  type: move_list\n", ""),
              {6, 3, "command.type", "missing required key 'type'"});
  ExpectError(Replace(kValid, "stop:\n  time: 10\n", ""),
              {1, 1, "stop", "missing required key 'stop'"});
}

TEST(ExperimentLoader, UnknownTypeOfAVariant) {
  ExpectError(Replace(kValid, "type: move_list", "type: move_lst"),
              {6, 9, "command.type", "did you mean 'move_list'?"});
}

TEST(ExperimentLoader, DuplicateKey) {
  ExpectError(
      Replace(kValid, "    error_gain: 150\n", "    error_gain: 150\n    error_gain: 120\n"),
      {5, 5, "model.driver.error_gain", "duplicate key"});
}

TEST(ExperimentLoader, YamlSyntaxError) {
  ExpectError(Replace(kValid, "[0.25, 0.5]", "[0.25, 0.5"), {8, 5, "", "YAML syntax error"});
}

TEST(ExperimentLoader, ChecksAcrossKeys) {
  // Not on the control grid.
  ExpectError(std::string(kValid) + "output:\n  sample_period: 0.0025\n",
              {11, 3, "output.sample_period", "whole number of control periods"});
  // A model validate() failure points at its key.
  ExpectError(Replace(kValid, "  driver:\n", "  motor: {brush_drop_max: 10}\n  driver:\n"),
              {3, 11, "model.motor.brush_drop_max", "brush drop would exceed"});
  // A signal the model does not have.
  ExpectError(std::string(kValid) + "output:\n  signals: [motor_speed, joint_sped]\n",
              {11, 26, "output.signals[1]", "did you mean 'joint_speed'?"});
  // Open loop cannot complete.
  ExpectError(Replace(Replace(kValid, "type: move_list\n  moves_rev: [0.25, 0.5]",
                              "type: open_loop\n  source_voltage: 75"),
                      "  time: 10\n", "  time: 10\n  at_completion: true\n"),
              {10, 3, "stop.at_completion", "never completes"});
}

TEST(ExperimentLoader, EveryShippedExperimentLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(AQUASIM_SOURCE_DIR) / "experiments")) {
    if (entry.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(LoadExperiment(entry.path().string())) << entry.path();
    ++count;
  }
  EXPECT_GE(count, 2);
}

}  // namespace
}  // namespace aquasim::config
