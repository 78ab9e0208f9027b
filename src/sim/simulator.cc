// The simulation loop (see simulator.h).
#include "sim/simulator.h"

#include <chrono>
#include <cmath>
#include <cstdio>

namespace aquasim::sim {
namespace {

// A message naming the first non-finite state component, the step in which
// it went bad and the last good state's time.
std::string NonFiniteMessage(const HybridModel& model, const Eigen::VectorXd& x, double good,
                             double bad) {
  const std::vector<integrators::StateComponent> components = model.StateComponents();
  for (int i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      const auto k = static_cast<std::size_t>(i);
      const std::string name =
          k < components.size() ? components[k].name : "x[" + std::to_string(i) + "]";
      char buffer[200];
      std::snprintf(buffer, sizeof(buffer),
                    "state %s became non-finite (%g) at t = %.6g s (last good state at t = %.6g s)",
                    name.c_str(), x[i], bad, good);
      return buffer;
    }
  }
  return "non-finite state";
}

}  // namespace

const char* StatusName(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kFailed:
      return "failed";
    case RunStatus::kIncomplete:
      return "incomplete";
  }
  return "unknown";
}

namespace {

// A stop asked from outside (a signal) makes tick k > 0 the run's last;
// publishes the ticks done every 256 ticks.
bool StoppedFromOutside(RunMonitor* monitor, long long k, double horizon, RunResult& result) {
  if (monitor == nullptr) return false;
  if ((k & 255) == 0) monitor->ticks_done.store(k, std::memory_order_relaxed);
  if (!monitor->stop.load(std::memory_order_relaxed) || k == 0) return false;
  result.status = RunStatus::kIncomplete;
  result.stopped = true;
  char buffer[96];
  std::snprintf(buffer, sizeof(buffer), "stopped by a signal at t = %g s of %g s", result.end_time,
                horizon);
  result.message = buffer;
  return true;
}

// The stop conditions after the tick k at time t, in order: failure,
// completion, stop time.
bool EndsAtTick(const HybridModel& model, const TickReport& report,
                const SimulationSettings& settings, long long k, double t, RunResult& result) {
  if (report.failure) {
    // The model's reason, with the time it failed at.
    result.status = RunStatus::kFailed;
    char at[48];
    std::snprintf(at, sizeof(at), "at t = %g s: ", t);
    result.message = at + *report.failure;
    return true;
  }
  if (report.complete && settings.stop_at_completion) return true;
  if (k != settings.ticks) return false;
  if (report.complete) return true;
  if (const Command* command = model.command()) {
    result.status = RunStatus::kIncomplete;
    char buffer[64];
    std::snprintf(buffer, sizeof(buffer), "stopped at t = %g s with ", t);
    result.message = buffer + command->Progress();
  }
  return true;
}

// Whether the state at `next` (reached from the good state at t) is fit to
// go on: finite and within the model's energy bound; else the run fails.
bool StateIsSound(const HybridModel& model, const Eigen::VectorXd& x, double t, double next,
                  const std::optional<EnergyGuard>& guard, RunResult& result) {
  if (!x.allFinite()) {
    result.status = RunStatus::kFailed;
    result.end_time = next;
    result.message = NonFiniteMessage(model, x, t, next);
    return false;
  }
  if (!guard) return true;
  const double energy = guard->energy(x);
  if (energy <= guard->bound) return true;
  result.status = RunStatus::kFailed;
  result.end_time = next;
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer),
                "diverged: energy %.4g J at t = %.6g s is above the physical bound %.4g J "
                "(last good state at t = %.6g s; a smaller step or tighter tolerances?)",
                energy, next, guard->bound, t);
  result.message = buffer;
  return false;
}

// Integrates from the tick at t to the next; false when the run failed.
bool AdvanceToNextTick(HybridModel& model, integrators::Integrator& integrator, double t,
                       double next, bool rhs_changed, const std::optional<EnergyGuard>& guard,
                       Eigen::VectorXd& x, RunResult& result) {
  try {
    // The integrator reports the guards it finds crossing; their actions
    // (the mode changes) are taken here.
    integrators::GuardActions actions;
    integrator.Advance(model, t, next, x, result.stats, rhs_changed, actions);
  } catch (const integrators::IntegrationFailure& e) {
    result.status = RunStatus::kFailed;
    result.message = e.what();
    return false;
  }
  model.Project(x);
  return StateIsSound(model, x, t, next, guard, result);
}

// The recorded columns: one per channel asked for, on the sample grid.
void StartColumns(const SimulationSettings& settings, std::size_t channels, RunResult& result) {
  result.columns.resize(channels);
  const long long expected_samples = settings.ticks / settings.sample_every + 1;
  for (auto& column : result.columns) column.reserve(static_cast<std::size_t>(expected_samples));
}

}  // namespace

RunResult Simulate(HybridModel& model, integrators::Integrator& integrator,
                   const SimulationSettings& settings, const std::vector<int>& channels) {
  const auto started = std::chrono::steady_clock::now();
  RunResult result;
  StartColumns(settings, channels.size(), result);
  std::vector<double> outputs(model.Channels().size());
  const double period = model.ControlPeriod();
  Eigen::VectorXd x = model.InitialState();
  const std::optional<EnergyGuard> energy_guard = model.DivergenceGuard(x);
  const std::unique_ptr<MetricsObserver> metrics = model.MakeMetricsObserver();

  long long until_sample = 0;  // ticks to the next sample (no division per tick)
  RunMonitor* const monitor = settings.monitor;
  if (monitor != nullptr) monitor->ticks_total.store(settings.ticks, std::memory_order_relaxed);
  const double horizon = static_cast<double>(settings.ticks) * period;
  for (long long k = 0;; ++k) {
    if (StoppedFromOutside(monitor, k, horizon, result)) break;
    // Times from the tick index, never accumulated.
    const double t = static_cast<double>(k) * period;
    result.end_time = t;
    const std::size_t events_before = result.events.size();
    const TickReport report = model.ControlTick(t, x, result.events);

    // Metrics see every tick; the recording only the sample grid.
    model.Outputs(t, x, outputs.data());
    metrics->OnTick(t, outputs.data(), result.events.data() + events_before,
                    result.events.size() - events_before);
    if (until_sample-- == 0) {
      until_sample = settings.sample_every - 1;
      for (std::size_t c = 0; c < channels.size(); ++c) {
        result.columns[c].push_back(outputs[static_cast<std::size_t>(channels[c])]);
      }
      ++result.samples;
    }
    if (EndsAtTick(model, report, settings, k, t, result)) break;

    // Integrate to the next tick (its time from its index too, so that
    // consecutive intervals meet exactly).
    const double next = static_cast<double>(k + 1) * period;
    if (!AdvanceToNextTick(model, integrator, t, next, report.rhs_changed, energy_guard, x,
                           result)) {
      break;
    }
  }
  if (monitor != nullptr) monitor->ticks_total.store(0, std::memory_order_relaxed);
  result.metrics = metrics->Finish();
  result.wall_time =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace aquasim::sim
