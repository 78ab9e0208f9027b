// Did-you-mean matching and the resolved-text round trip of the reader and
// writer archives.
#include "config/yaml_reader.h"

#include <gtest/gtest.h>

#include "config/experiment_loader.h"

namespace aquasim::config {
namespace {

TEST(EditDistance, CountsInsertionsDeletionsSubstitutions) {
  EXPECT_EQ(EditDistance("driver", "driver"), 0u);
  EXPECT_EQ(EditDistance("drivr", "driver"), 1u);
  EXPECT_EQ(EditDistance("gain", "gains"), 1u);
  EXPECT_EQ(EditDistance("kitten", "sitting"), 3u);
  EXPECT_EQ(EditDistance("", "abc"), 3u);
  EXPECT_EQ(EditDistance("gird", "grid"), 1u);  // a swap is one edit
}

TEST(ClosestMatch, SuggestsOnlyCloseWords) {
  const std::vector<std::string> keys{"motor", "gear", "load", "driver", "control_period"};
  EXPECT_EQ(ClosestMatch("moter", keys), "motor");
  EXPECT_EQ(ClosestMatch("control_perod", keys), "control_period");
  EXPECT_EQ(ClosestMatch("xyzzy", keys), "");
}

TEST(ResolvedText, ReadsBackToTheSameExperiment) {
  const std::string text =
      "model: {type: joint_actuator, driver: {error_gain: 120}, gear: "
      "{viscous_reflection: listing}}\n"
      "command: {type: move_list, moves_rev: [0.25, -1]}\n"
      "stop: {time: 2}\n";
  const LoadedExperiment first = LoadExperimentText(text, "first.yaml");
  const LoadedExperiment second = LoadExperimentText(first.resolved_text, "second.yaml");
  EXPECT_EQ(second.resolved_text, first.resolved_text);
  const auto& model = std::get<JointActuatorModel>(second.config.model);
  EXPECT_EQ(model.driver.error_gain, 120.0);
  EXPECT_EQ(model.motor.back_emf_constant, 0.255);  // default filled in
  EXPECT_EQ(model.gear.viscous_reflection, joint_actuator::ViscousReflection::kListing);
  // Every double survives the text form bit for bit.
  EXPECT_EQ(model.driver.fv_gain, joint_actuator::DriverParams{}.fv_gain);
  // The name defaults to the file name.
  EXPECT_EQ(first.config.name, "first");
}

}  // namespace
}  // namespace aquasim::config
