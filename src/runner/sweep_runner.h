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
  std::uint64_t runs = 0;  // written
  std::uint64_t ok = 0;
  std::uint64_t failed = 0;
  std::uint64_t incomplete = 0;
  std::uint64_t warned = 0;  // runs with warnings (RunMetrics::warnings)
  bool stopped = false;      // `stop` asked to end early
};

struct SweepCallbacks {
  // Receives each finished run, in index order, on the calling thread.
  std::function<void(io::RunRecord&&)> write;
  // Finishes each record on its worker thread (e.g. compresses it); optional.
  std::function<void(io::RunRecord&)> prepare;
  // Polled at least every 100 ms; once it returns true no further run
  // starts, the runs in flight stop at their next tick and are not written
  // (a resumed sweep runs them again), and RunSweep returns with `stopped`
  // set, having written an in-order prefix of the runs. Optional.
  std::function<bool()> stop;
  // Called about every 100 ms with how much of the runs in flight is done
  // (the sum of their fractions of ticks), for progress. Optional.
  std::function<void(double)> in_flight;
};

// Resolves run `index` (called on the worker threads).
using RunLoader = std::function<config::LoadedRun(std::uint64_t)>;

// Runs the runs of `runs` (ascending) with `jobs` threads.
SweepCounts RunSweep(const config::Experiment& experiment, const RunRanges& runs, int jobs,
                     const SweepCallbacks& callbacks);

// The same for runs that `load` resolves (a search's points).
SweepCounts RunSweep(const RunLoader& load, const RunRanges& runs, int jobs,
                     const SweepCallbacks& callbacks);

// The same with positional callbacks (write, prepare, stop).
SweepCounts RunSweep(const config::Experiment& experiment, const RunRanges& runs, int jobs,
                     const std::function<void(io::RunRecord&&)>& write,
                     const std::function<void(io::RunRecord&)>& prepare = {},
                     const std::function<bool()>& stop = {});

}  // namespace aquasim::runner
