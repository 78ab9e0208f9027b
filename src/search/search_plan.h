// What a search will do, before it runs: the Search object for one run of
// the sweep, its worst-case cost, and a description for `plan` and the
// results file.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "config/search_spec.h"
#include "search/search.h"

namespace aquasim::search {

// `points_per_round` >= 1 (bisect; the thread count when the file says 0).
std::unique_ptr<Search> MakeSearch(const config::SearchSpec& spec, const sim::MetricsLayout& layout,
                                   int points_per_round);

// Points a round for this spec and thread count.
int PointsPerRound(const config::SearchSpec& spec, int threads);

struct SearchCost {
  std::uint64_t runs = 0;  // at most, for one search
  int rounds = 0;          // at most (minimize: the budget)
};
SearchCost WorstCase(const config::SearchSpec& spec, int points_per_round);

// Lines saying what the search does ("bisect model.update_period in [a, b]
// ...", the criterion, the grid, the worst case).
std::string DescribeSearch(const config::SearchSpec& spec, const sim::MetricsLayout& layout,
                           int points_per_round);
// The criterion (bisect) or the objective and constraints (minimize), one line.
std::string DescribeCriteria(const config::SearchSpec& spec, const sim::MetricsLayout& layout);

}  // namespace aquasim::search
