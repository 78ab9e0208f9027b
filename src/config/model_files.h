// The files a model reads besides the experiment file (a hexapod's height
// map): found relative to the file that names them (a base's map next to
// the base; a --set value relative to the experiment file), read once per
// process and shared by every run that names them, and their contents'
// digest. They are inputs like the experiment file: the run's id includes
// the digest (a changed file is a different run), --depfile lists them,
// no output may name them, and resume and merge compare their digests.
#pragma once

#include <string>
#include <vector>

#include "config/experiment_config.h"
#include "config/yaml_reader.h"

namespace aquasim::config {

// One file a run read.
struct ModelFile {
  std::string key;     // the key naming it ("model.ground.file")
  std::string named;   // as the resolved experiment names it (relative to its folder)
  std::string path;    // where it was read (relative to the working directory, or absolute)
  std::string digest;  // 16 hex digits of its contents as read
};

// Reads the files `config` names into it and returns them. A relative path
// is resolved from the folder of the file its key was written in (the
// experiment file's for --set), and rewritten relative to the experiment
// file's folder, so that the resolved experiment names the file that was
// read. InputError at the key naming a file that cannot be read.
std::vector<ModelFile> ReadModelFiles(ExperimentConfig& config, const std::string& experiment_path,
                                      const YamlReader& reader);

// The text a run's id adds for its files ("" when there are none).
std::string ModelFilesIdText(const std::vector<ModelFile>& files);

}  // namespace aquasim::config
