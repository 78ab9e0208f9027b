// The fixed-step schemes by name (`integrator.type`): `euler` is each
// model's own (semi-implicit for the hexapod with held leg forces, whose
// state has a mechanical partition; explicit for the rest), and
// `explicit_euler` and `semi_implicit_euler` run every model that has what
// they need: the same results as `euler` where they are its scheme, the
// same statics where they are not, and a refusal naming the key where the
// model cannot be stepped that way.
#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "common/errors.h"
#include "config/experiment_loader.h"
#include "runner/run_experiment.h"

namespace aquasim {
namespace {

sim::RunResult RunText(const std::string& text) {
  const config::Experiment experiment = config::Experiment::LoadText(text, "choice.yaml");
  const config::LoadedRun run = experiment.LoadRun(0);
  return runner::RunExperiment(run.config, run.layout);
}

bool SameBits(const sim::RunResult& a, const sim::RunResult& b) {
  if (a.columns.size() != b.columns.size()) return false;
  for (std::size_t k = 0; k < a.columns.size(); ++k) {
    if (a.columns[k].size() != b.columns[k].size()) return false;
    if (std::memcmp(a.columns[k].data(), b.columns[k].data(),
                    a.columns[k].size() * sizeof(double)) != 0) {
      return false;
    }
  }
  return true;
}

const char* kDrop =
    "model: {type: hexapod, initial: {drop_height: 0.05}}\n"
    "stop: {time: 6}\n"
    "output: {signals: [height, u, w, leg1_force_z]}\n";

TEST(IntegratorChoice, SemiImplicitEulerIsTheHeldHexapodsEulerBitForBit) {
  const sim::RunResult euler =
      RunText(std::string(kDrop) + "integrator: {type: euler, substeps: 2}\n");
  const sim::RunResult named =
      RunText(std::string(kDrop) + "integrator: {type: semi_implicit_euler, substeps: 2}\n");
  ASSERT_EQ(euler.status, sim::RunStatus::kOk) << euler.message;
  EXPECT_TRUE(SameBits(euler, named));
}

TEST(IntegratorChoice, ExplicitEulerIsTheJointActuatorsEulerBitForBit) {
  const std::string actuator =
      "model: {type: joint_actuator}\ncommand: {type: move_list, moves_rev: [0.25]}\n"
      "stop: {time: 4}\n";
  const sim::RunResult euler = RunText(actuator + "integrator: {type: euler, substeps: 3}\n");
  const sim::RunResult named =
      RunText(actuator + "integrator: {type: explicit_euler, substeps: 3}\n");
  ASSERT_EQ(euler.status, sim::RunStatus::kOk) << euler.message;
  EXPECT_TRUE(SameBits(euler, named));
}

// Explicit Euler steps the held hexapod otherwise (positions with the old
// velocities), so its transient differs; the stance it settles in is the
// statics' (the legs' springs against the weight), the same to well under
// the 1 mm settling band whichever scheme found it.
TEST(IntegratorChoice, ExplicitEulerSettlesTheHeldHexapodInTheSameStance) {
  const sim::RunResult semi =
      RunText(std::string(kDrop) + "integrator: {type: euler, substeps: 10}\n");
  const sim::RunResult plain =
      RunText(std::string(kDrop) + "integrator: {type: explicit_euler, substeps: 10}\n");
  ASSERT_EQ(semi.status, sim::RunStatus::kOk) << semi.message;
  ASSERT_EQ(plain.status, sim::RunStatus::kOk) << plain.message;
  EXPECT_FALSE(SameBits(semi, plain));
  const double semi_height = semi.columns[0].back(), plain_height = plain.columns[0].back();
  EXPECT_NEAR(plain_height, semi_height, 1e-5);
}

TEST(IntegratorChoice, SemiImplicitEulerIsRefusedWhereTheStateHasNoPartition) {
  const char* cases[] = {
      "model: {type: joint_actuator}\ncommand: {type: move_list, moves_rev: [0.25]}\n",
      "model: {type: hexapod, leg_forces: continuous}\n",
  };
  for (const char* model : cases) {
    try {
      config::Experiment::LoadText(
          std::string(model) + "stop: {time: 1}\nintegrator: {type: semi_implicit_euler}\n",
          "refused.yaml");
      ADD_FAILURE() << "accepted: " << model;
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("integrator.type"), std::string::npos) << what;
      EXPECT_NE(what.find("semi_implicit_euler"), std::string::npos) << what;
      EXPECT_NE(what.find("refused.yaml:"), std::string::npos) << what;
    }
  }
}

}  // namespace
}  // namespace aquasim
