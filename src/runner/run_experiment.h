// Turns a loaded experiment into one simulation: builds the model and the
// integrator it names, selects the recorded channels, runs it.
#pragma once

#include <memory>
#include <vector>

#include "config/experiment_config.h"
#include "sim/simulator.h"

namespace aquasim::runner {

// The channels an experiment records, in order.
std::vector<sim::Channel> RecordedChannels(const config::ExperimentConfig& config);

// The metrics an experiment's model reports.
const sim::MetricsLayout& MetricsLayoutOf(const config::ExperimentConfig& config);

// Runs the experiment once (it must have passed the loader's checks);
// `monitor`, if given, watches it and can stop it (sim::RunMonitor).
sim::RunResult RunExperiment(const config::ExperimentConfig& config,
                             sim::RunMonitor* monitor = nullptr);

}  // namespace aquasim::runner
