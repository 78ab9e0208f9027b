// Runs every run of an experiment on a pool of worker threads and hands the
// finished runs to one writer in run-index order. The experiment is shared
// read-only; each worker owns its model, integrator and state. At most a
// bounded window of finished runs waits for the writer, so memory does not
// grow with the number of runs. The output is the same whatever the number
// of threads.
#pragma once

#include <cstdint>
#include <functional>

#include "common/run_ranges.h"
#include "config/experiment_loader.h"
#include "io/results_writer.h"

namespace aquasim::runner {

struct SweepCounts {
  std::uint64_t runs = 0;
  std::uint64_t ok = 0;
  std::uint64_t failed = 0;
  std::uint64_t incomplete = 0;
  bool stopped = false;  // `stop` asked to end early; runs started were finished
};

// Runs the runs of `runs` (ascending) with `jobs` threads; `prepare` (if given)
// finishes each record on its worker thread (e.g. compresses it); `write`
// receives each finished run, in the same order, on the calling thread.
// `stop` (if given) is polled (at least every 100 ms): once it returns true
// no further run starts, the runs already started are finished and
// written, and RunSweep returns with `stopped` set.
SweepCounts RunSweep(const config::Experiment& experiment, const RunRanges& runs, int jobs,
                     const std::function<void(io::RunRecord&&)>& write,
                     const std::function<void(io::RunRecord&)>& prepare = {},
                     const std::function<bool()>& stop = {});

}  // namespace aquasim::runner
