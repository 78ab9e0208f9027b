// Parameter sweeps (the `sweep:` section): grid (Cartesian product), zip
// (paired lists), cases (explicit override sets), ranges (linspace,
// logspace) and seeded random draws (uniform or Latin hypercube), combined
// as a product: cases × zip × grid × random, in that order of nesting (the
// last grid key varies fastest). Runs are expanded on demand by index, so a
// large sweep costs no memory up front.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/errors.h"
#include "config/json.h"

namespace aquasim::config {

// One key's value in one run, and where the sweep gave it.
struct Override {
  std::string path;
  YAML::Node value;
  SourceLocation where;
};

// A swept key: its path and whether every value it takes is a number.
struct SweptKey {
  std::string path;
  bool numeric = true;
  SourceLocation where;  // where the sweep first names it
};

class Sweep {
 public:
  // No sweep: one run.
  Sweep() = default;
  // Parses the `sweep` node (from `file`); throws InputError on bad specs.
  Sweep(const YAML::Node& node, const std::string& file);

  std::uint64_t RunCount() const { return count_; }
  // The overrides of run `index` (< RunCount()).
  std::vector<Override> Run(std::uint64_t index) const;
  // Every key some run overrides, in declaration order.
  const std::vector<SweptKey>& keys() const { return keys_; }
  const SourceLocation& where() const { return where_; }

  // JSON Schema of the sweep section (for the experiment schema).
  static Json Schema();

 private:
  // One axis of the product: `size` settings, each a list of overrides.
  struct Axis {
    std::vector<std::vector<Override>> settings;
  };
  void AddKey(const std::string& path, bool numeric, const SourceLocation& where);

  std::vector<Axis> axes_;  // outermost first
  std::vector<SweptKey> keys_;
  std::uint64_t count_ = 1;
  SourceLocation where_;
};

// Runs allowed without --allow-large.
inline constexpr std::uint64_t kMaxRunsWithoutAllowLarge = 1000000;

}  // namespace aquasim::config
