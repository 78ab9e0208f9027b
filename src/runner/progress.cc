// Sweep progress display (see progress.h).
#include "runner/progress.h"

#include <unistd.h>

namespace aquasim::runner {
namespace {

std::string Duration(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e7) return "?";
  const long long s = static_cast<long long>(seconds + 0.5);
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof(buffer), "%lld:%02lld:%02lld", s / 3600, (s / 60) % 60, s % 60);
  } else {
    std::snprintf(buffer, sizeof(buffer), "%lld:%02lld", s / 60, s % 60);
  }
  return buffer;
}

}  // namespace

Progress::Progress(std::string label, std::uint64_t total, bool quiet)
    : label_(std::move(label)),
      total_(total),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void Progress::RunDone(bool failed) {
  ++done_;
  if (failed) ++failed_;
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  // A terminal line is refreshed often; a log line every 5 s.
  if (since >= (terminal_ ? 0.2 : 5.0) && done_ < total_) Print(false);
}

void Progress::Finish() {
  if (!quiet_) Print(true);
}

void Progress::Print(bool final) {
  last_print_ = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(last_print_ - start_).count();
  const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  const double eta = rate > 0.0 ? static_cast<double>(total_ - done_) / rate : -1.0;
  char line[256];
  std::snprintf(
      line, sizeof(line), "%s: %llu/%llu runs (%.0f%%), %.1f runs/s, %s %s, %llu failed",
      label_.c_str(), static_cast<unsigned long long>(done_),
      static_cast<unsigned long long>(total_),
      total_ > 0 ? 100.0 * static_cast<double>(done_) / static_cast<double>(total_) : 100.0, rate,
      final ? "took" : "ETA", Duration(final ? elapsed : eta).c_str(),
      static_cast<unsigned long long>(failed_));
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s%s", line, final ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

}  // namespace aquasim::runner
