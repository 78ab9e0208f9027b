// Signal handling for graceful stops (see interrupt.h).
#include "runner/interrupt.h"

#include <unistd.h>

#include <atomic>
#include <csignal>

namespace aquasim::runner {
namespace {

std::atomic<int> received{0};
struct sigaction previous_int;
struct sigaction previous_term;

extern "C" void OnSignal(int signal) {
  int expected = 0;
  if (!received.compare_exchange_strong(expected, signal)) {
    // Second signal: say so (write is async-signal-safe), then stop now by
    // the default action; checkpoint batches already complete are kept.
    static const char kMessage[] =
        "\naquasim: second signal: stopping at once (complete checkpoint batches are kept; "
        "--resume finishes)\n";
    const ssize_t ignored = ::write(STDERR_FILENO, kMessage, sizeof(kMessage) - 1);
    (void)ignored;
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

}  // namespace

static_assert(std::atomic<int>::is_always_lock_free, "signal handler needs a lock-free flag");

InterruptGuard::InterruptGuard() {
  received.store(0);
  struct sigaction action {};
  action.sa_handler = OnSignal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previous_int);
  sigaction(SIGTERM, &action, &previous_term);
}

InterruptGuard::~InterruptGuard() {
  sigaction(SIGINT, &previous_int, nullptr);
  sigaction(SIGTERM, &previous_term, nullptr);
}

int InterruptGuard::Received() { return received.load(); }

int InterruptGuard::ExitCode() { return 128 + received.load(); }

}  // namespace aquasim::runner
