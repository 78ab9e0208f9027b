// Where the keys of an experiment document came from, so that errors point at
// the right file and line after `extends:` merges files and sweeps or --set
// place values: each key path maps to the file it was written in, and a value
// placed by a sweep or --set maps to the location of that sweep entry.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "common/errors.h"

namespace aquasim::config {

class Provenance {
 public:
  explicit Provenance(std::string main_file = "") : main_file_(std::move(main_file)) {}

  // Keys at and below `path` were written in `file`.
  void SetFile(const std::string& path, const std::string& file) { files_[path] = file; }
  // The value at `path` (and everything below it) was placed from `where`.
  void SetOverride(const std::string& path, const SourceLocation& where) {
    overrides_[path] = where;
  }

  // The file of the nearest enclosing key path with one (else the main file).
  std::string FileOf(const std::string& path) const;
  // The placing location of the nearest enclosing overridden path, if any.
  std::optional<SourceLocation> OverrideOf(const std::string& path) const;
  const std::string& main_file() const { return main_file_; }

 private:
  std::string main_file_;
  std::map<std::string, std::string> files_;
  std::map<std::string, SourceLocation> overrides_;
};

// The enclosing key paths of `path`, nearest first: "a.b[2]" → "a.b[2]",
// "a.b", "a", "".
template <class F>
void ForEachEnclosingPath(std::string path, F&& visit) {
  while (true) {
    if (visit(path)) return;
    if (path.empty()) return;
    const auto cut = path.find_last_of(".[");
    path.resize(cut == std::string::npos ? 0 : cut);
  }
}

}  // namespace aquasim::config
