// The results-file header of an experiment: what `run` writes before the
// first run and what `merge` rebuilds from a file's merged experiment, so
// that both create identical datasets.
#pragma once

#include <string>

#include "config/experiment_loader.h"
#include "io/results_writer.h"

namespace aquasim::runner {

// Header for a file holding every run of `experiment` (set run_count and
// shard for a part of it).
io::ResultsHeader MakeResultsHeader(const config::Experiment& experiment,
                                    const std::string& command_line);

}  // namespace aquasim::runner
