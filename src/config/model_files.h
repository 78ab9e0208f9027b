// The files a model reads besides the experiment file (a hexapod's height
// map): found relative to the experiment file, read once per process and
// shared by every run that names them, and their contents' digest, which
// goes into the runs' ids (a changed file is a different run).
#pragma once

#include <string>

#include "config/experiment_config.h"
#include "config/yaml_reader.h"

namespace aquasim::config {

// Reads the files `config` names into it; returns the digest text ("" when
// there are none). InputError at the key naming a file that cannot be read.
std::string ReadModelFiles(ExperimentConfig& config, const std::string& experiment_path,
                           const YamlReader& reader);

}  // namespace aquasim::config
