// `aquasim run`: load an experiment, run its sweep on all cores, write the
// results file (and, on request, a Make dependency file).
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <thread>

#include "cli/commands.h"
#include "cli/load_flags.h"
#include "cli/run_search.h"
#include "common/errors.h"
#include "config/experiment_loader.h"
#include "io/output_paths.h"
#include "io/results_merge.h"
#include "io/results_writer.h"
#include "runner/interrupt.h"
#include "runner/output_lock.h"
#include "runner/progress.h"
#include "runner/results_header.h"
#include "runner/run_journal.h"
#include "runner/shard.h"
#include "runner/sweep_runner.h"

namespace aquasim::cli {
namespace {

struct RunOptions {
  std::string experiment;
  std::string output;
  LoadFlags load;
  int jobs = 0;
  std::string depfile;
  bool depfile_given = false;  // (an empty --depfile is an error, not "none")
  bool quiet = false;
  std::string shard;
  bool shard_given = false;
  bool allow_empty_shard = false;  // a shard beyond the runs writes an empty file
  bool resume = false;
  bool resume_or_restart = false;
  bool no_checkpoint = false;
  std::uint64_t checkpoint_every = 0;
  double progress_every = 5.0;  // [s] between progress lines in logs
};

// A path as Make reads it in a rule: spaces, '#' and ':' escaped with a
// backslash, '$' doubled, and in a target (`target`) also '%', which would
// make the rule a pattern rule.
std::string MakeEscape(const std::string& path, bool target) {
  std::string escaped;
  for (const char c : path) {
    if (c == ' ' || c == '#' || c == ':' || (target && c == '%')) escaped += '\\';
    if (c == '$') escaped += '$';
    escaped += c;
  }
  return escaped;
}

// "OUTPUT: FILE..." plus an empty rule per file (like gcc -MP), so a
// deleted base file does not break the build; written via rename.
void WriteDepfile(const std::string& depfile, const std::string& output,
                  const std::vector<std::string>& files) {
  for (const std::string& path : files) {
    if (path.find('\n') != std::string::npos) {
      throw IoError("cannot write the dependency file '" + depfile + "': the file name '" + path +
                    "' holds a line break, which Make cannot read");
    }
  }
  std::string text = MakeEscape(output, true) + ":";
  for (const auto& file : files) text += " " + MakeEscape(file, false);
  text += "\n";
  for (const auto& file : files) text += "\n" + MakeEscape(file, true) + ":\n";
  io::WriteFileAtomically(depfile, text, "the dependency file");
}

// What a run did, for the summary line and the exit code.
struct RunOutcome {
  std::uint64_t runs = 0;
  std::uint64_t ok = 0;
  std::uint64_t failed = 0;
  std::uint64_t incomplete = 0;
  bool interrupted = false;
  std::uint64_t kept = 0;    // runs kept for --resume after an interrupt
  std::uint64_t warned = 0;  // of the runs, those with warnings
};

// Everything one invocation shares: the experiment, its header, the
// encoder the workers use, and how failures are reported.
struct RunContext {
  const RunOptions& options;
  const config::Experiment& experiment;
  io::ResultsHeader header;
  RunRange range;
  int jobs = 1;
  std::string output_path;   // where OUTPUT is written (a link's target)
  std::string depfile_path;  // likewise for --depfile, or empty
};

bool StopRequested() { return runner::InterruptGuard::Received() != 0; }

// A run that failed or warns is said (also with --quiet); a single ok run
// too, unless quiet.
void ReportRun(const RunContext& context, const io::RunRecord& record, bool single) {
  const bool ok = record.result.status == sim::RunStatus::kOk;
  const bool warns = !record.result.metrics.warnings.empty();
  if (ok && !warns && (!single || context.options.quiet)) return;
  std::cerr << RunReportLine(context.experiment.name(), record);
}

// Runs `indices` and hands each finished run to `store` (in index order).
runner::SweepCounts RunIndices(const RunContext& context, const RunRanges& indices,
                               const std::function<void(io::RunRecord&&)>& store) {
  const io::RunEncoder encoder(context.header);
  runner::Progress progress(context.experiment.name(), indices.size(), context.options.quiet,
                            context.options.progress_every);
  const bool single = context.range.size() == 1;
  runner::SweepCallbacks callbacks;
  callbacks.write = [&](io::RunRecord&& record) {
    ReportRun(context, record, single);
    const sim::RunStatus status = record.result.status;
    store(std::move(record));
    progress.RunDone(status);
  };
  callbacks.prepare = [&encoder](io::RunRecord& record) { encoder.Encode(record); };
  callbacks.stop = StopRequested;
  callbacks.in_flight = [&](double fraction) { progress.InFlight(fraction); };
  const runner::SweepCounts counts =
      runner::RunSweep(context.experiment, indices, context.jobs, callbacks);
  progress.Finish(counts.stopped);
  return counts;
}

// --no-checkpoint: straight into the output's temporary file.
RunOutcome RunDirect(const RunContext& context, const RunRanges& indices) {
  const runner::OutputLock lock(context.output_path);
  io::ResultsWriter writer(context.output_path, context.header);
  const runner::SweepCounts counts =
      RunIndices(context, indices, [&](io::RunRecord&& record) { writer.WriteRun(record); });
  RunOutcome outcome{counts.runs,    counts.ok, counts.failed, counts.incomplete,
                     counts.stopped, 0,         counts.warned};
  if (!counts.stopped) writer.Commit();
  return outcome;
}

// The checkpoint batches of a run: consecutive runs into one file each,
// committed into the journal when full. Their size adapts so that one
// takes a few seconds (a kill loses at most the batch in progress) unless
// fixed by --checkpoint-every.
class CheckpointBatches {
 public:
  CheckpointBatches(const RunContext& context, runner::RunJournal& journal,
                    const RunRanges& remaining)
      : context_(context),
        journal_(journal),
        remaining_(remaining),
        fixed_(context.options.checkpoint_every > 0),
        batch_size_(fixed_ ? context.options.checkpoint_every : 16) {}

  // `record` into its batch; a full batch is committed, except the last
  // one of a run whose output is streamed (`Abandon` drops it).
  void Store(io::RunRecord&& record) {
    if (!batch_) Open(record.index);
    batch_->WriteRun(record);
    ++stored_;
    const bool last = stored_ == remaining_.size();
    if (batch_->rows_written() == batch_runs_ && !(last && streamed_)) Commit();
  }
  // Commits a batch cut short by a stop.
  void Finish() {
    if (batch_) Commit();
  }
  // The output is written next to the batches: the last one need not be.
  void StreamOutput() { streamed_ = true; }
  // Drops the batch in progress (its runs are in the streamed output).
  void Abandon() { batch_.reset(); }
  // Whether runs `range` fit the first batch (which then becomes the output).
  bool OneBatch(const RunRange& range) const { return range.size() <= batch_size_; }

 private:
  // At most batch_size runs, and only consecutive indices.
  void Open(std::uint64_t first) {
    io::ResultsHeader header = context_.header;
    header.run_count =
        std::min<std::uint64_t>(batch_size_, remaining_.EndOfRangeHolding(first) - first);
    path_ = journal_.BatchPath(first);
    batch_ = std::make_unique<io::ResultsWriter>(path_, header);
    batch_runs_ = header.run_count;
    started_ = std::chrono::steady_clock::now();
  }
  void Commit() {
    batch_->Commit();
    batch_.reset();
    journal_.Add(path_);
    if (fixed_) return;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    // Short batches grow towards ~3 s by the rate just measured (at most
    // 8-fold, so one slow run in a fast first batch cannot balloon it);
    // each costs the writer a file's creation, checksums and check.
    if (seconds < 2.0) {
      const double factor = std::clamp(3.0 / std::max(seconds, 1e-3), 2.0, 8.0);
      batch_size_ = std::min<std::uint64_t>(
          65536, static_cast<std::uint64_t>(static_cast<double>(batch_size_) * factor));
    }
    if (seconds > 20.0 && batch_size_ > 1) batch_size_ /= 2;
  }

  const RunContext& context_;
  runner::RunJournal& journal_;
  const RunRanges& remaining_;
  const bool fixed_;
  std::uint64_t batch_size_;
  std::unique_ptr<io::ResultsWriter> batch_;
  std::string path_;
  std::size_t batch_runs_ = 0;
  std::chrono::steady_clock::time_point started_;
  std::uint64_t stored_ = 0;  // runs stored so far
  bool streamed_ = false;
};

runner::ResumeMode ResumeModeOf(const RunOptions& options) {
  if (options.resume_or_restart) return runner::ResumeMode::kResumeOrRestart;
  return options.resume ? runner::ResumeMode::kResume : runner::ResumeMode::kRefuse;
}

// The output from the journal's batches: the one batch renamed, or the
// batches merged (a shard with no runs, more shards than runs, is an empty
// file). False when a stop cut the merge short.
bool BuildOutput(const RunContext& context, const runner::RunJournal& journal) {
  const RunRange range = context.range;
  const std::vector<io::ResultsPart> parts =
      range.size() == 0 ? std::vector<io::ResultsPart>{}
                        : io::PlanMerge(journal.parts(), range.first, range.end);
  if (parts.size() == 1 && parts.front().runs.size() == range.size()) {
    if (std::rename(parts.front().path.c_str(), context.output_path.c_str()) != 0) {
      throw IoError("cannot move the results to '" + context.output_path +
                    "': " + std::strerror(errno));
    }
    return true;
  }
  io::ResultsWriter writer(context.output_path, context.header);
  for (const io::ResultsPart& part : parts) {
    if (!io::CopyRuns(part, writer, StopRequested)) return false;
  }
  writer.Commit();
  return true;
}

// Checkpointed: batches into the journal, then the output from them.
RunOutcome RunCheckpointed(const RunContext& context) {
  const RunRange range = context.range;
  runner::RunJournal journal(context.output_path,
                             runner::JournalManifest(context.experiment.merged_text(),
                                                     context.experiment.model_files_text(),
                                                     context.header.shard, range.first, range.end),
                             ResumeModeOf(context.options), std::cerr);

  // The runs no batch holds yet.
  const RunRanges done = journal.Completed();
  const RunRanges remaining = done.ComplementWithin(range.first, range.end);
  if (!context.options.quiet && !done.empty()) {
    std::cerr << context.experiment.name() << ": resuming: " << done.size() << " of "
              << range.size() << " runs kept from " << journal.directory() << ", "
              << remaining.size() << " to run\n";
  }
  CheckpointBatches batches(context, journal, remaining);
  // A fresh run of more than one batch writes each run into the output as
  // well as into its batch: the output is complete when the last run is
  // in, with no copy of the batches at the end (which took the writer, a
  // single thread, a few milliseconds a run while the workers idled). A
  // resumed run, whose new runs fall between kept ones, and a run of one
  // batch (renamed into place) build the output from the batches.
  std::unique_ptr<io::ResultsWriter> streamed;
  if (done.empty() && !batches.OneBatch(range)) {
    streamed = std::make_unique<io::ResultsWriter>(context.output_path, context.header);
    batches.StreamOutput();
  }
  const runner::SweepCounts counts = RunIndices(context, remaining, [&](io::RunRecord&& record) {
    if (streamed) streamed->WriteRun(record);
    batches.Store(std::move(record));
  });
  if (streamed && !counts.stopped) {
    // Every run is in the output: the batch in progress is not needed (a
    // kill before the output is in place loses its runs, as any kill does).
    batches.Abandon();
    streamed->Commit();
    journal.Remove();
    return RunOutcome{counts.runs, counts.ok, counts.failed, counts.incomplete,
                      false,       0,         counts.warned};
  }
  batches.Finish();

  RunOutcome outcome;
  for (const auto& part : journal.parts()) {
    outcome.runs += part.runs.size();
    outcome.ok += part.statuses.ok;
    outcome.failed += part.statuses.failed;
    outcome.incomplete += part.statuses.incomplete;
    outcome.warned += part.statuses.warned;
  }
  if (counts.stopped || !BuildOutput(context, journal)) {
    outcome.interrupted = true;
    outcome.kept = journal.completed_runs();
    return outcome;
  }
  journal.Remove();
  return outcome;
}

// An experiment with a search: one job (its rounds depend on each other),
// checkpointed a round at a time.
int RunSearch(const RunContext& context, const runner::Shard& shard) {
  const RunOptions& options = context.options;
  const auto refuse = [](const std::string& option, const std::string& why) {
    throw InputError(SourceLocation{option, 0, 0}, "", why);
  };
  if (!shard.whole()) {
    refuse("--shard " + options.shard,
           "a search's rounds depend on each other's results: it runs as one job (--shard "
           "splits sweeps; a sweep around the search runs its searches in parallel)");
  }
  if (options.no_checkpoint) {
    refuse("--no-checkpoint", "a search checkpoints every round (that is how --resume goes on)");
  }
  if (options.checkpoint_every > 0) {
    refuse("--checkpoint-every", "a search checkpoints every round, whatever its size");
  }
  const SearchRunRequest request{options.output, context.output_path, context.jobs, options.quiet,
                                 ResumeModeOf(options)};
  const int code = RunSearchExperiment(context.experiment, context.header, request);
  if ((code == kExitOk || code == kExitRunsFailed) && options.depfile_given) {
    WriteDepfile(context.depfile_path, options.output, context.experiment.files());
  }
  return code;
}

// A shard beyond the sweep's runs: refused unless asked for (a cluster
// array of a fixed size over a smaller sweep), and then said: the file will
// hold no runs.
void RefuseOrNoteEmptyShard(const RunContext& context, const runner::Shard& shard) {
  const RunOptions& options = context.options;
  const config::Experiment& experiment = context.experiment;
  if (context.range.size() != 0 || experiment.RunCount() == 0) return;
  const std::string what = "shard " + shard.Text() + " of a " +
                           std::to_string(experiment.RunCount()) +
                           "-run sweep holds no runs (more shards than runs)";
  if (!options.allow_empty_shard) {
    throw InputError(SourceLocation{"--shard " + options.shard, 0, 0}, "",
                     what + ": use at most " + std::to_string(experiment.RunCount()) +
                         " shards, or --allow-empty-shard to write an empty results file "
                         "(for a fixed-size cluster array)");
  }
  std::cerr << experiment.name() << ": note: " << what << "; " << options.output
            << " is an empty results file that merges as such\n";
}

// The invocation's one-line summary on stderr: runs, ok, failed,
// incomplete, warned, the output, and the shard's runs.
void PrintRunSummary(const RunContext& context, const runner::Shard& shard,
                     const RunOutcome& outcome) {
  const RunOptions& options = context.options;
  const config::Experiment& experiment = context.experiment;
  std::cerr << experiment.name() << ": " << outcome.runs << " run" << (outcome.runs == 1 ? "" : "s")
            << ", " << outcome.ok << " ok, " << outcome.failed << " failed, " << outcome.incomplete
            << " incomplete"
            << (outcome.warned > 0 ? ", " + std::to_string(outcome.warned) + " with warnings"
                                   : std::string())
            << " -> " << options.output;
  if (!shard.whole()) {
    std::cerr << " (shard " << shard.Text() << ": runs " << context.range.first << "-"
              << (context.range.end == 0 ? 0 : context.range.end - 1) << " of "
              << experiment.RunCount() << ")";
  }
  std::cerr << "\n";
}

int Run(const RunOptions& options, const std::string& command_line) {
  // Everything about the input is checked, every run of the sweep included,
  // before any file is created.
  const int jobs = Threads(options.jobs);
  const config::Experiment experiment =
      config::Experiment::Load(options.experiment, options.load.ToLoadOptions(jobs));
  const runner::Shard shard =
      options.shard_given ? runner::ParseShard(options.shard) : runner::Shard{};
  if ((options.resume || options.resume_or_restart) && options.no_checkpoint) {
    throw InputError(SourceLocation{"--resume", 0, 0}, "",
                     "--resume needs the checkpoints that --no-checkpoint turns off");
  }
  RunContext context{options,
                     experiment,
                     runner::MakeResultsHeader(experiment, command_line),
                     runner::ShardRange(experiment.RunCount(), shard),
                     1,
                     "",
                     ""};
  io::OutputClaims claims(experiment.files());
  context.output_path = claims.Claim("--output", options.output);
  if (options.depfile_given) context.depfile_path = claims.Claim("--depfile", options.depfile);
  context.header.run_count = context.range.size();
  if (!shard.whole()) context.header.shard = shard.Text();
  context.jobs = jobs;
  if (experiment.search()) return RunSearch(context, shard);
  RefuseOrNoteEmptyShard(context, shard);

  const runner::InterruptGuard interrupts;
  RunOutcome outcome;
  if (options.no_checkpoint) {
    outcome = RunDirect(context, RunRanges::Interval(context.range.first, context.range.end));
  } else {
    outcome = RunCheckpointed(context);
  }
  if (outcome.interrupted) {
    const int signal = runner::InterruptGuard::Received();
    std::cerr << experiment.name() << ": stopped by " << (signal == SIGTERM ? "SIGTERM" : "SIGINT");
    if (options.no_checkpoint) {
      std::cerr << "; nothing kept (--no-checkpoint), " << options.output << " untouched\n";
    } else {
      std::cerr << "; " << outcome.kept << " of " << context.range.size() << " runs kept in "
                << io::SiblingPath(context.output_path, "", ".partial")
                << " (runs in flight were stopped and are run again); run again with --resume "
                   "to finish\n";
    }
    return runner::InterruptGuard::ExitCode();
  }
  if (options.depfile_given) {
    WriteDepfile(context.depfile_path, options.output, experiment.files());
  }

  if (!options.quiet) PrintRunSummary(context, shard, outcome);
  return outcome.ok == outcome.runs ? kExitOk : kExitRunsFailed;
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
      "Finished runs are checkpointed in batches under OUTPUT.partial/; OUTPUT\n"
      "appears (renamed into place) only when complete, so a kill at any moment\n"
      "leaves OUTPUT as it was. After a kill, --resume runs only the missing\n"
      "runs and gives the same file. SIGINT/SIGTERM stop the runs in flight at\n"
      "their next tick, keep the checkpoints of finished runs and exit 130/143\n"
      "(a second signal stops at once).\n\n"
      "OUTPUT and --depfile must be regular files (or not exist yet), and never\n"
      "a file the experiment reads; through a symbolic link the link's target is\n"
      "written. Runs of more than 10^8 control ticks need --allow-long.\n\n"
      "--shard K/N runs the K-th of N contiguous blocks of the sweep (for job\n"
      "arrays); `aquasim merge` joins the shards' files into the unsharded file.\n\n"
      "  aquasim run experiments/thesis/fig6_5b.yaml -o fig6_5b.h5\n"
      "  aquasim run experiments/thesis/fig6_3.yaml -o fig6_3.h5 -j 2\n"
      "  aquasim run fig.yaml -o out.h5 --set model.driver.error_gain=120\n"
      "  aquasim run fig.yaml -o results/fig.h5 --depfile results/fig.d   # for Make\n"
      "  aquasim run study.yaml -o part-3.h5 --shard 3/8 --resume\n\n"
      "Exit codes: 0 every run ok, 1 some run failed or did not complete (the file\n"
      "is written; `aquasim info OUTPUT` says why), 2 bad input or usage, 3 a file\n"
      "could not be read or written (the experiment missing, disk full), 130/143\n"
      "stopped by SIGINT/SIGTERM (checkpoints kept).");
  run->add_option("experiment", options->experiment, "experiment file (YAML)")->required();
  run->add_option("-o,--output", options->output, "results file to write (HDF5)")->required();
  run->add_option("-j,--jobs", options->jobs, "worker threads (default: all cores)")
      ->check(CLI::Range(1, 4096));
  AddLoadFlags(*run, options->load);
  run->add_option("--progress-every", options->progress_every,
                  "seconds between progress lines when stderr is not a terminal (default 5)")
      ->check(CLI::Range(0.01, 86400.0));
  CLI::Option* depfile =
      run->add_option("--depfile", options->depfile,
                      "write a Make dependency line: OUTPUT depends on every file read");
  run->add_flag("-q,--quiet", options->quiet, "print only failures");
  CLI::Option* shard =
      run->add_option("--shard", options->shard,
                      "run only shard K of N (K/N, 1-based): a contiguous block of the runs");
  run->add_flag("--allow-empty-shard", options->allow_empty_shard,
                "with more shards than runs, write an empty results file for a shard beyond "
                "the runs instead of refusing it (a fixed-size cluster array; it merges)");
  run->add_flag("--resume", options->resume,
                "keep the checkpoints of an interrupted run of this OUTPUT and run the rest");
  run->add_flag("--resume-or-restart", options->resume_or_restart,
                "like --resume, but discard checkpoints of another experiment instead of "
                "refusing them (for Make rules)");
  run->add_option("--checkpoint-every", options->checkpoint_every,
                  "runs per checkpoint batch (default: adapts so a batch takes a few seconds)")
      ->check(CLI::Range(std::uint64_t{1}, std::uint64_t{1} << 30));
  run->add_flag("--no-checkpoint", options->no_checkpoint,
                "write OUTPUT directly, without checkpoints (a kill loses the whole run)");
  run->callback([options, depfile, shard, &exit_code, command_line] {
    options->depfile_given = depfile->count() > 0;
    options->shard_given = shard->count() > 0;
    exit_code = Run(*options, command_line);
  });
}

}  // namespace aquasim::cli
