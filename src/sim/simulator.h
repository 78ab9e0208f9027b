// The simulation loop shared by every model and integrator: controller ticks
// at the control period, integration between ticks, samples on a uniform
// grid, stop conditions and the run's status.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "integrators/integrator.h"
#include "sim/hybrid_model.h"
#include "sim/metrics.h"

namespace aquasim::sim {

enum class RunStatus { kOk, kFailed, kIncomplete };
const char* StatusName(RunStatus status);

// Watches one run from another thread: how far it is, and a request to stop
// it. The run reads `stop` at every tick and, once it is set, ends at that
// tick with `RunResult::stopped`.
struct RunMonitor {
  std::atomic<bool> stop{false};
  std::atomic<long long> ticks_done{0};   // updated every few hundred ticks
  std::atomic<long long> ticks_total{0};  // of the run in progress, 0 between runs
};

struct SimulationSettings {
  long long ticks = 0;              // control periods to simulate
  bool stop_at_completion = false;  // end at the tick the command completes
  long long sample_every = 1;       // ticks between samples
  RunMonitor* monitor = nullptr;    // optional
};

struct RunResult {
  RunStatus status = RunStatus::kOk;
  std::string message;                       // why, when not ok
  double end_time = 0.0;                     // last simulated time [s]
  std::size_t samples = 0;                   // samples recorded
  std::vector<std::vector<double>> columns;  // one per selected channel
  std::vector<Event> events;
  RunMetrics metrics;
  integrators::IntegratorStats stats;
  double wall_time = 0.0;  // [s]
  bool stopped = false;    // ended early by RunMonitor::stop (status incomplete)
};

// Runs `model` from its initial state. `channels` selects, by index into
// model.Channels(), the outputs to record.
RunResult Simulate(HybridModel& model, integrators::Integrator& integrator,
                   const SimulationSettings& settings, const std::vector<int>& channels);

}  // namespace aquasim::sim
