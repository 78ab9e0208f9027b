// Reads values out of YAML nodes found at key paths: locations are the
// file's, or the --set's that placed the value (its marks are in the
// --set's own text). The parsers of the sweep and the search use it for
// what the strict reader does not read (lists of values, [low, high]).
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

#include "common/concat.h"
#include "common/errors.h"
#include "config/number_text.h"
#include "config/provenance.h"

namespace aquasim::config {

class NodeReader {
 public:
  NodeReader(std::string file, const Provenance* provenance)
      : file_(std::move(file)), provenance_(provenance) {}

  SourceLocation At(const YAML::Node& node, const std::string& path) const {
    if (provenance_ != nullptr) {
      if (const auto placed = provenance_->OverrideOf(path)) return *placed;
    }
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return {file_, 0, 0};
    return {file_, mark.line + 1, mark.column + 1};
  }
  [[noreturn]] void Fail(const YAML::Node& node, const std::string& path,
                         const std::string& message) const {
    throw InputError(At(node, path), path, message);
  }

  // A plain scalar's number-text problem (hexadecimal, overflow), if any.
  void CheckNumberText(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar() || node.Tag() == "!") return;
    const std::string problem = NumberTextProblem(node.Scalar());
    if (!problem.empty()) Fail(node, path, problem);
  }

  double Number(const YAML::Node& node, const std::string& path) const {
    CheckNumberText(node, path);
    double value = 0.0;
    if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<double>::decode(node, value) ||
        !std::isfinite(value)) {
      Fail(node, path, "expected a finite number");
    }
    return value;
  }

  long long Count(const YAML::Node& node, const std::string& path, long long max) const {
    CheckNumberText(node, path);
    long long value = 0;
    if (!node.IsScalar() || node.Tag() == "!" || !YAML::convert<long long>::decode(node, value) ||
        value < 1 || value > max) {
      Fail(node, path, Concat({"expected a whole number from 1 to ", std::to_string(max)}));
    }
    return value;
  }

  void RequireMap(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) Fail(node, path, "expected a mapping");
  }

  // [low, high] with low < high.
  std::pair<double, double> Interval(const YAML::Node& node, const std::string& path) const {
    if (!node.IsSequence() || node.size() != 2) Fail(node, path, "expected [low, high]");
    const double low = Number(node[0], path + "[0]");
    const double high = Number(node[1], path + "[1]");
    if (!(low < high)) Fail(node, path, "expected low < high");
    return {low, high};
  }

 private:
  std::string file_;
  const Provenance* provenance_;
};

}  // namespace aquasim::config
