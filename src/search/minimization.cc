// Multistart NLopt minimisation (see minimization.h).
#include "search/minimization.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "common/split_mix64.h"
#include "search/criterion.h"
#include "search/optimizer_start.h"

namespace aquasim::search {

std::vector<Point> Minimization::Starts(const config::SearchSpec& spec) {
  std::vector<Point> starts;
  Point first;
  for (const auto& p : spec.parameters) first.push_back(p.start);
  starts.push_back(first);
  SplitMix64 draws(spec.config.seed);
  for (int s = 1; s < spec.config.starts; ++s) {
    Point point;
    for (const auto& p : spec.parameters) {
      point.push_back(p.low + (p.high - p.low) * draws.Uniform());
    }
    starts.push_back(point);
  }
  return starts;
}

Minimization::Minimization(const config::SearchSpec& spec, const sim::MetricsLayout& layout)
    : spec_(spec), layout_(layout) {
  for (const Point& start : Starts(spec)) {
    Point u;
    for (std::size_t k = 0; k < start.size(); ++k) {
      const auto& p = spec.parameters[k];
      u.push_back((start[k] - p.low) / (p.high - p.low));
    }
    starts_.push_back(std::make_unique<OptimizerStart>(spec, u));
  }
  worst_objective_.assign(starts_.size(), kNaN);
  worst_excess_.assign(starts_.size(), 0.0);
}

Minimization::~Minimization() = default;

std::vector<Point> Minimization::NextRound() {
  asking_.clear();
  std::vector<Point> points;
  for (std::size_t s = 0; s < starts_.size(); ++s) {
    Point u;
    if (!starts_[s]->Next(u)) continue;
    Point x;
    for (std::size_t k = 0; k < u.size(); ++k) {
      const auto& p = spec_.parameters[k];
      x.push_back(u[k] >= 1.0 ? p.high : p.low + (p.high - p.low) * u[k]);
    }
    asking_.push_back(static_cast<int>(s));
    points.push_back(x);
  }
  pending_ = points;
  return points;
}

// What start `s` is told for an evaluation: a failed run or a NaN metric
// is infeasible, with the worst objective and excess the start has seen.
PointValues Minimization::ValuesFor(std::size_t s, const Evaluation& evaluation, double objective,
                                    bool& feasible, double& violation) {
  PointValues values;
  const bool ok = evaluation.status == sim::RunStatus::kOk && std::isfinite(objective);
  feasible = ok;
  violation = ok ? 0.0 : std::numeric_limits<double>::infinity();
  for (const auto& constraint : spec_.constraints) {
    const Verdict verdict = Judge(constraint, layout_, evaluation);
    feasible = feasible && verdict.holds;
    double excess = verdict.excess;
    if (!std::isfinite(excess)) {
      excess = 1.0 + worst_excess_[s];
    } else {
      worst_excess_[s] = std::max(worst_excess_[s], excess);
    }
    if (ok) violation = std::max(violation, std::max(0.0, excess));
    values.excess.push_back(excess);
  }
  if (ok) {
    worst_objective_[s] =
        std::isnan(worst_objective_[s]) ? objective : std::max(worst_objective_[s], objective);
    values.objective = objective;
  } else {
    const double worst = worst_objective_[s];
    values.objective = std::isnan(worst) ? 1.0 : worst + std::abs(worst) + 1.0;
  }
  return values;
}

std::vector<SearchRow> Minimization::Report(const std::vector<Evaluation>& evaluations) {
  std::vector<SearchRow> rows;
  const int objective_index = RunMetricIndex(layout_, spec_.objective);
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    const auto s = static_cast<std::size_t>(asking_[i]);
    const Evaluation& evaluation = evaluations[i];
    SearchRow row;
    row.round = round_;
    row.point = static_cast<int>(i);
    row.start = asking_[i];
    row.evaluation = evaluations_ + static_cast<int>(i);
    row.values = pending_[i];
    row.value = evaluation.run.at(static_cast<std::size_t>(objective_index));
    const PointValues values = ValuesFor(s, evaluation, row.value, row.accepted, row.violation);
    if (row.accepted && (std::isnan(best_) || row.value < best_)) {
      best_ = row.value;
      best_evaluation_ = row.evaluation;
      best_values_ = row.values;
    }
    row.best = best_;
    rows.push_back(row);
    starts_[s]->Tell(values);
  }
  evaluations_ += static_cast<int>(evaluations.size());
  ++round_;
  return rows;
}

SearchAnswer Minimization::Answer() const {
  SearchAnswer answer;
  answer.evaluations = evaluations_;
  answer.rounds = round_;
  answer.found = best_evaluation_ >= 0;
  std::string ends;
  for (std::size_t s = 0; s < starts_.size(); ++s) {
    ends += (s ? "; " : "") +
            std::string(starts_.size() > 1 ? "start " + std::to_string(s) + ": " : "") +
            starts_[s]->outcome();
  }
  if (answer.found) {
    answer.outcome = "best feasible point found (" + ends + ")";
    answer.evaluation = best_evaluation_;
    answer.values = best_values_;
    answer.value = best_;
  } else {
    answer.outcome = "no evaluated point met every constraint (" + ends + ")";
  }
  return answer;
}

}  // namespace aquasim::search
