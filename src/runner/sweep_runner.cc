// Thread pool with in-order delivery (see sweep_runner.h).
#include "runner/sweep_runner.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <mutex>
#include <thread>

#include "runner/run_experiment.h"

namespace aquasim::runner {
namespace {

// The shared state of one RunSweep call: workers take positions in order,
// the caller's thread writes finished records in order.
class SweepPool {
 public:
  SweepPool(const RunLoader& load, const RunRanges& runs, std::size_t workers,
            const SweepCallbacks& callbacks)
      : load_(load),
        runs_(runs),
        total_(runs.size()),
        window_(4 * workers + 4),
        callbacks_(callbacks),
        monitors_(workers) {}

  // One worker thread's loop.
  void Work(std::size_t worker);
  // The writer's loop, on the calling thread.
  SweepCounts Write();
  // After the threads joined: rethrows a worker's or the writer's error.
  void RethrowError() const {
    if (error_) std::rethrow_exception(error_);
  }
  void Fail(std::exception_ptr error) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (!error_) error_ = std::move(error);
    ready_.notify_all();
    advanced_.notify_all();
  }

 private:
  // Under `mutex_`: the next position and run index to start, or false.
  bool TakeNext(std::unique_lock<std::mutex>& lock, std::size_t& position, std::uint64_t& index);
  // Under `mutex_`: has a stop been asked for? Stops the runs in flight.
  bool StopAsked();
  double InFlightFraction() const;

  const RunLoader& load_;
  const RunRanges& runs_;
  const std::size_t total_;
  const std::size_t window_;  // finished runs waiting: at most this far ahead
  const SweepCallbacks& callbacks_;
  std::deque<sim::RunMonitor> monitors_;  // one per worker

  std::mutex mutex_;
  std::condition_variable ready_;     // a run finished
  std::condition_variable advanced_;  // the writer moved on
  std::map<std::size_t, io::RunRecord> finished_;
  std::size_t next_to_write_ = 0;
  std::size_t next_to_start_ = 0;  // runs started; frozen once `stopping_`
  std::size_t range_ = 0;          // where next_to_start_ is in runs_: range,
  std::uint64_t offset_ = 0;       // and offset in it
  bool stopping_ = false;
  std::exception_ptr error_;
};

bool SweepPool::StopAsked() {
  if (!stopping_ && callbacks_.stop && callbacks_.stop()) {
    stopping_ = true;
    for (sim::RunMonitor& monitor : monitors_) monitor.stop.store(true);
  }
  return stopping_;
}

double SweepPool::InFlightFraction() const {
  double sum = 0.0;
  for (const sim::RunMonitor& monitor : monitors_) {
    const long long total = monitor.ticks_total.load(std::memory_order_relaxed);
    const long long done = monitor.ticks_done.load(std::memory_order_relaxed);
    if (total > 0) sum += std::min(1.0, static_cast<double>(done) / static_cast<double>(total));
  }
  return sum;
}

bool SweepPool::TakeNext(std::unique_lock<std::mutex>& lock, std::size_t& position,
                         std::uint64_t& index) {
  if (StopAsked() || error_ || next_to_start_ >= total_) return false;
  position = next_to_start_++;
  index = runs_.ranges()[range_].first + offset_;
  if (++offset_ == runs_.ranges()[range_].size()) {
    ++range_;
    offset_ = 0;
  }
  advanced_.wait(lock, [&] { return position < next_to_write_ + window_ || error_; });
  return !error_;
}

void SweepPool::Work(std::size_t worker) {
  while (true) {
    std::size_t position = 0;
    std::uint64_t index = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      if (!TakeNext(lock, position, index)) return;
    }
    io::RunRecord record;
    try {
      const config::LoadedRun run = load_(index);
      record.index = index;
      record.id = run.id;
      record.seed = run.seed;
      record.swept_values = run.swept_values;
      record.result = RunExperiment(run.config, run.layout, &monitors_[worker]);
      if (callbacks_.prepare && !record.result.stopped) callbacks_.prepare(record);
    } catch (...) {
      Fail(std::current_exception());
      return;
    }
    const std::lock_guard<std::mutex> lock(mutex_);
    finished_.emplace(position, std::move(record));
    ready_.notify_all();
  }
}

SweepCounts SweepPool::Write() {
  SweepCounts counts;
  try {
    while (next_to_write_ < total_) {
      io::RunRecord record;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        // Ends when every run started is back after a stop.
        const auto done = [&] { return StopAsked() && next_to_write_ == next_to_start_; };
        while (finished_.count(next_to_write_) == 0 && !error_ && !done()) {
          ready_.wait_for(lock, std::chrono::milliseconds(100));
          if (callbacks_.in_flight) callbacks_.in_flight(InFlightFraction());
        }
        if (error_) break;
        const auto found = finished_.find(next_to_write_);
        // A run stopped in flight ends the in-order prefix that is written.
        if (found == finished_.end() || found->second.result.stopped) {
          counts.stopped = true;
          StopAsked();
          break;
        }
        record = std::move(finished_.extract(found).mapped());
      }
      const sim::RunStatus status = record.result.status;
      if (!record.result.metrics.warnings.empty()) ++counts.warned;
      callbacks_.write(std::move(record));
      ++counts.runs;
      if (status == sim::RunStatus::kOk) ++counts.ok;
      if (status == sim::RunStatus::kFailed) ++counts.failed;
      if (status == sim::RunStatus::kIncomplete) ++counts.incomplete;
      {
        const std::lock_guard<std::mutex> lock(mutex_);
        ++next_to_write_;
      }
      advanced_.notify_all();
    }
  } catch (...) {
    Fail(std::current_exception());
  }
  if (counts.stopped) {
    // Let workers still waiting for the window give up.
    const std::lock_guard<std::mutex> lock(mutex_);
    next_to_write_ = total_;
    advanced_.notify_all();
  }
  return counts;
}

}  // namespace

SweepCounts RunSweep(const config::Experiment& experiment, const RunRanges& runs, int jobs,
                     const SweepCallbacks& callbacks) {
  const RunLoader load = [&experiment](std::uint64_t index) { return experiment.LoadRun(index); };
  return RunSweep(load, runs, jobs, callbacks);
}

SweepCounts RunSweep(const RunLoader& load, const RunRanges& runs, int jobs,
                     const SweepCallbacks& callbacks) {
  const std::size_t workers =
      std::max<std::size_t>(1, std::min<std::size_t>(static_cast<std::size_t>(jobs), runs.size()));
  SweepPool pool(load, runs, workers, callbacks);
  std::vector<std::thread> threads;
  for (std::size_t w = 0; w < workers; ++w) threads.emplace_back([&pool, w] { pool.Work(w); });
  const SweepCounts counts = pool.Write();
  for (std::thread& thread : threads) thread.join();
  pool.RethrowError();
  return counts;
}

SweepCounts RunSweep(const config::Experiment& experiment, const RunRanges& runs, int jobs,
                     const std::function<void(io::RunRecord&&)>& write,
                     const std::function<void(io::RunRecord&)>& prepare,
                     const std::function<bool()>& stop) {
  return RunSweep(experiment, runs, jobs, SweepCallbacks{write, prepare, stop, {}});
}

}  // namespace aquasim::runner
