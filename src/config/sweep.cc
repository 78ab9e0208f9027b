// Sweep parsing and expansion (see sweep.h).
#include "config/sweep.h"

#include <cmath>
#include <limits>
#include <optional>
#include <tuple>

#include "common/concat.h"
#include "common/split_mix64.h"
#include "config/node_reader.h"
#include "config/number_format.h"
#include "config/number_text.h"
#include "config/provenance.h"
#include "config/sweep_config.h"
#include "config/yaml_reader.h"

namespace aquasim::config {

namespace {

// A document holding only the sweep, for the strict reader.
struct SweepDocument {
  SweepConfig sweep;
  template <class A>
  void Visit(A& a) {
    a.Section("sweep", sweep, {.doc = "the sweep"});
  }
};

}  // namespace

// Reads the parts of a `sweep` node (node_reader.h) and the values of its keys.
class SweepParser : public NodeReader {
 public:
  using NodeReader::NodeReader;

  // The values a grid or zip key takes: a list (the document's nodes), or
  // {linspace|logspace: [a, b, n]} (generated on demand).
  struct KeyValues {
    std::vector<Override> listed;               // a list, or
    std::optional<Sweep::Generated> generated;  // a range
    std::uint64_t size() const { return generated ? generated->size : listed.size(); }
  };
  KeyValues Values(const std::string& key, const YAML::Node& node, const std::string& path,
                   bool& numeric) const {
    KeyValues values;
    if (node.IsSequence()) {
      if (node.size() == 0) Fail(node, path, "empty list: a swept key needs at least one value");
      for (std::size_t i = 0; i < node.size(); ++i) {
        double ignored = 0.0;
        if (!node[i].IsScalar() || node[i].Tag() == "!" ||
            !YAML::convert<double>::decode(node[i], ignored)) {
          numeric = false;
        }
        values.listed.push_back(
            {key, node[i], At(node[i], Concat({path, "[", std::to_string(i), "]"}))});
      }
      return values;
    }
    if (node.IsMap() && node.size() == 1) {
      const std::string kind = node.begin()->first.Scalar();
      const YAML::Node spec = node.begin()->second;
      const std::string spec_path = Concat({path, ".", kind});
      if (kind != "linspace" && kind != "logspace") {
        Fail(node.begin()->first, spec_path,
             "expected a list of values or {linspace: [first, last, count]} or "
             "{logspace: [first, last, count]}");
      }
      if (!spec.IsSequence() || spec.size() != 3) {
        Fail(spec, spec_path, "expected [first, last, count]");
      }
      Sweep::Generated generated;
      generated.kind = kind == "linspace" ? Sweep::Generated::Kind::kLinspace
                                          : Sweep::Generated::Kind::kLogspace;
      generated.path = key;
      generated.where = At(spec, spec_path);
      generated.first = Number(spec[0], spec_path + "[0]");
      generated.last = Number(spec[1], spec_path + "[1]");
      generated.size = static_cast<std::uint64_t>(Count(spec[2], spec_path + "[2]", 10000000));
      if (kind == "logspace" && (generated.first <= 0.0 || generated.last <= 0.0)) {
        Fail(spec, spec_path, "logspace needs first and last > 0");
      }
      values.generated = std::move(generated);
      return values;
    }
    Fail(node, path, "expected a list of values or {linspace: [first, last, count]}");
  }
};

double Sweep::Generated::Value(std::uint64_t i) const {
  switch (kind) {
    case Kind::kLinspace:
    case Kind::kLogspace: {
      if (i == size - 1) return last;  // exact end point
      const double f = size == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(size - 1);
      return kind == Kind::kLinspace
                 ? first + (last - first) * f
                 : std::exp(std::log(first) + (std::log(last) - std::log(first)) * f);
    }
    case Kind::kUniform:
      return first + (last - first) * SplitMix64::UniformAt(seed, first_draw + i);
    case Kind::kStored:
      return stored[static_cast<std::size_t>(i)];
  }
  return 0.0;
}

void Sweep::AddKey(const std::string& path, bool numeric, const SourceLocation& where,
                   const std::string& group) {
  for (auto& key : keys_) {
    const bool same = key.path == path;
    const bool nested = path.rfind(key.path + ".", 0) == 0 || key.path.rfind(path + ".", 0) == 0;
    if ((same || nested) && key.group != group) {
      throw InputError(
          where, path,
          Concat({same ? "swept twice: by " : "overlaps '", same ? "" : key.path,
                  same ? "" : "', swept by ", key.group, " (line ", std::to_string(key.where.line),
                  ") and by ", group, "; a key takes its values from one part of the sweep"}));
    }
    if (same) {
      key.numeric = key.numeric && numeric;
      return;
    }
  }
  keys_.push_back({path, numeric, where, group});
}

Sweep::Sweep(const YAML::Node& node, const std::string& file) : Sweep(node, file, nullptr) {}

Sweep::Sweep(const YAML::Node& node, const Provenance& provenance)
    : Sweep(node, provenance.FileOf("sweep"), &provenance) {}

Sweep::Sweep(const YAML::Node& node, const std::string& file, const Provenance* provenance) {
  const SweepParser parse(file, provenance);
  where_ = parse.At(node, "sweep");
  parse.RequireMap(node, "sweep");
  if (node.size() == 0) parse.Fail(node, "sweep", "empty sweep: give grid, zip, cases or random");
  // Its structure and fixed keys through its declaration (sweep_config.h),
  // read as the `sweep` key of a document holding only it.
  SweepDocument document;
  {
    YAML::Node root(YAML::NodeType::Map);
    root.force_insert(YAML::Node("sweep"), node);
    const Provenance own(file);
    YamlReader reader(provenance != nullptr ? *provenance : own, root);
    reader.ReadRoot(document);
  }
  if (const YAML::Node cases = node["cases"]) ParseCases(parse, cases);
  if (const YAML::Node zip = node["zip"]) ParseZip(parse, zip);
  if (const YAML::Node grid = node["grid"]) ParseGrid(parse, grid);
  if (const YAML::Node random = node["random"]) ParseRandom(parse, random, document.sweep.random);

  // The product's size, exact; a product beyond 64 bits is refused.
  std::string factors;
  bool overflow = false;
  for (const Axis& axis : axes_) {
    factors += Concat({factors.empty() ? "" : " x ", std::to_string(axis.size)});
    overflow = overflow || __builtin_mul_overflow(count_, axis.size, &count_);
  }
  if (overflow) {
    throw InputError(where_, "sweep",
                     Concat({"the sweep expands to more than 2^64 runs (", factors,
                             "): far more than can ever be run"}));
  }
}

// cases: a list of override sets.
void Sweep::ParseCases(const SweepParser& parse, const YAML::Node& cases) {
  Axis axis;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string path = Concat({"sweep.cases[", std::to_string(i), "]"});
    parse.RequireMap(cases[i], path);
    std::vector<Override> setting;
    for (const auto& entry : cases[i]) {
      const std::string key = entry.first.Scalar();
      const std::string key_path = Concat({path, ".", key});
      double ignored = 0.0;
      AddKey(key,
             entry.second.IsScalar() && entry.second.Tag() != "!" &&
                 YAML::convert<double>::decode(entry.second, ignored),
             parse.At(entry.first, key_path), "sweep.cases");
      setting.push_back({key, entry.second, parse.At(entry.second, key_path)});
    }
    axis.listed.push_back(std::move(setting));
  }
  axis.size = axis.listed.size();
  axes_.push_back(std::move(axis));
}

// zip: lists of equal length, taken together.
void Sweep::ParseZip(const SweepParser& parse, const YAML::Node& zip) {
  if (zip.size() == 0) parse.Fail(zip, "sweep.zip", "empty zip");
  Axis axis;
  std::size_t length = 0;
  std::string first_key;
  for (const auto& entry : zip) {
    const std::string key = entry.first.Scalar();
    const std::string path = "sweep.zip." + key;
    bool numeric = true;
    auto values = parse.Values(key, entry.second, path, numeric);
    AddKey(key, numeric, parse.At(entry.first, path), "sweep.zip");
    if (first_key.empty()) {
      length = values.size();
      first_key = key;
    } else if (values.size() != length) {
      parse.Fail(entry.second, path,
                 Concat({"zip lists must have equal lengths: '", first_key, "' has ",
                         std::to_string(length), " values, '", key, "' has ",
                         std::to_string(values.size())}));
    }
    if (values.generated) {
      axis.generated.push_back(std::move(*values.generated));
      continue;
    }
    axis.listed.resize(length);
    for (std::size_t i = 0; i < length; ++i) axis.listed[i].push_back(values.listed[i]);
  }
  axis.size = length;
  axes_.push_back(std::move(axis));
}

// grid: one axis per key, the last key fastest.
void Sweep::ParseGrid(const SweepParser& parse, const YAML::Node& grid) {
  if (grid.size() == 0) parse.Fail(grid, "sweep.grid", "empty grid");
  for (const auto& entry : grid) {
    const std::string key = entry.first.Scalar();
    const std::string path = "sweep.grid." + key;
    bool numeric = true;
    Axis axis;
    auto values = parse.Values(key, entry.second, path, numeric);
    axis.size = values.size();
    if (values.generated) {
      axis.generated.push_back(std::move(*values.generated));
    } else {
      for (auto& value : values.listed) axis.listed.push_back({std::move(value)});
    }
    AddKey(key, numeric, parse.At(entry.first, path), "sweep.grid");
    axes_.push_back(std::move(axis));
  }
}

// random: `count` draws of every parameter in [low, high].
void Sweep::ParseRandom(const SweepParser& parse, const YAML::Node& random,
                        const RandomSweepConfig& config) {
  const long long count = config.count;
  const std::uint64_t seed = config.seed;
  const bool uniform = config.method == RandomSweepConfig::Method::kUniform;
  const YAML::Node parameters = random["parameters"];
  if (parameters.size() == 0) {
    parse.Fail(parameters, "sweep.random.parameters",
               "expected at least one key path: [low, high]");
  }
  Axis axis;
  axis.size = static_cast<std::uint64_t>(count);
  // Each key takes the next `count` draws of one SplitMix64 sequence
  // (Latin hypercube: count - 1 for its shuffle, then count), uniform
  // ones computed from their position when a run needs them.
  std::uint64_t draws = 0;
  for (const auto& entry : parameters) {
    const std::string key = entry.first.Scalar();
    const std::string path = "sweep.random.parameters." + key;
    Generated generated;
    generated.path = key;
    std::tie(generated.first, generated.last) = parse.Interval(entry.second, path);
    generated.where = parse.At(entry.second, path);
    generated.size = axis.size;
    if (uniform) {
      generated.kind = Generated::Kind::kUniform;
      generated.seed = seed;
      generated.first_draw = draws;
      draws += axis.size;
    } else {
      DrawLatinHypercube(generated, seed + draws * 0x9e3779b97f4a7c15ull);
      draws += 2 * axis.size - 1;
    }
    axis.generated.push_back(std::move(generated));
    AddKey(key, true, parse.At(entry.first, path), "sweep.random");
  }
  axes_.push_back(std::move(axis));
}

// Latin hypercube: one draw in each of `size` equal strata of [first,
// last), shuffled, from SplitMix64 state `state`.
void Sweep::DrawLatinHypercube(Generated& generated, std::uint64_t state) {
  SplitMix64 from(state);
  std::vector<std::uint64_t> strata(static_cast<std::size_t>(generated.size));
  for (std::size_t i = 0; i < strata.size(); ++i) strata[i] = i;
  for (std::size_t i = strata.size(); i > 1; --i) {
    std::swap(strata[i - 1], strata[from.Below(i)]);
  }
  generated.kind = Generated::Kind::kStored;
  generated.stored.resize(strata.size());
  const double count = static_cast<double>(strata.size());
  for (std::size_t i = 0; i < strata.size(); ++i) {
    const double u = (static_cast<double>(strata[i]) + from.Uniform()) / count;
    generated.stored[i] = generated.first + (generated.last - generated.first) * u;
  }
}

std::vector<Override> Sweep::Run(std::uint64_t index) const {
  // Mixed-radix digits of `index`, the last axis fastest.
  std::vector<std::size_t> digits(axes_.size());
  for (std::size_t a = axes_.size(); a-- > 0;) {
    const std::uint64_t size = axes_[a].size;
    digits[a] = static_cast<std::size_t>(index % size);
    index /= size;
  }
  std::vector<Override> overrides;
  for (std::size_t a = 0; a < axes_.size(); ++a) {
    const Axis& axis = axes_[a];
    if (!axis.listed.empty()) {
      for (const Override& o : axis.listed[digits[a]]) overrides.push_back(o);
    }
    for (const Generated& g : axis.generated) {
      overrides.push_back({g.path, YAML::Node(FormatNumber(g.Value(digits[a]))), g.where});
    }
  }
  return overrides;
}

}  // namespace aquasim::config
