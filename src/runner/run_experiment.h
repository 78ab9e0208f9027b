// Turns a loaded experiment into one simulation: builds the model and the
// integrator it names, selects the recorded channels, runs it.
#pragma once

#include <memory>
#include <vector>

#include "config/experiment_config.h"
#include "sim/simulator.h"

namespace aquasim::runner {

// The channels an experiment records, in order, of its model's `layout`.
std::vector<sim::Channel> RecordedChannels(const config::ExperimentConfig& config,
                                           const sim::ModelLayout& layout);

// Runs the experiment once (it must have passed the loader's checks), its
// model built with `layout` (the loader's: config::LoadedRun::layout);
// `monitor`, if given, watches it and can stop it (sim::RunMonitor).
sim::RunResult RunExperiment(const config::ExperimentConfig& config,
                             const std::shared_ptr<const sim::ModelLayout>& layout,
                             sim::RunMonitor* monitor = nullptr);
// The same, the layout learned here (one run alone: a benchmark, a test).
sim::RunResult RunExperiment(const config::ExperimentConfig& config,
                             sim::RunMonitor* monitor = nullptr);

}  // namespace aquasim::runner
