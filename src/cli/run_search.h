// `aquasim run` of an experiment with a `search` section: the rounds of its
// searches (runner/search_runner.h), the per-run reports and the answers
// on stderr, and the exit code (0: every search found its answer).
#pragma once

#include <string>

#include "config/experiment_loader.h"
#include "io/results_writer.h"
#include "runner/run_journal.h"

namespace aquasim::cli {

struct SearchRunRequest {
  std::string output;       // as given (for messages)
  std::string output_path;  // where it is written
  int jobs = 1;
  bool quiet = false;
  runner::ResumeMode resume = runner::ResumeMode::kRefuse;
};

// "NAME: run I (ID) STATUS[: MESSAGE]", the line reporting a run on stderr.
std::string RunReportLine(const std::string& experiment, const io::RunRecord& record);

// Returns the exit code (130/143 after a signal, checkpoints kept).
int RunSearchExperiment(const config::Experiment& experiment, const io::ResultsHeader& header,
                        const SearchRunRequest& request);

}  // namespace aquasim::cli
