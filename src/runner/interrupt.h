// Graceful stop on SIGINT and SIGTERM while a sweep runs: the first signal
// only sets a flag (the runner starts no more runs, stops those in flight
// at their next tick without keeping them, keeps what is complete); a
// second one ends the process at once, with a line on stderr (the
// checkpoint journal still holds every batch completed before).
#pragma once

namespace aquasim::runner {

class InterruptGuard {
 public:
  // Installs the handlers; the destructor restores the previous ones.
  InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  ~InterruptGuard();

  // The signal received (SIGINT, SIGTERM), or 0.
  static int Received();
  // 128 + the signal, the shell's convention (130 SIGINT, 143 SIGTERM).
  static int ExitCode();
};

}  // namespace aquasim::runner
