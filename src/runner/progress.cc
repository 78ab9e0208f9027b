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

Progress::Progress(std::string label, std::uint64_t total, bool quiet, double log_interval)
    : label_(std::move(label)),
      total_(total),
      quiet_(quiet),
      terminal_(::isatty(STDERR_FILENO) == 1),
      interval_(terminal_ ? 0.2 : log_interval),
      start_(std::chrono::steady_clock::now()),
      last_print_(start_) {}

void Progress::RunDone(sim::RunStatus status) {
  ++done_;
  if (status == sim::RunStatus::kFailed) ++failed_;
  if (status == sim::RunStatus::kIncomplete) ++incomplete_;
  in_flight_ = 0.0;
  if (done_ < total_) MaybePrint();
}

void Progress::InFlight(double fraction) {
  in_flight_ = fraction;
  MaybePrint();
}

void Progress::MaybePrint() {
  if (quiet_) return;
  const auto now = std::chrono::steady_clock::now();
  // A terminal line is refreshed often; a log line every interval.
  if (std::chrono::duration<double>(now - last_print_).count() >= interval_) Print(false);
}

void Progress::Finish(bool stopped) {
  // A short single run says nothing; a sweep, or a run that showed its
  // progress, ends with the summary.
  stopped_ = stopped;
  if (!quiet_ && (total_ > 1 || printed_)) Print(true);
}

void Progress::Print(bool final) {
  printed_ = true;
  last_print_ = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(last_print_ - start_).count();
  const double done = static_cast<double>(done_) + (final ? 0.0 : in_flight_);
  const double rate = elapsed > 0.0 ? done / elapsed : 0.0;
  const double eta = rate > 0.0 ? (static_cast<double>(total_) - done) / rate : -1.0;
  char line[320];
  std::snprintf(line, sizeof(line),
                "%s: %llu/%llu runs (%.*f%%), %.1f runs/s, %s %s, %llu failed, %llu incomplete",
                label_.c_str(), static_cast<unsigned long long>(done_),
                static_cast<unsigned long long>(total_), total_ == 1 ? 1 : 0,
                total_ > 0 ? 100.0 * done / static_cast<double>(total_) : 100.0, rate,
                final ? (stopped_ ? "stopped after" : "took") : "ETA",
                Duration(final ? elapsed : eta).c_str(), static_cast<unsigned long long>(failed_),
                static_cast<unsigned long long>(incomplete_));
  if (terminal_) {
    std::fprintf(stderr, "\r\033[K%s%s", line, final ? "\n" : "");
  } else {
    std::fprintf(stderr, "%s\n", line);
  }
  std::fflush(stderr);
}

}  // namespace aquasim::runner
