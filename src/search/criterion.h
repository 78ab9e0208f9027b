// Judging one run against a criterion of the search (CriterionSpec): the
// value compared (a metric, the worst of its items) and whether it holds.
#pragma once

#include "config/search_spec.h"
#include "search/search.h"

namespace aquasim::search {

struct Verdict {
  double value = kNaN;  // the metric compared (NaN for a status test)
  bool holds = false;
  // How far the metric is beyond the threshold (<= 0 when it holds; a
  // status test: -1 ok, +1 not); NaN metric: +infinity.
  double excess = 0.0;
};

// A run that did not end ok never meets a metric criterion; a NaN metric
// never holds (a move that never completed has no completion time).
Verdict Judge(const config::CriterionSpec& criterion, const sim::MetricsLayout& layout,
              const Evaluation& evaluation);

// The index of run metric `name` in `layout` (-1 if none).
int RunMetricIndex(const sim::MetricsLayout& layout, const std::string& name);

}  // namespace aquasim::search
