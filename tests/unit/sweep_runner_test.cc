// The parallel runner delivers every run, in index order, with results
// bit-identical to a single-threaded run.
#include "runner/sweep_runner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>

namespace aquasim::runner {
namespace {

const char* const kSweep =
    "model: {type: joint_actuator}\n"
    "command: {type: move_list, moves_rev: [0.25, -0.25], move_timeout: 5}\n"
    "stop: {time: 12}\n"
    "sweep:\n"
    "  grid:\n"
    "    model.driver.velocity_gain: [3, 5, 7]\n"
    "    model.driver.current_gain: [0, 0.5, 6]\n";  // 6: unstable, times out

std::vector<io::RunRecord> RunAll(const config::Experiment& e, int jobs) {
  const RunRanges indices = RunRanges::Interval(0, e.RunCount());
  std::vector<io::RunRecord> records;
  RunSweep(e, indices, jobs, [&](io::RunRecord&& r) { records.push_back(std::move(r)); });
  return records;
}

bool SameBits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

TEST(RunSweep, ParallelRunsAreBitIdenticalAndInOrder) {
  const config::Experiment e = config::Experiment::LoadText(kSweep, "sweep.yaml");
  const auto serial = RunAll(e, 1);
  ASSERT_EQ(serial.size(), 9u);
  for (const int jobs : {2, 3, 8}) {
    const auto parallel = RunAll(e, jobs);
    ASSERT_EQ(parallel.size(), serial.size());
    for (std::size_t i = 0; i < serial.size(); ++i) {
      const auto& a = serial[i];
      const auto& b = parallel[i];
      EXPECT_EQ(b.index, i);
      EXPECT_EQ(a.id, b.id);
      EXPECT_EQ(a.result.status, b.result.status);
      EXPECT_EQ(a.result.message, b.result.message);
      EXPECT_EQ(a.result.stats.steps, b.result.stats.steps);
      ASSERT_EQ(a.result.columns.size(), b.result.columns.size());
      for (std::size_t c = 0; c < a.result.columns.size(); ++c) {
        EXPECT_TRUE(SameBits(a.result.columns[c], b.result.columns[c])) << "run " << i;
      }
      EXPECT_TRUE(SameBits(a.result.metrics.run, b.result.metrics.run)) << "run " << i;
      EXPECT_EQ(a.result.events.size(), b.result.events.size());
    }
  }
  // The unstable current gain fails its runs; the others complete.
  for (const auto& r : serial) {
    const bool unstable = r.swept_values[1] == "6";
    EXPECT_EQ(r.result.status, unstable ? sim::RunStatus::kFailed : sim::RunStatus::kOk)
        << r.swept_values[0] << " " << r.swept_values[1] << ": " << r.result.message;
  }
}

TEST(RunSweep, AStopEndsItAfterTheRunsStartedWithAnInOrderPrefix) {
  // 60 runs: more than the writer's window (4 threads + 4) lets start ahead.
  const std::string sweep =
      "model: {type: joint_actuator}\n"
      "command: {type: move_list, moves_rev: [0.05], move_timeout: 5}\n"
      "stop: {time: 1}\n"
      "sweep:\n"
      "  grid:\n"
      "    model.driver.error_gain: {linspace: [100, 250, 60]}\n";
  const config::Experiment e = config::Experiment::LoadText(sweep, "sweep.yaml");
  const RunRanges indices = RunRanges::Interval(0, e.RunCount());
  for (const int jobs : {1, 2, 4}) {
    std::vector<std::uint64_t> written;
    std::atomic<std::size_t> count{0};  // read by the workers' stop polls
    const SweepCounts counts = RunSweep(
        e, indices, jobs,
        [&](io::RunRecord&& r) {
          written.push_back(r.index);
          ++count;
        },
        {}, [&] { return count.load() >= 3; });
    // An in-order prefix is written (runs in flight are stopped and not
    // written); no more start after the stop than the window and the
    // threads allow.
    EXPECT_TRUE(counts.stopped) << jobs << " threads";
    EXPECT_EQ(counts.runs, written.size());
    ASSERT_GE(written.size(), 3u);
    EXPECT_LE(written.size(), 3u + (4u * jobs + 4u) + jobs);
    for (std::size_t i = 0; i < written.size(); ++i) EXPECT_EQ(written[i], i);
  }
  // A stop asked before anything starts runs nothing.
  std::size_t calls = 0;
  const SweepCounts none = RunSweep(
      e, indices, 2, [&](io::RunRecord&&) { ++calls; }, {}, [] { return true; });
  EXPECT_TRUE(none.stopped);
  EXPECT_EQ(calls, 0u);
}

TEST(RunSweep, AStopEndsTheRunsInFlightAtTheirNextTickUnwritten) {
  // Three runs of 10^8 ticks (minutes each): a stop after 0.2 s ends them
  // within a second, writes none of them and reports the stop.
  const config::Experiment e = config::Experiment::LoadText(
      "model: {type: joint_actuator, control_period: 1.0e-6}\n"
      "command: {type: move_list, moves_rev: [1]}\n"
      "stop: {time: 100}\noutput: {sample_period: 1}\n"
      "sweep:\n  grid:\n    model.driver.error_gain: [100, 150, 200]\n",
      "long.yaml");
  const auto started = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  std::size_t written = 0;
  double largest_in_flight = 0.0;
  SweepCallbacks callbacks;
  callbacks.write = [&](io::RunRecord&&) { ++written; };
  callbacks.stop = [&] { return elapsed() > 0.2; };
  callbacks.in_flight = [&](double f) { largest_in_flight = std::max(largest_in_flight, f); };
  const SweepCounts counts = RunSweep(e, RunRanges::Interval(0, 3), 2, callbacks);
  EXPECT_LT(elapsed(), 1.5);
  EXPECT_TRUE(counts.stopped);
  EXPECT_EQ(written, 0u);
  EXPECT_EQ(counts.runs, 0u);
  // Two runs in flight, each a small part done: the progress saw them.
  EXPECT_GT(largest_in_flight, 0.0);
  EXPECT_LT(largest_in_flight, 2.0);
}

}  // namespace
}  // namespace aquasim::runner
