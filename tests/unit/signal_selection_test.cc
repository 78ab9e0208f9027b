// Signal selection by name and glob pattern (config/signal_selection.h):
// the matcher against cases worked by hand, the model's order kept, and the
// loader's messages for a pattern or name that selects nothing.
#include "config/signal_selection.h"

#include <gtest/gtest.h>

#include "common/errors.h"
#include "config/experiment_loader.h"

namespace aquasim::config {
namespace {

TEST(SignalSelection, GlobMatchesLikeAShell) {
  EXPECT_TRUE(SignalPatternMatches("leg*_force_z", "leg1_force_z"));
  EXPECT_TRUE(SignalPatternMatches("leg*_force_z", "leg12_force_z"));
  EXPECT_FALSE(SignalPatternMatches("leg*_force_z", "leg1_force_x"));
  EXPECT_TRUE(SignalPatternMatches("body_*", "body_x"));
  EXPECT_FALSE(SignalPatternMatches("body_*", "xbody_x"));
  EXPECT_TRUE(SignalPatternMatches("*", ""));
  EXPECT_TRUE(SignalPatternMatches("*_*_*", "leg1_force_z"));
  EXPECT_FALSE(SignalPatternMatches("*_*_*_*", "leg1_force_z"));
  EXPECT_TRUE(SignalPatternMatches("leg?_theta?", "leg3_theta2"));
  EXPECT_FALSE(SignalPatternMatches("leg?_theta?", "leg3_theta"));
  EXPECT_TRUE(SignalPatternMatches("a*b*c", "aXbYbZc"));  // backtracking past a first 'b'
  EXPECT_FALSE(SignalPatternMatches("a*b*c", "aXbYbZ"));
  EXPECT_TRUE(SignalPatternMatches("height", "height"));
  EXPECT_FALSE(SignalPatternMatches("height", "heights"));
}

TEST(SignalSelection, KeepsTheModelsOrderAndEveryMatchOnce) {
  const std::vector<std::string> names = {"body_x", "height", "leg1_force_z", "leg2_force_z",
                                          "body_z"};
  EXPECT_EQ(SelectSignals({}, names), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(SelectSignals({"leg*_force_z", "body_*"}, names),
            (std::vector<std::size_t>{0, 2, 3, 4}));
  EXPECT_EQ(SelectSignals({"height", "*"}, names), (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(SelectSignals({"leg2_force_z", "height"}, names), (std::vector<std::size_t>{1, 3}));
}

TEST(SignalSelection, AnEntryThatSelectsNothingIsNamed) {
  const std::vector<std::string> names = {"height", "leg1_force_z"};
  EXPECT_FALSE(SelectionProblemOf({"height", "leg*"}, names));
  const auto pattern = SelectionProblemOf({"height", "leg*_forse_z"}, names);
  ASSERT_TRUE(pattern);
  EXPECT_EQ(pattern->entry, 1u);
  EXPECT_NE(pattern->message.find("the pattern 'leg*_forse_z' matches no signal"),
            std::string::npos);
  EXPECT_NE(pattern->message.find("This model records: height, leg1_force_z"), std::string::npos);
  const auto name = SelectionProblemOf({"heigth"}, names);
  ASSERT_TRUE(name);
  EXPECT_NE(name->message.find("unknown signal 'heigth'; did you mean 'height'?"),
            std::string::npos);
}

TEST(SignalSelection, TheLoaderPointsAtThePattern) {
  const std::string text =
      "model:\n"
      "  type: hexapod\n"
      "stop:\n"
      "  time: 1\n"
      "output:\n"
      "  signals: [height, 'leg*_torque9']\n";
  try {
    LoadExperimentText(text, "bad.yaml");
    ADD_FAILURE() << "a pattern that matches nothing was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 6);
    EXPECT_EQ(e.where().column, 21);  // the quote that opens the pattern
    EXPECT_EQ(e.key_path(), "output.signals[1]");
  }
}

}  // namespace
}  // namespace aquasim::config
