// The experiment document before it is read into structs: the main file with
// its `extends:` chain deep-merged under it (cycles and missing files are
// errors), the command line's --set overrides applied, and the provenance of
// every key (which file, which --set).
#pragma once

#include <yaml-cpp/yaml.h>

#include <functional>
#include <string>
#include <vector>

#include "config/provenance.h"

namespace aquasim::config {

struct ExperimentDocument {
  YAML::Node root;
  Provenance provenance;
  std::vector<std::string> files;  // every file read, the main file first
  std::string main_text;           // the main file as read
};

// Supplies a file's text; `asked_from` and `key` say who asked, for errors.
using TextSource = std::function<std::string(
    const std::string& path, const SourceLocation& asked_from, const std::string& key)>;
// Reads files from disk.
std::string ReadTextFile(const std::string& path, const SourceLocation& asked_from,
                         const std::string& key);

// Assembles `path` and its extends chain from `source`, then applies `sets`
// ("key.path=value"). yaml-cpp keeps line and column marks only on parsed
// nodes (not on copies), so each run's document is assembled by parsing.
ExperimentDocument AssembleDocument(const std::string& path, const TextSource& source,
                                    const std::vector<std::string>& sets);

// Sets `path` (dotted keys) in `root` to `value`, creating mappings on the
// way; records `where` as the value's provenance. Throws InputError at
// `where` when a key on the way holds something other than a mapping.
void SetPath(YAML::Node root, const std::string& path, const YAML::Node& value,
             const SourceLocation& where, Provenance& provenance);

// Applies one --set argument "key.path=value" (value in YAML syntax).
void ApplySetArgument(ExperimentDocument& document, const std::string& argument);

}  // namespace aquasim::config
