// Minimisation of a run metric over a box of parameters, under constraints
// on other metrics, by a derivative-free local method of NLopt (COBYLA;
// Subplex and Nelder-Mead under NLopt's augmented Lagrangian; BOBYQA), from
// one or more starts. NLopt calls its objective one point at a time, so
// each start runs its optimiser on its own thread, which waits in the
// objective for the run's result: a round is the next point of every start
// still going (the starts run in parallel). The optimiser sees the box
// mapped onto the unit cube. A run that fails, or whose metric is NaN,
// is an infeasible point with the worst objective its start has seen.
#pragma once

#include <memory>

#include "config/search_spec.h"
#include "search/search.h"

namespace aquasim::search {

class OptimizerStart;
struct PointValues;

class Minimization final : public Search {
 public:
  Minimization(const config::SearchSpec& spec, const sim::MetricsLayout& layout);
  ~Minimization() override;

  std::vector<Point> NextRound() override;
  std::vector<SearchRow> Report(const std::vector<Evaluation>& evaluations) override;
  SearchAnswer Answer() const override;

  // The starts' points (in the box): the first at `start`, the others
  // uniform draws from the seed.
  static std::vector<Point> Starts(const config::SearchSpec& spec);

 private:
  PointValues ValuesFor(std::size_t start, const Evaluation& evaluation, double objective,
                        bool& feasible, double& violation);

  const config::SearchSpec& spec_;
  const sim::MetricsLayout& layout_;
  std::vector<std::unique_ptr<OptimizerStart>> starts_;
  std::vector<int> asking_;  // the starts whose points the round holds
  std::vector<Point> pending_;
  std::vector<double> worst_objective_;  // per start (NaN: none yet)
  std::vector<double> worst_excess_;
  int round_ = 0;
  int evaluations_ = 0;
  int best_evaluation_ = -1;
  double best_ = kNaN;
  Point best_values_;
};

}  // namespace aquasim::search
