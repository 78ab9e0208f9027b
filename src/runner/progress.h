// Progress of a sweep on stderr: a self-updating line when stderr is a
// terminal (done/total, runs/s, ETA, failures so far); plain lines at most
// every few seconds otherwise (readable in Make and batch logs); nothing
// when quiet.
#pragma once

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>

namespace aquasim::runner {

class Progress {
 public:
  Progress(std::string label, std::uint64_t total, bool quiet);
  // A run finished; `failed` when its status is not ok.
  void RunDone(bool failed);
  // Ends the progress display with a summary line.
  void Finish();

 private:
  void Print(bool final);

  std::string label_;
  std::uint64_t total_;
  bool quiet_;
  bool terminal_;
  std::uint64_t done_ = 0;
  std::uint64_t failed_ = 0;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_print_;
};

}  // namespace aquasim::runner
