// Which of a model's signals `output.signals` records: exact names and glob
// patterns (`*` any run of characters, `?` any one character, as a shell's
// `leg*_force_z`, `body_*`). The selection keeps the model's own order, so a
// list of names and the patterns that match the same names record the same
// datasets in the same order.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aquasim::config {

// Whether `name` matches `pattern` (a name without `*` or `?` matches only
// itself).
bool SignalPatternMatches(std::string_view pattern, std::string_view name);

// Whether `entry` is a pattern rather than a name.
bool IsSignalPattern(std::string_view entry);

// Indices into `names` of the signals `requested` selects, in the order of
// `names`; every signal when `requested` is empty.
std::vector<std::size_t> SelectSignals(const std::vector<std::string>& requested,
                                       const std::vector<std::string>& names);

// The first entry of `requested` that selects nothing, with its message
// (an unknown name with a did-you-mean, or a pattern that matches no signal,
// each with the model's signals), or nullopt.
struct SelectionProblem {
  std::size_t entry;
  std::string message;
};
std::optional<SelectionProblem> SelectionProblemOf(const std::vector<std::string>& requested,
                                                   const std::vector<std::string>& names);

}  // namespace aquasim::config
