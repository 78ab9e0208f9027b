// Criterion verdicts (see criterion.h).
#include "search/criterion.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace aquasim::search {
namespace {

int ColumnIndex(const std::vector<sim::MetricColumn>& columns, const std::string& name) {
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (columns[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// The metric's value in this run: the worst item of a per-item metric (the
// largest for at_most, the smallest for at_least), or NaN.
double MetricValue(const config::CriterionSpec& criterion, const sim::MetricsLayout& layout,
                   const Evaluation& evaluation) {
  if (!criterion.item_metric) {
    const int i = RunMetricIndex(layout, criterion.metric);
    if (i < 0 || static_cast<std::size_t>(i) >= evaluation.run.size()) return kNaN;
    return evaluation.run[static_cast<std::size_t>(i)];
  }
  const int column = ColumnIndex(layout.item, criterion.metric);
  if (column < 0) return kNaN;
  const auto c = static_cast<std::size_t>(column);
  if (criterion.item >= 0) {
    const auto item = static_cast<std::size_t>(criterion.item);
    return item < evaluation.items.size() ? evaluation.items[item][c] : kNaN;
  }
  if (evaluation.items.empty()) return kNaN;
  const bool at_most = criterion.kind == config::CriterionSpec::Kind::kAtMost;
  double worst =
      at_most ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  for (const auto& row : evaluation.items) {
    if (std::isnan(row[c])) return kNaN;
    worst = at_most ? std::max(worst, row[c]) : std::min(worst, row[c]);
  }
  return worst;
}

}  // namespace

int RunMetricIndex(const sim::MetricsLayout& layout, const std::string& name) {
  return ColumnIndex(layout.run, name);
}

Verdict Judge(const config::CriterionSpec& criterion, const sim::MetricsLayout& layout,
              const Evaluation& evaluation) {
  Verdict verdict;
  const bool ok = evaluation.status == sim::RunStatus::kOk;
  if (criterion.kind == config::CriterionSpec::Kind::kStatusOk) {
    verdict.holds = ok;
    verdict.excess = ok ? -1.0 : 1.0;
    return verdict;
  }
  verdict.value = MetricValue(criterion, layout, evaluation);
  if (std::isnan(verdict.value)) {
    verdict.excess = std::numeric_limits<double>::infinity();
    return verdict;
  }
  verdict.excess = criterion.kind == config::CriterionSpec::Kind::kAtMost
                       ? verdict.value - criterion.threshold
                       : criterion.threshold - verdict.value;
  verdict.holds = ok && verdict.excess <= 0.0;
  return verdict;
}

}  // namespace aquasim::search
