// `aquasim merge`: join results files holding disjoint parts of one sweep
// (the shards of `run --shard`) into the file an unsharded run writes.
#include <iostream>

#include "cli/commands.h"
#include "common/errors.h"
#include "config/experiment_loader.h"
#include "io/output_paths.h"
#include "io/results_merge.h"
#include "runner/interrupt.h"
#include "runner/output_lock.h"
#include "runner/results_header.h"
#include "runner/run_journal.h"

namespace aquasim::cli {
namespace {

struct MergeOptions {
  std::vector<std::string> inputs;
  std::string output;
  bool quiet = false;
};

int Merge(const MergeOptions& options, const std::string& command_line) {
  const std::string output = io::OutputClaims(options.inputs).Claim("--output", options.output);
  std::vector<io::ResultsPart> parts;
  for (const std::string& input : options.inputs) parts.push_back(io::ReadResultsPart(input));
  const io::ResultsIdentity identity = parts.front().identity;
  const std::vector<io::ResultsPart> ordered = io::PlanMerge(parts, 0, identity.total_runs);

  // The header `run` would write, from the experiment the files carry.
  config::LoadOptions load;
  load.allow_large = true;
  load.allow_long = true;
  const config::Experiment experiment =
      config::Experiment::LoadText(identity.merged_text, identity.source_path, load);
  if (experiment.search()) {
    throw InputError(SourceLocation{parts.front().path, 0, 0}, "",
                     "it holds a search, which runs as one job and is never split into shards: "
                     "there is nothing to merge (use the file as it is)");
  }
  if (experiment.RunCount() != identity.total_runs ||
      experiment.LoadRun(0).resolved_text != identity.resolved_text) {
    throw InputError(SourceLocation{parts.front().path, 0, 0}, "",
                     "its experiment does not load back into the same sweep with this aquasim");
  }
  io::ResultsHeader header = runner::MakeResultsHeader(experiment, command_line);
  header.experiment_name = identity.experiment_name;
  header.source_path = identity.source_path;
  header.source_text = identity.source_text;
  header.model_files = identity.model_files;  // what the parts' runs read

  const runner::OutputLock lock(output);
  runner::RemoveStaleTemporaries(output);
  const runner::InterruptGuard interrupts;
  io::ResultsWriter writer(output, header);
  io::StatusCounts statuses;
  for (const io::ResultsPart& part : ordered) {
    if (!io::CopyRuns(part, writer, [] { return runner::InterruptGuard::Received() != 0; })) {
      std::cerr << "aquasim merge: stopped; " << options.output << " untouched\n";
      return runner::InterruptGuard::ExitCode();
    }
    statuses.ok += part.statuses.ok;
    statuses.failed += part.statuses.failed;
    statuses.incomplete += part.statuses.incomplete;
    statuses.warned += part.statuses.warned;
  }
  writer.Commit();
  if (!options.quiet) {
    std::cerr << identity.experiment_name << ": merged " << ordered.size() << " file"
              << (ordered.size() == 1 ? "" : "s") << ", " << identity.total_runs << " runs ("
              << statuses.ok << " ok, " << statuses.failed << " failed, " << statuses.incomplete
              << " incomplete"
              << (statuses.warned > 0 ? ", " + std::to_string(statuses.warned) + " with warnings"
                                      : std::string())
              << ") -> " << options.output << "\n";
  }
  return kExitOk;
}

}  // namespace

void AddMergeCommand(CLI::App& app, int& exit_code, const std::string& command_line) {
  auto options = std::make_shared<MergeOptions>();
  CLI::App* merge =
      app.add_subcommand("merge",
                         "Merge the results files of a sweep's shards into one file.\n\n"
                         "The files must come from the same experiment (and --set values) and the\n"
                         "same aquasim build, and together hold every run of the sweep exactly\n"
                         "once; otherwise the missing or duplicated runs are named and nothing is\n"
                         "written (exit 2). The merged file's datasets are identical to those of\n"
                         "an unsharded run (only the timing of each run differs).\n\n"
                         "  aquasim run study.yaml -o part-1.h5 --shard 1/2\n"
                         "  aquasim run study.yaml -o part-2.h5 --shard 2/2\n"
                         "  aquasim merge part-*.h5 -o study.h5\n\n"
                         "Exit codes: 0 merged, 2 files that do not make one sweep, 3 I/O error\n"
                         "(a file unreadable, foreign, truncated or of a newer layout), 130/143\n"
                         "stopped by SIGINT/SIGTERM (nothing written).");
  merge->add_option("files", options->inputs, "results files of the shards (HDF5)")->required();
  merge->add_option("-o,--output", options->output, "merged results file to write")->required();
  merge->add_flag("-q,--quiet", options->quiet, "print nothing on success");
  merge->callback(
      [options, &exit_code, command_line] { exit_code = Merge(*options, command_line); });
}

}  // namespace aquasim::cli
