// The `search` section parsed (grammar: search_config.h): which parameters
// a search varies and over what range, its criteria, and its settings, with
// the file:line:column of each for the errors found later (an unknown
// metric, a bracket end that is not a valid run).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/errors.h"
#include "config/provenance.h"
#include "config/search_config.h"
#include "sim/metrics.h"

namespace aquasim::config {

// A run's test: status ok, or a metric against a threshold.
struct CriterionSpec {
  enum class Kind { kStatusOk, kAtMost, kAtLeast };
  Kind kind = Kind::kStatusOk;
  std::string metric;
  bool item_metric = false;  // a per-item metric (set once checked against the layout)
  int item = -1;             // -1: every item
  double threshold = 0.0;
  std::string path;  // its key path, e.g. "search.bisect.accept"
  SourceLocation where;
  SourceLocation metric_where;

  // "overshoot_percent of every move <= 0", "status ok".
  std::string Describe(const sim::MetricsLayout& layout) const;
  // Checks the metric exists in `layout` (InputError with a did-you-mean).
  void Resolve(const sim::MetricsLayout& layout);
};

// A searched key and its range.
struct SearchParameter {
  std::string path;
  double low = 0.0;
  double high = 0.0;
  double start = 0.0;  // minimize: the first start
  SourceLocation where;
};

struct SearchSpec {
  enum class Kind { kBisect, kMinimize };
  Kind kind = Kind::kBisect;
  SourceLocation where;
  std::vector<SearchParameter> parameters;
  // bisect
  CriterionSpec accept;
  double tolerance = 0.0;
  int points_per_round = 1;  // 0: the thread count
  // minimize
  std::string objective;
  SourceLocation objective_where;
  std::vector<CriterionSpec> constraints;
  MinimizeConfig config;

  const char* KindName() const { return kind == Kind::kBisect ? "bisect" : "minimize"; }
  // Checks every metric named against the model's layout.
  void Resolve(const sim::MetricsLayout& layout);
};

// Parses the `search` node; InputError (file:line:column, key) on bad specs.
SearchSpec ParseSearch(const YAML::Node& node, const Provenance& provenance);

}  // namespace aquasim::config
