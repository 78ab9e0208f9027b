// Signal selection by name and glob pattern (see signal_selection.h).
#include "config/signal_selection.h"

#include "config/yaml_reader.h"

namespace aquasim::config {

bool SignalPatternMatches(std::string_view pattern, std::string_view name) {
  // Iterative glob: on a mismatch after a `*`, let that star take one more
  // character of the name (linear in practice, no recursion).
  std::size_t p = 0, n = 0, star = std::string_view::npos, resume = 0;
  while (n < name.size()) {
    if (p < pattern.size() && (pattern[p] == '?' || pattern[p] == name[n])) {
      ++p;
      ++n;
    } else if (p < pattern.size() && pattern[p] == '*') {
      star = p++;
      resume = n;
    } else if (star != std::string_view::npos) {
      p = star + 1;
      n = ++resume;
    } else {
      return false;
    }
  }
  while (p < pattern.size() && pattern[p] == '*') ++p;
  return p == pattern.size();
}

bool IsSignalPattern(std::string_view entry) {
  return entry.find_first_of("*?") != std::string_view::npos;
}

std::vector<std::size_t> SelectSignals(const std::vector<std::string>& requested,
                                       const std::vector<std::string>& names) {
  std::vector<std::size_t> selection;
  for (std::size_t i = 0; i < names.size(); ++i) {
    bool wanted = requested.empty();
    for (const auto& entry : requested) {
      if (wanted) break;
      wanted = IsSignalPattern(entry) ? SignalPatternMatches(entry, names[i]) : entry == names[i];
    }
    if (wanted) selection.push_back(i);
  }
  return selection;
}

std::optional<SelectionProblem> SelectionProblemOf(const std::vector<std::string>& requested,
                                                   const std::vector<std::string>& names) {
  std::string list;
  for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
  for (std::size_t i = 0; i < requested.size(); ++i) {
    const std::string& entry = requested[i];
    if (!SelectSignals({entry}, names).empty()) continue;
    if (IsSignalPattern(entry)) {
      return SelectionProblem{i, "the pattern '" + entry +
                                     "' matches no signal (* any characters, "
                                     "? one character). This model records: " +
                                     list};
    }
    const std::string guess = ClosestMatch(entry, names);
    return SelectionProblem{i, "unknown signal '" + entry + "'" +
                                   (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                                   " This model records: " + list};
  }
  return std::nullopt;
}

}  // namespace aquasim::config
