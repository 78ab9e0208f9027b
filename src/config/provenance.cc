// Key-path provenance lookups (see provenance.h).
#include "config/provenance.h"

namespace aquasim::config {

std::string Provenance::FileOf(const std::string& path) const {
  std::string file = main_file_;
  ForEachEnclosingPath(path, [&](const std::string& p) {
    const auto it = files_.find(p);
    if (it == files_.end()) return false;
    file = it->second;
    return true;
  });
  return file;
}

std::optional<SourceLocation> Provenance::OverrideOf(const std::string& path) const {
  std::optional<SourceLocation> where;
  ForEachEnclosingPath(path, [&](const std::string& p) {
    const auto it = overrides_.find(p);
    if (it == overrides_.end()) return false;
    where = it->second;
    return true;
  });
  return where;
}

}  // namespace aquasim::config
