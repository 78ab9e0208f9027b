// Dyadic-grid k-section (see bisection.h).
#include "search/bisection.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "config/number_format.h"
#include "search/criterion.h"

namespace aquasim::search {

int Bisection::LevelsFor(double width, double tolerance) {
  int levels = 1;
  while (levels < 52 && std::ldexp(tolerance, levels) < width) ++levels;
  return levels;
}

Bisection::Bisection(const config::SearchSpec& spec, const sim::MetricsLayout& layout,
                     int points_per_round)
    : spec_(spec),
      layout_(layout),
      points_per_round_(std::max(1, points_per_round)),
      levels_(
          LevelsFor(spec.parameters.front().high - spec.parameters.front().low, spec.tolerance)),
      cells_(std::int64_t{1} << levels_) {}

double Bisection::Value(std::int64_t node) const {
  const config::SearchParameter& p = spec_.parameters.front();
  if (node == cells_) return p.high;  // the exact end
  return p.low + (p.high - p.low) * std::ldexp(static_cast<double>(node), -levels_);
}

std::vector<Point> Bisection::NextRound() {
  pending_.clear();
  if (ended_) return {};
  if (round_ == 0) {
    pending_ = {0, cells_};
  } else {
    // k nodes splitting the cell range between the ends evenly, ordered
    // from the accepted end.
    const std::int64_t n = std::llabs(rejected_ - accepted_);
    const std::int64_t step = rejected_ > accepted_ ? 1 : -1;
    const std::int64_t k = std::min<std::int64_t>(points_per_round_, n - 1);
    for (std::int64_t j = 1; j <= k; ++j) {
      pending_.push_back(accepted_ + step * ((j * n + (k + 1) / 2) / (k + 1)));
    }
  }
  std::vector<Point> points;
  for (const std::int64_t node : pending_) points.push_back({Value(node)});
  return points;
}

std::vector<SearchRow> Bisection::Report(const std::vector<Evaluation>& evaluations) {
  std::vector<SearchRow> rows;
  std::vector<bool> holds;
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    const Verdict verdict = Judge(spec_.accept, layout_, evaluations[i]);
    SearchRow row;
    row.round = round_;
    row.point = static_cast<int>(i);
    row.evaluation = evaluations_ + static_cast<int>(i);
    row.values = {Value(pending_[i])};
    row.value = verdict.value;
    row.accepted = verdict.holds;
    holds.push_back(verdict.holds);
    rows.push_back(row);
  }
  if (round_ == 0) {
    if (holds[0] == holds[1]) {
      ended_ = true;
      outcome_ = std::string("the criterion (") + spec_.accept.Describe(layout_) + ") holds at " +
                 (holds[0] ? "both ends" : "neither end") + " of the bracket [" +
                 config::FormatNumber(Value(0)) + ", " + config::FormatNumber(Value(cells_)) +
                 "]: no boundary to find in it";
    } else {
      accepted_ = holds[0] ? 0 : cells_;
      rejected_ = holds[0] ? cells_ : 0;
      accepted_evaluation_ = evaluations_ + (holds[0] ? 0 : 1);
      accepted_value_ = rows[holds[0] ? 0 : 1].value;
    }
  } else {
    // From the accepted end: the first point that fails is the new
    // rejected end, the last that held before it the new accepted end.
    for (std::size_t i = 0; i < holds.size(); ++i) {
      if (!holds[i]) {
        rejected_ = pending_[i];
        break;
      }
      accepted_ = pending_[i];
      accepted_evaluation_ = evaluations_ + static_cast<int>(i);
      accepted_value_ = rows[i].value;
    }
  }
  evaluations_ += static_cast<int>(evaluations.size());
  ++round_;
  if (!ended_ && std::llabs(rejected_ - accepted_) <= 1) {
    ended_ = true;
    found_ = true;
    outcome_ = "converged";
  }
  for (SearchRow& row : rows) {
    if (found_ || !ended_) {
      row.low = Value(std::min(accepted_, rejected_));
      row.high = Value(std::max(accepted_, rejected_));
    }
  }
  return rows;
}

SearchAnswer Bisection::Answer() const {
  SearchAnswer answer;
  answer.found = found_;
  answer.outcome = ended_ ? outcome_ : "not finished";
  answer.evaluations = evaluations_;
  answer.rounds = round_;
  if (found_) {
    answer.evaluation = accepted_evaluation_;
    answer.values = {Value(accepted_)};
    answer.value = accepted_value_;
    answer.low = Value(std::min(accepted_, rejected_));
    answer.high = Value(std::max(accepted_, rejected_));
  }
  return answer;
}

Bisection::Cost Bisection::WorstCase(int levels, int points_per_round) {
  // Round 0 runs both ends; each round then leaves at worst the largest of
  // the k + 1 pieces its k points cut the cell range into.
  Cost cost{2, 1};
  std::int64_t n = std::int64_t{1} << levels;
  const std::int64_t per_round = std::max(1, points_per_round);
  while (n > 1) {
    const std::int64_t k = std::min<std::int64_t>(per_round, n - 1);
    std::int64_t largest = 0, previous = 0;
    for (std::int64_t j = 1; j <= k + 1; ++j) {
      const std::int64_t node = j == k + 1 ? n : (j * n + (k + 1) / 2) / (k + 1);
      largest = std::max(largest, node - previous);
      previous = node;
    }
    cost.runs += static_cast<std::uint64_t>(k);
    ++cost.rounds;
    n = largest;
  }
  return cost;
}

}  // namespace aquasim::search
