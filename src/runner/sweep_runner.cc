// Thread pool with in-order delivery (see sweep_runner.h).
#include "runner/sweep_runner.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "runner/run_experiment.h"

namespace aquasim::runner {

SweepCounts RunSweep(const config::Experiment& experiment, const RunRanges& runs, int jobs,
                     const std::function<void(io::RunRecord&&)>& write,
                     const std::function<void(io::RunRecord&)>& prepare,
                     const std::function<bool()>& stop) {
  const std::size_t total = runs.size();
  const std::size_t workers =
      std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(jobs), total));
  // Finished runs waiting for the writer: at most `window` positions ahead.
  const std::size_t window = 4 * workers + 4;

  std::mutex mutex;
  std::condition_variable ready;     // a run finished
  std::condition_variable advanced;  // the writer moved on
  std::map<std::size_t, io::RunRecord> finished;
  std::size_t next_to_write = 0;
  std::size_t next_to_start = 0;  // runs started; frozen once `stopping`
  // Where position next_to_start is in `runs`: range and offset.
  std::size_t range = 0;
  std::uint64_t offset = 0;
  bool stopping = false;
  std::exception_ptr error;
  // Under `mutex`: has a stop been asked for?
  const auto stop_asked = [&] {
    if (!stopping && stop && stop()) stopping = true;
    return stopping;
  };

  const auto work = [&] {
    while (true) {
      std::size_t position = 0;
      std::uint64_t index = 0;
      {
        std::unique_lock<std::mutex> lock(mutex);
        if (stop_asked() || error || next_to_start >= total) return;
        position = next_to_start++;
        index = runs.ranges()[range].first + offset;
        if (++offset == runs.ranges()[range].size()) {
          ++range;
          offset = 0;
        }
        advanced.wait(lock, [&] { return position < next_to_write + window || error; });
        if (error) return;
      }
      io::RunRecord record;
      try {
        const config::LoadedRun run = experiment.LoadRun(index);
        record.index = index;
        record.id = run.id;
        record.seed = run.seed;
        record.swept_values = run.swept_values;
        record.result = RunExperiment(run.config);
        if (prepare) prepare(record);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        ready.notify_all();
        advanced.notify_all();
        return;
      }
      const std::lock_guard<std::mutex> lock(mutex);
      finished.emplace(position, std::move(record));
      ready.notify_all();
    }
  };

  std::vector<std::thread> pool;
  for (std::size_t w = 0; w < workers; ++w) pool.emplace_back(work);

  SweepCounts counts;
  try {
    for (; next_to_write < total;) {
      io::RunRecord record;
      {
        std::unique_lock<std::mutex> lock(mutex);
        // Ends when every run started is written after a stop.
        const auto done = [&] { return stop_asked() && next_to_write == next_to_start; };
        while (finished.count(next_to_write) == 0 && !error && !done()) {
          ready.wait_for(lock, std::chrono::milliseconds(100));
        }
        if (error) break;
        if (finished.count(next_to_write) == 0) {
          counts.stopped = true;
          break;
        }
        auto node = finished.extract(next_to_write);
        record = std::move(node.mapped());
      }
      const sim::RunStatus status = record.result.status;
      write(std::move(record));
      ++counts.runs;
      if (status == sim::RunStatus::kOk) ++counts.ok;
      if (status == sim::RunStatus::kFailed) ++counts.failed;
      if (status == sim::RunStatus::kIncomplete) ++counts.incomplete;
      {
        const std::lock_guard<std::mutex> lock(mutex);
        ++next_to_write;
      }
      advanced.notify_all();
    }
  } catch (...) {
    const std::lock_guard<std::mutex> lock(mutex);
    if (!error) error = std::current_exception();
    advanced.notify_all();
  }
  for (std::thread& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
  return counts;
}

}  // namespace aquasim::runner
