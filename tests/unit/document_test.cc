// Experiment documents: extends chains (deep merge, cycles, missing files,
// errors located in the base file) and --set overrides.
#include "config/document.h"

#include <gtest/gtest.h>

#include "config/experiment_loader.h"

namespace aquasim::config {
namespace {

const std::string kData = std::string(AQUASIM_SOURCE_DIR) + "/tests/data/extends/";

InputError ErrorOf(const std::function<void()>& load) {
  try {
    load();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError({}, "", "");
}

TEST(Extends, DeepMergesTheChildOverItsBase) {
  const Experiment experiment = Experiment::Load(kData + "child.yaml");
  const auto& model = std::get<JointActuatorModel>(experiment.first().model);
  EXPECT_EQ(model.driver.velocity_gain, 3.0);  // the child's
  EXPECT_EQ(model.driver.error_gain, 150.0);   // the base's, kept by the merge
  EXPECT_EQ(experiment.first().stop.time, 4.0);
  ASSERT_EQ(experiment.files().size(), 2u);
  EXPECT_EQ(experiment.files()[1], kData + "base.yaml");
  EXPECT_EQ(experiment.name(), "child");
}

TEST(Extends, AnotherTypeReplacesTheBaseMapping) {
  const Experiment experiment = Experiment::Load(kData + "switch_type.yaml");
  const auto& command = std::get<joint_actuator::OpenLoopCommand>(
      std::get<JointActuatorModel>(experiment.first().model).command);
  EXPECT_EQ(command.source_voltage, 10.0);
}

TEST(Extends, ErrorsInTheBaseNameTheBaseFile) {
  const InputError e = ErrorOf([] { Experiment::Load(kData + "bad_in_base.yaml"); });
  EXPECT_EQ(e.where().file, kData + "bad_base.yaml");
  EXPECT_EQ(e.where().line, 4);
  EXPECT_EQ(e.where().column, 5);
  EXPECT_EQ(e.key_path(), "model.driver.eror_gain");
}

TEST(Extends, CycleIsAnError) {
  const InputError e = ErrorOf([] { Experiment::Load(kData + "cycle_a.yaml"); });
  EXPECT_NE(e.message().find("extends cycle"), std::string::npos) << e.what();
  EXPECT_EQ(e.key_path(), "extends");
}

TEST(Extends, MissingBaseIsAnUnreadableFileAtTheExtendsKey) {
  // A file that cannot be read is an I/O error (exit code 3), still located.
  const UnreadableInput e = [] {
    try {
      Experiment::Load(kData + "missing_base.yaml");
    } catch (const UnreadableInput& error) {
      return error;
    }
    ADD_FAILURE() << "no UnreadableInput";
    return UnreadableInput({}, "", "");
  }();
  EXPECT_EQ(e.where().file, kData + "missing_base.yaml");
  EXPECT_EQ(e.where().line, 1);
  EXPECT_EQ(e.where().column, 10);
  EXPECT_NE(e.message().find("no_such_base.yaml"), std::string::npos) << e.what();
}

TEST(SetArgument, OverridesLikeTheFileAndIsValidatedLikeIt) {
  LoadOptions options;
  options.sets = {"model.driver.error_gain=120", "command.moves_rev=[0.5, -0.5]"};
  const Experiment experiment = Experiment::Load(kData + "base.yaml", options);
  const auto& model = std::get<JointActuatorModel>(experiment.first().model);
  EXPECT_EQ(model.driver.error_gain, 120.0);
  const auto& moves = std::get<joint_actuator::MoveListCommand>(
      std::get<JointActuatorModel>(experiment.first().model).command);
  EXPECT_EQ(moves.moves_rev, (std::vector<double>{0.5, -0.5}));

  options.sets = {"model.driver.eror_gain=1"};
  InputError e = ErrorOf([&] { Experiment::Load(kData + "base.yaml", options); });
  EXPECT_EQ(e.where().file, "--set model.driver.eror_gain=1");
  EXPECT_NE(e.message().find("did you mean 'error_gain'"), std::string::npos) << e.what();

  options.sets = {"model.driver.error_gain=-5"};
  e = ErrorOf([&] { Experiment::Load(kData + "base.yaml", options); });
  EXPECT_EQ(e.key_path(), "model.driver.error_gain");
  EXPECT_NE(e.message().find("out of range"), std::string::npos) << e.what();

  for (const char* bad : {"no_equals", "=3", "model.driver=[", "model..x=1"}) {
    options.sets = {bad};
    e = ErrorOf([&] { Experiment::Load(kData + "base.yaml", options); });
    EXPECT_EQ(e.where().file, std::string("--set ") + bad);
  }
  // A key that holds a value cannot be descended into.
  options.sets = {"stop.time.x=1"};
  e = ErrorOf([&] { Experiment::Load(kData + "base.yaml", options); });
  EXPECT_NE(e.message().find("holds a value"), std::string::npos) << e.what();
}

}  // namespace
}  // namespace aquasim::config
