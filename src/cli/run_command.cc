// `aquasim run`: load an experiment, run its sweep on all cores, write the
// results file (and, on request, a Make dependency file).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli/commands.h"
#include "common/errors.h"
#include "config/experiment_loader.h"
#include "io/results_writer.h"
#include "runner/progress.h"
#include "runner/run_experiment.h"
#include "runner/sweep_runner.h"

namespace aquasim::cli {
namespace {

struct RunOptions {
  std::string experiment;
  std::string output;
  std::vector<std::string> sets;
  int jobs = 0;
  bool allow_large = false;
  std::string depfile;
  bool quiet = false;
};

// Make escapes spaces in prerequisites with a backslash.
std::string MakeEscape(const std::string& path) {
  std::string escaped;
  for (const char c : path) {
    if (c == ' ' || c == '#') escaped += '\\';
    if (c == '$') escaped += '$';
    escaped += c;
  }
  return escaped;
}

// "OUTPUT: FILE..." plus an empty rule per file (like gcc -MP), so a
// deleted base file does not break the build; written via rename.
void WriteDepfile(const std::string& depfile, const std::string& output,
                  const std::vector<std::string>& files) {
  std::string text = MakeEscape(output) + ":";
  for (const auto& file : files) text += " " + MakeEscape(file);
  text += "\n";
  for (const auto& file : files) text += "\n" + MakeEscape(file) + ":\n";
  const std::string temp = depfile + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    if (!out) throw IoError("cannot write the dependency file '" + depfile + "'");
  }
  if (std::rename(temp.c_str(), depfile.c_str()) != 0) {
    std::remove(temp.c_str());
    throw IoError("cannot write the dependency file '" + depfile + "'");
  }
}

void CheckWritable(const std::string& path) {
  const std::filesystem::path output(path);
  const std::filesystem::path directory =
      output.has_parent_path() ? output.parent_path() : std::filesystem::path(".");
  std::error_code error;
  if (!std::filesystem::is_directory(directory, error)) {
    throw IoError("cannot write '" + path + "': directory '" + directory.string() +
                  "' does not exist");
  }
  if (std::filesystem::is_directory(output, error)) {
    throw IoError("cannot write '" + path + "': it is a directory");
  }
}

int Run(const RunOptions& options, const std::string& command_line) {
  // Everything about the input is checked, every run of the sweep included,
  // before any file is created.
  config::LoadOptions load;
  load.sets = options.sets;
  load.allow_large = options.allow_large;
  const config::Experiment experiment = config::Experiment::Load(options.experiment, load);
  CheckWritable(options.output);
  if (!options.depfile.empty()) CheckWritable(options.depfile);

  const config::ExperimentConfig& first = experiment.first();
  io::ResultsHeader header;
  header.experiment_name = experiment.name();
  header.source_path = experiment.source_path();
  header.source_text = experiment.source_text();
  header.merged_text = experiment.merged_text();
  header.resolved_text = experiment.LoadRun(0).resolved_text;
  header.command_line = command_line;
  header.channels = runner::RecordedChannels(first);
  header.swept_keys = experiment.sweep().keys();
  header.metrics = runner::MetricsLayoutOf(first);
  header.run_count = experiment.RunCount();
  header.max_samples = experiment.max_samples();
  header.sample_period = first.output.sample_period;
  header.compression = first.output.compression;
  io::ResultsWriter writer(options.output, header);

  std::vector<std::uint64_t> indices(experiment.RunCount());
  for (std::uint64_t i = 0; i < indices.size(); ++i) indices[i] = i;
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  runner::Progress progress(experiment.name(), indices.size(), options.quiet);
  const bool single = indices.size() == 1;
  const runner::SweepCounts counts = runner::RunSweep(
      experiment, indices, jobs,
      [&](io::RunRecord&& record) {
        const bool ok = record.result.status == sim::RunStatus::kOk;
        if (!ok || (single && !options.quiet)) {
          std::cerr << experiment.name() << ": run " << record.index << " (" << record.id << ") "
                    << sim::StatusName(record.result.status);
          if (!record.result.message.empty()) std::cerr << ": " << record.result.message;
          std::cerr << "\n";
        }
        writer.WriteRun(record);
        if (!single) progress.RunDone(!ok);
      },
      [&writer](io::RunRecord& record) { writer.Encode(record); });
  writer.Commit();
  if (!options.depfile.empty()) WriteDepfile(options.depfile, options.output, experiment.files());

  if (!single) progress.Finish();
  if (!options.quiet) {
    std::cerr << experiment.name() << ": " << counts.runs << " run" << (single ? "" : "s") << ", "
              << counts.ok << " ok, " << counts.failed << " failed, " << counts.incomplete
              << " incomplete -> " << options.output << "\n";
  }
  return counts.ok == counts.runs ? kExitOk : kExitRunsFailed;
}

}  // namespace

void AddRunCommand(CLI::App& app, int& exit_code, const std::string& command_line) {
  auto options = std::make_shared<RunOptions>();
  CLI::App* run = app.add_subcommand(
      "run",
      "Run an experiment (every run of its sweep) and write the results (HDF5).\n\n"
      "The experiment file, its extends chain, the --set overrides and every run of\n"
      "the sweep are checked first; on any error nothing is written and the exit\n"
      "code is 2. Runs go to all cores (-j); the file is the same whatever -j is.\n"
      "Results go to a temporary file next to OUTPUT that is renamed over OUTPUT\n"
      "only when complete.\n\n"
      "  aquasim run experiments/thesis/fig6_5b.yaml -o fig6_5b.h5\n"
      "  aquasim run experiments/thesis/fig6_3.yaml -o fig6_3.h5 -j 2\n"
      "  aquasim run fig.yaml -o out.h5 --set model.driver.error_gain=120\n"
      "  aquasim run fig.yaml -o results/fig.h5 --depfile results/fig.d   # for Make\n\n"
      "Exit codes: 0 every run ok, 1 some run failed or did not complete (the file\n"
      "is written; `aquasim info OUTPUT` says why), 2 bad input, 3 I/O error.");
  run->add_option("experiment", options->experiment, "experiment file (YAML)")->required();
  run->add_option("-o,--output", options->output, "results file to write (HDF5)")->required();
  run->add_option("-j,--jobs", options->jobs, "worker threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  run->add_option("--set", options->sets,
                  "override a key for every run: key.path=value (YAML value), repeatable");
  run->add_flag("--allow-large", options->allow_large, "allow sweeps of more than 1000000 runs");
  run->add_option("--depfile", options->depfile,
                  "write a Make dependency line: OUTPUT depends on every file read");
  run->add_flag("-q,--quiet", options->quiet, "print only failures");
  run->callback([options, &exit_code, command_line] { exit_code = Run(*options, command_line); });
}

}  // namespace aquasim::cli
