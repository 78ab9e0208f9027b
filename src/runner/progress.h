// Progress of a sweep on stderr: a self-updating line when stderr is a
// terminal (done/total, runs/s, ETA, failed and incomplete so far); plain
// lines at most every few seconds otherwise (readable in Make and batch
// logs); nothing when quiet. The runs in flight count with the fraction of
// their ticks done, so one long run shows its progress too (a single-run
// experiment prints only once it has taken longer than one interval).
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

#include "sim/simulator.h"

namespace aquasim::runner {

class Progress {
 public:
  // `log_interval`: seconds between lines when stderr is not a terminal.
  Progress(std::string label, std::uint64_t total, bool quiet, double log_interval = 5.0);
  // A run finished with `status`.
  void RunDone(sim::RunStatus status);
  // The runs in flight have done `fraction` runs' worth of ticks.
  void InFlight(double fraction);
  // Ends the progress display with a summary line (if anything was shown);
  // `stopped`: the sweep was stopped before its end.
  void Finish(bool stopped = false);

 private:
  void MaybePrint();
  void Print(bool final);

  std::string label_;
  std::uint64_t total_;
  bool quiet_;
  bool terminal_;
  double interval_;
  std::uint64_t done_ = 0;
  std::uint64_t failed_ = 0;
  std::uint64_t incomplete_ = 0;
  double in_flight_ = 0.0;
  bool printed_ = false;
  bool stopped_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace aquasim::runner
