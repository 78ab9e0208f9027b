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

// Samples per run at most (the stop time on the sample grid).
std::size_t MaxSamples(const config::ExperimentConfig& config);

// Runs the experiment once (it must have passed the loader's checks).
sim::RunResult RunExperiment(const config::ExperimentConfig& config);

}  // namespace aquasim::runner
