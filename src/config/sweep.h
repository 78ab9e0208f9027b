// Parameter sweeps (the `sweep:` section): grid (Cartesian product), zip
// (paired lists), cases (explicit override sets), ranges (linspace,
// logspace) and seeded random draws (uniform or Latin hypercube), combined
// as a product: cases × zip × grid × random, in that order of nesting (the
// last grid key varies fastest). Runs are expanded on demand by index:
// listed values stay the document's nodes, generated ones (ranges, uniform
// draws) are computed from their index, so a sweep's memory does not grow
// with its number of runs (Latin hypercube draws keep 8 bytes a run a key).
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
  std::string group;     // the part of the sweep that sets it: "sweep.grid", ...
};

class Provenance;
class SweepParser;
struct RandomSweepConfig;

class Sweep {
 public:
  // No sweep: one run.
  Sweep() = default;
  // Parses the `sweep` node (from `file`); throws InputError on bad specs.
  Sweep(const YAML::Node& node, const std::string& file);
  // The same, locating values placed by --set at the --set.
  Sweep(const YAML::Node& node, const Provenance& provenance);

  std::uint64_t RunCount() const { return count_; }
  // The overrides of run `index` (< RunCount()).
  std::vector<Override> Run(std::uint64_t index) const;
  // Every key some run overrides, in declaration order.
  const std::vector<SweptKey>& keys() const { return keys_; }
  const SourceLocation& where() const { return where_; }

  // A key whose values are generated: value(i) for i < size.
  struct Generated {
    enum class Kind { kLinspace, kLogspace, kUniform, kStored } kind = Kind::kLinspace;
    std::string path;
    SourceLocation where;
    double first = 0.0;  // linspace/logspace ends; uniform [low, high)
    double last = 0.0;
    std::uint64_t size = 0;
    std::uint64_t seed = 0;        // uniform: SplitMix64 seed
    std::uint64_t first_draw = 0;  // uniform: index of this key's first draw
    std::vector<double> stored;    // kStored: the values (Latin hypercube)
    double Value(std::uint64_t i) const;
  };

 private:
  // One axis of the product: `size` settings; setting i is listed[i] (the
  // document's values, if the axis has listed keys) plus each generated key
  // at i.
  struct Axis {
    std::uint64_t size = 0;
    std::vector<std::vector<Override>> listed;
    std::vector<Generated> generated;
  };
  Sweep(const YAML::Node& node, const std::string& file, const Provenance* provenance);
  void ParseCases(const SweepParser& parse, const YAML::Node& cases);
  void ParseZip(const SweepParser& parse, const YAML::Node& zip);
  void ParseGrid(const SweepParser& parse, const YAML::Node& grid);
  void ParseRandom(const SweepParser& parse, const YAML::Node& random,
                   const RandomSweepConfig& config);
  static void DrawLatinHypercube(Generated& generated, std::uint64_t state);
  // Records a swept key; a key (or one inside it) set by two parts of the
  // sweep is an InputError.
  void AddKey(const std::string& path, bool numeric, const SourceLocation& where,
              const std::string& group);

  std::vector<Axis> axes_;  // outermost first
  std::vector<SweptKey> keys_;
  std::uint64_t count_ = 1;
  SourceLocation where_;
};

// Runs allowed without --allow-large.
inline constexpr std::uint64_t kMaxRunsWithoutAllowLarge = 1000000;

}  // namespace aquasim::config
