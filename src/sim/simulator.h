// The simulation loop shared by every model and integrator: controller ticks
// at the control period, integration between ticks, samples on a uniform
// grid, stop conditions and the run's status.
#pragma once

#include <string>
#include <vector>

#include "integrators/integrator.h"
#include "sim/hybrid_model.h"
#include "sim/metrics.h"

namespace aquasim::sim {

enum class RunStatus { kOk, kFailed, kIncomplete };
const char* StatusName(RunStatus status);

struct SimulationSettings {
  long long ticks = 0;              // control periods to simulate
  bool stop_at_completion = false;  // end at the tick the command completes
  long long sample_every = 1;       // ticks between samples
  MetricsSettings metrics;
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
};

// Runs `model` from its initial state. `channels` selects, by index into
// model.Channels(), the outputs to record.
RunResult Simulate(HybridModel& model, integrators::Integrator& integrator,
                   const SimulationSettings& settings, const std::vector<int>& channels);

}  // namespace aquasim::sim
