// Search construction and description (see search_plan.h).
#include "search/search_plan.h"

#include <cmath>

#include "config/number_format.h"
#include "search/bisection.h"
#include "search/minimization.h"

namespace aquasim::search {

using config::FormatNumber;

std::unique_ptr<Search> MakeSearch(const config::SearchSpec& spec, const sim::MetricsLayout& layout,
                                   int points_per_round) {
  if (spec.kind == config::SearchSpec::Kind::kBisect) {
    return std::make_unique<Bisection>(spec, layout, points_per_round);
  }
  return std::make_unique<Minimization>(spec, layout);
}

int PointsPerRound(const config::SearchSpec& spec, int threads) {
  if (spec.kind == config::SearchSpec::Kind::kMinimize) return spec.config.starts;
  return spec.points_per_round > 0 ? spec.points_per_round : std::max(1, threads);
}

SearchCost WorstCase(const config::SearchSpec& spec, int points_per_round) {
  if (spec.kind == config::SearchSpec::Kind::kMinimize) {
    return {static_cast<std::uint64_t>(spec.config.starts) *
                static_cast<std::uint64_t>(spec.config.budget),
            spec.config.budget};
  }
  const config::SearchParameter& p = spec.parameters.front();
  const Bisection::Cost cost =
      Bisection::WorstCase(Bisection::LevelsFor(p.high - p.low, spec.tolerance), points_per_round);
  return {cost.runs, cost.rounds};
}

std::string DescribeCriteria(const config::SearchSpec& spec, const sim::MetricsLayout& layout) {
  if (spec.kind == config::SearchSpec::Kind::kBisect) return spec.accept.Describe(layout);
  std::string text = "minimise " + spec.objective;
  for (std::size_t i = 0; i < spec.constraints.size(); ++i) {
    text += (i == 0 ? " subject to " : " and ") + spec.constraints[i].Describe(layout);
  }
  return text;
}

std::string DescribeSearch(const config::SearchSpec& spec, const sim::MetricsLayout& layout,
                           int points_per_round) {
  const SearchCost cost = WorstCase(spec, points_per_round);
  std::string text;
  if (spec.kind == config::SearchSpec::Kind::kBisect) {
    const config::SearchParameter& p = spec.parameters.front();
    const int levels = Bisection::LevelsFor(p.high - p.low, spec.tolerance);
    text += "bisect " + p.path + " in [" + FormatNumber(p.low) + ", " + FormatNumber(p.high) +
            "] to where `" + spec.accept.Describe(layout) + "` stops holding\n";
    text += "  grid: 2^" + std::to_string(levels) + " cells of " +
            FormatNumber(std::ldexp(p.high - p.low, -levels)) + " (tolerance " +
            FormatNumber(spec.tolerance) + "); round 0 runs both ends, then " +
            std::to_string(points_per_round) + " point" + (points_per_round == 1 ? "" : "s") +
            " a round\n";
    text += "  answer: the accepted end of the final bracket (a point that was run)\n";
  } else {
    text += DescribeCriteria(spec, layout) + "\n  over";
    for (const auto& p : spec.parameters) {
      text += " " + p.path + " in [" + FormatNumber(p.low) + ", " + FormatNumber(p.high) + "]";
    }
    const char* methods[] = {"cobyla", "sbplx", "neldermead", "bobyqa"};
    text += "\n  NLopt " + std::string(methods[static_cast<int>(spec.config.method)]) + ", " +
            std::to_string(spec.config.starts) + " start" + (spec.config.starts == 1 ? "" : "s") +
            " (seed " + std::to_string(spec.config.seed) + "), at most " +
            std::to_string(spec.config.budget) + " evaluations each, step tolerance " +
            FormatNumber(spec.config.tolerance) + " of the box\n";
  }
  text += "  worst case: " + std::to_string(cost.runs) + " runs in " + std::to_string(cost.rounds) +
          " rounds a search\n";
  return text;
}

}  // namespace aquasim::search
