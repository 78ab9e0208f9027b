// `aquasim run`: load an experiment, simulate it, write the results file.
#include <filesystem>
#include <iostream>

#include "cli/commands.h"
#include "common/errors.h"
#include "common/hash.h"
#include "config/experiment_loader.h"
#include "io/results_writer.h"
#include "runner/run_experiment.h"

namespace aquasim::cli {
namespace {

struct RunOptions {
  std::string experiment;
  std::string output;
  bool quiet = false;
};

int Run(const RunOptions& options, const std::string& command_line) {
  // Everything about the input is checked before any file is created.
  const config::LoadedExperiment loaded = config::LoadExperiment(options.experiment);
  const config::ExperimentConfig& config = loaded.config;
  const std::filesystem::path output(options.output);
  const std::filesystem::path directory =
      output.has_parent_path() ? output.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) {
    throw IoError("cannot write '" + options.output + "': directory '" + directory.string() +
                  "' does not exist");
  }
  if (std::filesystem::is_directory(output, error)) {
    throw IoError("cannot write '" + options.output + "': it is a directory");
  }

  io::ResultsHeader header;
  header.experiment_name = config.name;
  header.source_path = loaded.source_path;
  header.source_text = loaded.source_text;
  header.resolved_text = loaded.resolved_text;
  header.command_line = command_line;
  header.channels = runner::RecordedChannels(config);
  header.run_count = 1;
  header.max_samples = runner::MaxSamples(config);
  header.sample_period = config.output.sample_period;
  header.compression = config.output.compression;
  io::ResultsWriter writer(options.output, header);

  const sim::RunResult result = runner::RunExperiment(config);
  const std::string id = HexId(Fnv1a64(loaded.resolved_text));
  writer.WriteRun(0, id, result);
  writer.Commit();

  const bool ok = result.status == sim::RunStatus::kOk;
  if (!options.quiet || !ok) {
    std::cerr << config.name << ": run 0 (" << id << ") " << sim::StatusName(result.status);
    if (!result.message.empty()) std::cerr << ": " << result.message;
    std::cerr << "\n";
  }
  if (!options.quiet) {
    std::cerr << config.name << ": " << result.samples << " samples of " << header.channels.size()
              << " signals, t = 0.." << result.end_time << " s, " << result.stats.steps
              << " steps in " << result.wall_time << " s -> " << options.output << "\n";
  }
  return ok ? kExitOk : kExitRunsFailed;
}

}  // namespace

void AddRunCommand(CLI::App& app, int& exit_code, const std::string& command_line) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run =
      app.add_subcommand("run",
                         "Run an experiment and write its results (HDF5).\n\n"
                         "The experiment file is checked completely first; on any error nothing\n"
                         "is written and the exit code is 2. Results go to a temporary file next\n"
                         "to OUTPUT that is renamed over OUTPUT only when complete.\n\n"
                         "  aquasim run experiments/thesis/fig6_5b.yaml -o fig6_5b.h5\n\n"
                         "Exit codes: 0 the run is ok, 1 it failed or did not complete\n"
                         "(see `aquasim info OUTPUT`), 2 bad input, 3 I/O error.");
  run->add_option("experiment", options->experiment, "experiment file (YAML)")->required();
  run->add_option("-o,--output", options->output, "results file to write (HDF5)")->required();
  run->add_flag("-q,--quiet", options->quiet, "print only failures");
  run->callback([options, &exit_code, command_line] { exit_code = Run(*options, command_line); });
}

}  // namespace aquasim::cli
