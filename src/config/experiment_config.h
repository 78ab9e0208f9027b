// The experiment file's structure: plain structs with in-class defaults and
// one Visit declaration each, from which the strict reader, the JSON schema
// (schemas/experiment.schema.json), the resolved text stored with results
// and the key reference in docs/experiment-format.md all derive.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "config/search_config.h"
#include "config/sweep_config.h"
#include "integrators/cvode_integrator.h"
#include "integrators/explicit_euler.h"
#include "integrators/semi_implicit_euler.h"
#include "models/hexapod/hexapod_params.h"
#include "models/joint_actuator/joint_actuator_params.h"
#include "models/joint_actuator/joint_commands.h"
#include "sim/hybrid_model.h"
#include "sim/metrics.h"
#include "sim/model_layout.h"

namespace aquasim::config {

struct ExperimentConfig;

// Each model alternative also says what it records, what it measures, its
// tick, and builds its simulation model (config/model_traits.cc).
// Each model also owns the experiment's `command` section (the file keeps it
// at the top level), says whether a command must or must not be there and
// whether its runs can complete.
// The experiment's `command` section: the joint actuator's; the hexapod
// takes none, but a run's resolved text still holds its default section,
// as results layout 1 has it.
struct JointCommandSection {
  joint_actuator::JointCommand command;

  template <class A>
  void VisitCommand(A& a) {
    a.Variant("command", command,
              {.doc = "what drives the joint actuator (required for it; the hexapod takes none)"});
  }
};

// A kind of run a model records and measures differently, for the signal
// reference (docs/signals.md): its title, what it is, its layout, and the
// earlier kind (of the same model's list) it is described against (what it
// adds), or -1.
struct DocumentedLayout {
  std::string title, intro;
  std::shared_ptr<const sim::ModelLayout> layout;
  int base = -1;
};

struct JointActuatorModel : joint_actuator::JointActuatorParams, JointCommandSection {
  static constexpr const char* kType = "joint_actuator";
  static constexpr const char* kDoc =
      "the thesis's DC-servo joint actuator on the bench (Chapter IV, "
      "Appendix A; docs/model.md, Joint actuator)";
  // Why the experiment's command section is wrong for this model, or "".
  static std::string CommandProblem(bool has_command) {
    return has_command ? "" : "missing required key 'command' (the joint actuator needs one)";
  }
  // Why its runs cannot stop at completion, or "".
  std::string CompletionProblem() const {
    return std::holds_alternative<joint_actuator::OpenLoopCommand>(command)
               ? "an open_loop command never completes; remove at_completion"
               : "";
  }
  // What it records and measures (sim/model_layout.h), and what decides
  // that (equal keys, equal layouts).
  std::shared_ptr<const sim::ModelLayout> Layout() const;
  std::string LayoutKey() const { return kType; }
  // Its kinds of runs, for the signal reference.
  static std::vector<DocumentedLayout> DocumentedLayouts();
  // Why semi_implicit_euler cannot step it, or "".
  static std::string SemiImplicitProblem() {
    return "the joint actuator's state has no velocities apart from a configuration (its "
           "listing steps it with explicit Euler): use euler, explicit_euler or cvode";
  }
  double Period() const { return control_period; }
  // Its model, built with the layout Layout() gave.
  std::unique_ptr<sim::HybridModel> Build(
      const ExperimentConfig& experiment,
      const std::shared_ptr<const sim::ModelLayout>& layout) const;
};

struct HexapodModel : hexapod::HexapodParams, JointCommandSection {
  static constexpr const char* kType = "hexapod";
  static constexpr const char* kDoc =
      "the Aquarobot hexapod: drop tests, and with servo joints trajectories and walking "
      "gaits over flat or uneven ground (Chapter V, Appendix D, Chapter VII; docs/model.md, "
      "Hexapod)";
  static std::string CommandProblem(bool has_command) {
    return has_command ? "the hexapod drop test takes no command; remove this section" : "";
  }
  std::string CompletionProblem() const {
    return "a drop test never completes; remove at_completion";
  }
  // The servo joints add their per-joint signals and metrics, a gait its
  // own (hexapod_layout.h).
  std::shared_ptr<const sim::ModelLayout> Layout() const;
  std::string LayoutKey() const;
  // Its kinds of runs, for the signal reference: the spring-damper drop
  // test, and what servos, their rotors and a gait add.
  static std::vector<DocumentedLayout> DocumentedLayouts();
  // Why semi_implicit_euler cannot step it, or "".
  std::string SemiImplicitProblem() const {
    if (leg_forces != hexapod::LegForces::kContinuous) return "";
    return "with leg_forces: continuous the contacts change between steps and the state is "
           "stepped whole: use leg_forces held or held_implicit, or euler, explicit_euler or "
           "cvode";
  }
  double Period() const { return update_period; }
  std::unique_ptr<sim::HybridModel> Build(
      const ExperimentConfig& experiment,
      const std::shared_ptr<const sim::ModelLayout>& layout) const;
};

using ModelConfig = std::variant<JointActuatorModel, HexapodModel>;
using IntegratorConfig =
    std::variant<integrators::EulerConfig, integrators::CvodeConfig,
                 integrators::ExplicitEulerConfig, integrators::SemiImplicitEulerConfig>;

struct StopConfig {
  double time = 0.0;
  bool at_completion = false;

  template <class A>
  void Visit(A& a) {
    a.Number("time", time,
             {.doc = "simulated time at which the run stops; a command not "
                     "complete by then leaves the run 'incomplete'",
              .unit = "s",
              .required = true,
              .min = 0.0,
              .max = 1e7,
              .min_exclusive = true});
    a.Boolean("at_completion", at_completion,
              {.doc = "stop as soon as the command completes (not for "
                      "open_loop, which never completes)"});
  }
};

// How a run's stop time and samples fall on its control ticks.
struct TimeGridConfig {
  enum class Rounding { kExact, kNearest };
  Rounding rounding = Rounding::kNearest;

  template <class A>
  void Visit(A& a) {
    a.Choice("rounding", rounding, {{Rounding::kExact, "exact"}, {Rounding::kNearest, "nearest"}},
             {.doc = "nearest: a run stops on the tick nearest to stop.time and samples every "
                     "round(sample_period / period) ticks (at least 1), so the periods need not "
                     "divide them; each run's own sample times are recorded as the signal "
                     "`time`. exact: as without the section"});
  }
};

// How the signal datasets store their samples (optional, so that files
// without it keep their resolved text and run ids).
struct StorageConfig {
  enum class Samples { kFloat64, kFloat32 };
  Samples samples = Samples::kFloat64;

  template <class A>
  void Visit(A& a) {
    a.Choice("samples", samples, {{Samples::kFloat64, "float64"}, {Samples::kFloat32, "float32"}},
             {.doc = "float32: each sample rounded to the nearest single-precision value "
                     "(about 7 significant digits, relative error at most 6e-8), half the "
                     "size before compression; readers see float32 datasets (h5py and "
                     "numpy read them unchanged). The metrics and events are computed from "
                     "the full-precision run either way"});
  }
};

struct OutputConfig {
  double sample_period = 0.01;
  std::vector<std::string> signals;
  int compression = 1;
  std::optional<TimeGridConfig> time_grid;
  std::optional<StorageConfig> storage;
  bool Float32Samples() const {
    return storage && storage->samples == StorageConfig::Samples::kFloat32;
  }
  bool NearestTicks() const {
    return time_grid && time_grid->rounding == TimeGridConfig::Rounding::kNearest;
  }

  template <class A>
  void Visit(A& a) {
    a.Number("sample_period", sample_period,
             {.doc = "time between recorded samples; a whole number of "
                     "control periods",
              .unit = "s",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
    a.KeywordList("signals", signals,
                  {.doc = "signals to record, by name or glob pattern (leg*_force_z, "
                          "body_*: * any characters, ? one; quote a pattern that starts "
                          "with * or holds a ?), in the model's order (empty: every signal of the "
                          "model); see docs/experiment-format.md"});
    a.Integer("compression", compression,
              {.doc = "gzip level of the time-series datasets (0: none)", .min = 0, .max = 9});
    a.OptionalSection("time_grid", time_grid,
                      {.doc = "let the stop time and the sample period fall on the nearest "
                              "control tick (a sweep or search over a period: default, none: "
                              "they must be whole numbers of control periods)"});
    a.OptionalSection("storage", storage,
                      {.doc = "how the signal datasets store samples (default, none: float64)"});
  }
};

// Settings of the per-run metrics.
struct MetricsConfig {
  double settling_band = 0.02;
  double height_tolerance = 0.001;

  template <class A>
  void Visit(A& a) {
    a.Number("settling_band", settling_band,
             {.doc = "settling band of a move, a fraction of the move's size: settled once "
                     "the joint stays within target +- band*|move|",
              .min = 0.0,
              .max = 1.0,
              .min_exclusive = true});
    a.Number("height_tolerance", height_tolerance,
             {.doc = "hexapod: settled once the body's height stays within this of its final "
                     "value",
              .unit = "m",
              .min = 0.0,
              .max = 10.0,
              .min_exclusive = true});
  }
};

struct ExperimentConfig {
  std::string name;
  std::string description;
  ModelConfig model;
  IntegratorConfig integrator;
  StopConfig stop;
  OutputConfig output;
  MetricsConfig metrics;

  template <class A>
  void Visit(A& a) {
    a.Extension("extends",
                {.doc = "a base experiment file deep-merged under this one (path relative "
                        "to this file; mappings merge key by key, other values replace)"});
    a.Text("name", name, {.doc = "experiment name (default: the file name without .yaml)"});
    a.Text("description", description, {.doc = "free text"});
    a.Variant("model", model, {.doc = "the model and its parameters", .required = true});
    std::visit([&](auto& chosen) { chosen.VisitCommand(a); }, model);
    a.Variant("integrator", integrator,
              {.doc = "the integrator (default: Euler, 1 step per control "
                      "period)"});
    a.Section("stop", stop, {.doc = "when the run ends", .required = true});
    a.Section("output", output, {.doc = "what is recorded, how often"});
    a.Section("metrics", metrics, {.doc = "how the per-run metrics are measured"});
    a.template Grammar<SweepConfig>(
        "sweep", {.doc = "parameter sweep: cases x zip x grid x random, keys are dotted key "
                         "paths (one run when absent; see docs/experiment-format.md)"});
    a.template Grammar<SearchConfig>(
        "search", {.doc = "a search (bisection to a boundary, or minimisation) instead of "
                          "a fixed list of runs; with a sweep, one search per run of the "
                          "sweep (see docs/searches.md)"});
  }
};

}  // namespace aquasim::config
