// A search: a study whose runs are chosen from the results of earlier ones.
// It proposes its points a round at a time and learns from their
// evaluations; it knows nothing of how they are run, written or resumed
// (runner/search_runner.h does that). Given the same evaluations it
// proposes the same points, so a search replayed from stored results
// retraces itself exactly.
#pragma once

#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "sim/metrics.h"
#include "sim/simulator.h"

namespace aquasim::search {

// Values of the searched parameters, in the search's order.
using Point = std::vector<double>;

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// What a search learns from one run.
struct Evaluation {
  sim::RunStatus status = sim::RunStatus::kOk;
  std::string message;
  std::vector<double> run;                 // run metrics, layout.run order
  std::vector<std::vector<double>> items;  // per-item metrics, layout.item order
};

// One evaluated point, as the search table records it.
struct SearchRow {
  int round = 0;
  int point = 0;       // within its round
  int start = 0;       // minimize: which start asked for it
  int evaluation = 0;  // within its search, in order (the run's place)
  Point values;
  double value = kNaN;      // the criterion's metric, or the objective
  bool accepted = false;    // the criterion holds / the point is feasible
  double violation = kNaN;  // minimize: the largest constraint excess (0: none)
  double low = kNaN;        // bisect: the bracket after this round
  double high = kNaN;
  double best = kNaN;  // minimize: the best feasible objective so far
};

// How a search ended.
struct SearchAnswer {
  bool found = false;
  std::string outcome;  // what happened, in words
  int evaluation = -1;  // the answer's run (its place in the search), or -1
  Point values;
  double value = kNaN;
  double low = kNaN;  // bisect: the final bracket
  double high = kNaN;
  int evaluations = 0;
  int rounds = 0;
};

class Search {
 public:
  virtual ~Search() = default;
  // The points of the next round (empty once the search has ended).
  virtual std::vector<Point> NextRound() = 0;
  // The evaluations of the points NextRound returned, in their order; the
  // table rows of the round.
  virtual std::vector<SearchRow> Report(const std::vector<Evaluation>& evaluations) = 0;
  virtual SearchAnswer Answer() const = 0;
};

}  // namespace aquasim::search
