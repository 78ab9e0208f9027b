// Runs an experiment's search (one per run of its sweep) in rounds: each
// round gathers the next points of every search still going, runs them on
// the worker pool as ordinary runs (numbered in order: round, search,
// point — the same whatever the thread count), checkpoints them as one
// batch in the journal, and reports their metrics back to the searches.
// A resumed search replays its rounds from the kept runs without running
// them again. The output holds every run and the search tables.
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "config/experiment_loader.h"
#include "io/results_writer.h"
#include "runner/run_journal.h"
#include "search/search.h"

namespace aquasim::runner {

struct SearchRunSettings {
  int jobs = 1;
  ResumeMode resume = ResumeMode::kRefuse;
  bool quiet = false;
  std::function<bool()> stop;                        // polled: a signal asked to stop
  std::function<void(const io::RunRecord&)> on_run;  // each finished run (reports)
  std::function<void(io::RunRecord&)> prepare;       // on the worker (encoding)
};

struct SearchRunOutcome {
  std::uint64_t runs = 0;  // in the output (or kept, when interrupted)
  std::uint64_t ok = 0;
  std::uint64_t failed = 0;
  std::uint64_t incomplete = 0;
  std::uint64_t reused = 0;  // runs taken from the journal instead of run
  bool interrupted = false;
  std::vector<search::SearchAnswer> answers;  // one per search
};

// The header is the output's (its run counts are set here).
SearchRunOutcome RunSearches(const config::Experiment& experiment, io::ResultsHeader header,
                             const std::string& output_path, const SearchRunSettings& settings,
                             std::ostream& notes);

}  // namespace aquasim::runner
