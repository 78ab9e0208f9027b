// Bisection (k-section) of one parameter's bracket to where a criterion
// stops holding. Every point lies on one dyadic grid of the bracket,
// lo + (hi - lo)·i/2^L with 2^L the smallest power of two that makes a
// cell no wider than the tolerance, so the answer (the accepted end of the
// boundary's cell) is the same whatever the number of points a round, for
// a criterion with one boundary in the bracket. Round 0 runs both ends:
// the criterion must hold at exactly one of them.
#pragma once

#include <cstdint>

#include "config/search_spec.h"
#include "search/search.h"

namespace aquasim::search {

class Bisection final : public Search {
 public:
  // `points_per_round` >= 1.
  Bisection(const config::SearchSpec& spec, const sim::MetricsLayout& layout, int points_per_round);

  std::vector<Point> NextRound() override;
  std::vector<SearchRow> Report(const std::vector<Evaluation>& evaluations) override;
  SearchAnswer Answer() const override;

  // The grid: 2^levels cells.
  int levels() const { return levels_; }
  // The most runs and rounds any criterion can take.
  struct Cost {
    std::uint64_t runs = 0;
    int rounds = 0;
  };
  static Cost WorstCase(int levels, int points_per_round);
  // Grid levels for a bracket of `width` and a tolerance.
  static int LevelsFor(double width, double tolerance);

 private:
  double Value(std::int64_t node) const;

  const config::SearchSpec& spec_;
  const sim::MetricsLayout& layout_;
  int points_per_round_;
  int levels_;
  std::int64_t cells_;
  // Grid nodes: the accepted and the rejected end (after round 0).
  std::int64_t accepted_ = 0;
  std::int64_t rejected_ = 0;
  std::vector<std::int64_t> pending_;  // the round's nodes, from the accepted end
  int round_ = 0;
  int evaluations_ = 0;
  int accepted_evaluation_ = -1;
  double accepted_value_ = kNaN;
  bool ended_ = false;
  std::string outcome_;
  bool found_ = false;
};

}  // namespace aquasim::search
