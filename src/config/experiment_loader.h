// Loads an experiment file: YAML parse, strict reading into ExperimentConfig,
// then the checks that need more than one key (model validate(), sampling
// on the control grid, signals the model has). Every error is an InputError
// with file:line:column and key path; nothing is run or written.
#pragma once

#include <string>

#include "config/experiment_config.h"

namespace aquasim::config {

struct LoadedExperiment {
  ExperimentConfig config;
  std::string source_path;    // as given
  std::string source_text;    // the file as read
  std::string resolved_text;  // every key with its value (YAML)
};

// Reads and checks `path`.
LoadedExperiment LoadExperiment(const std::string& path);
// Same for text already in memory; `label` names it in messages.
LoadedExperiment LoadExperimentText(const std::string& text, const std::string& label);

// Control ticks until stop.time and ticks per sample (checked by the loader).
long long StopTicks(const ExperimentConfig& config);
long long TicksPerSample(const ExperimentConfig& config);
double ControlPeriod(const ExperimentConfig& config);

}  // namespace aquasim::config
