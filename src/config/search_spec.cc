// Parsing of the `search` section (see search_spec.h).
#include "config/search_spec.h"

#include <algorithm>

#include "common/concat.h"
#include "config/node_reader.h"
#include "config/number_format.h"
#include "config/yaml_reader.h"

namespace aquasim::config {
namespace {

// Documents holding only the search (or one constraint), for the strict reader.
struct SearchDocument {
  SearchConfig search;
  template <class A>
  void Visit(A& a) {
    a.Section("search", search, {.doc = "the search"});
  }
};
struct CriterionDocument {
  CriterionConfig criterion;
  std::string name;
  template <class A>
  void Visit(A& a) {
    a.Section(name, criterion, {.doc = "a criterion"});
  }
};

// The criterion `config` read at key path `path` (its keys located by `reader`).
// `node` is the criterion's mapping (which keys it gives).
CriterionSpec MakeCriterion(const CriterionConfig& config, const YAML::Node& node,
                            const YamlReader& reader, const std::string& path) {
  CriterionSpec spec;
  spec.path = path;
  spec.where = reader.Locate(path);
  const auto given = [&](const char* key) { return node.IsMap() && node[key].IsDefined(); };
  const bool at_most = given("at_most"), at_least = given("at_least");
  if (!config.status.empty()) {
    if (!config.metric.empty() || at_most || at_least || given("item")) {
      throw InputError(spec.where, path,
                       "give either `status: ok` or a `metric` with `at_most` or `at_least`, "
                       "not both");
    }
    return spec;
  }
  if (config.metric.empty()) {
    throw InputError(spec.where, path,
                     "missing the test: `status: ok`, or a `metric` with `at_most` or `at_least`");
  }
  if (at_most == at_least) {
    throw InputError(reader.Locate(path + ".metric"), path,
                     "give one of `at_most` and `at_least` for metric '" + config.metric + "'");
  }
  spec.kind = at_most ? CriterionSpec::Kind::kAtMost : CriterionSpec::Kind::kAtLeast;
  spec.threshold = at_most ? config.at_most : config.at_least;
  spec.metric = config.metric;
  spec.metric_where = reader.Locate(path + ".metric");
  spec.item = given("item") ? config.item : -1;
  return spec;
}

// The [low, high] mapping at `path` ("search.minimize.parameters").
std::vector<SearchParameter> ReadBox(const NodeReader& read, const YAML::Node& node,
                                     const std::string& path) {
  if (!node || node.size() == 0)
    read.Fail(node, path, "expected at least one key path: [low, high]");
  std::vector<SearchParameter> parameters;
  for (const auto& entry : node) {
    SearchParameter parameter;
    parameter.path = entry.first.Scalar();
    const std::string key_path = path + "." + parameter.path;
    std::tie(parameter.low, parameter.high) = read.Interval(entry.second, key_path);
    parameter.start = 0.5 * (parameter.low + parameter.high);
    parameter.where = read.At(entry.second, key_path);
    parameters.push_back(parameter);
  }
  return parameters;
}

void ReadStart(const NodeReader& read, const YAML::Node& node, const std::string& path,
               std::vector<SearchParameter>& parameters) {
  if (!node) return;
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    const std::string key_path = path + "." + key;
    const auto found = std::find_if(parameters.begin(), parameters.end(),
                                    [&](const SearchParameter& p) { return p.path == key; });
    if (found == parameters.end()) {
      read.Fail(entry.first, key_path, "'" + key + "' is not one of the searched parameters");
    }
    const double value = read.Number(entry.second, key_path);
    if (value < found->low || value > found->high) {
      read.Fail(entry.second, key_path,
                "the start " + FormatNumber(value) + " is outside the box [" +
                    FormatNumber(found->low) + ", " + FormatNumber(found->high) + "]");
    }
    found->start = value;
  }
}

void ReadBisect(const BisectConfig& config, const YAML::Node& node, const YamlReader& reader,
                SearchSpec& spec) {
  const std::string path = "search.bisect";
  SearchParameter parameter;
  parameter.path = config.parameter;
  parameter.where = reader.Locate(path + ".parameter");
  parameter.low = std::min(config.bracket[0], config.bracket[1]);
  parameter.high = std::max(config.bracket[0], config.bracket[1]);
  if (!(parameter.low < parameter.high)) {
    throw InputError(reader.Locate(path + ".bracket"), path + ".bracket",
                     "the bracket's ends must differ");
  }
  if (config.tolerance >= parameter.high - parameter.low) {
    throw InputError(reader.Locate(path + ".tolerance"), path + ".tolerance",
                     "the tolerance " + FormatNumber(config.tolerance) +
                         " is not smaller than the bracket (" +
                         FormatNumber(parameter.high - parameter.low) + " wide)");
  }
  spec.parameters = {parameter};
  spec.accept = MakeCriterion(config.accept, node["accept"], reader, path + ".accept");
  spec.tolerance = config.tolerance;
  spec.points_per_round = config.points_per_round;
}

void ReadMinimize(const SearchConfig& config, const YamlReader& reader, const NodeReader& read,
                  const YAML::Node& node, SearchSpec& spec, const Provenance& provenance) {
  const std::string path = "search.minimize";
  spec.config = config.minimize;
  spec.objective = config.minimize.metric;
  spec.objective_where = reader.Locate(path + ".metric");
  spec.parameters = ReadBox(read, node["parameters"], path + ".parameters");
  ReadStart(read, node["start"], path + ".start", spec.parameters);
  if (const YAML::Node constraints = node["constraints"]) {
    for (std::size_t i = 0; i < constraints.size(); ++i) {
      CriterionDocument document;
      document.name = Concat({path, ".constraints[", std::to_string(i), "]"});
      // The constraint as the only key of a document: its key path names it.
      YAML::Node root(YAML::NodeType::Map);
      root.force_insert(YAML::Node(document.name), constraints[i]);
      YamlReader constraint_reader(provenance, root);
      constraint_reader.ReadRoot(document);
      spec.constraints.push_back(
          MakeCriterion(document.criterion, constraints[i], constraint_reader, document.name));
    }
  }
  if (spec.config.method == MinimizeConfig::Method::kBobyqa && !spec.constraints.empty()) {
    throw InputError(reader.Locate(path + ".method"), path + ".method",
                     "bobyqa takes no constraints; use cobyla, sbplx or neldermead");
  }
}

}  // namespace

SearchSpec ParseSearch(const YAML::Node& node, const Provenance& provenance) {
  const NodeReader read(provenance.FileOf("search"), &provenance);
  read.RequireMap(node, "search");
  SearchDocument document;
  YAML::Node root(YAML::NodeType::Map);
  root.force_insert(YAML::Node("search"), node);
  YamlReader reader(provenance, root);
  reader.ReadRoot(document);
  SearchSpec spec;
  spec.where = read.At(node, "search");
  const bool bisect = static_cast<bool>(node["bisect"]);
  if (bisect == static_cast<bool>(node["minimize"])) {
    read.Fail(node, "search", "give one of `bisect` and `minimize`");
  }
  if (bisect) {
    spec.kind = SearchSpec::Kind::kBisect;
    ReadBisect(document.search.bisect, node["bisect"], reader, spec);
  } else {
    spec.kind = SearchSpec::Kind::kMinimize;
    ReadMinimize(document.search, reader, read, node["minimize"], spec, provenance);
  }
  return spec;
}

std::string CriterionSpec::Describe(const sim::MetricsLayout& layout) const {
  if (kind == Kind::kStatusOk) return "status ok";
  std::string text = metric;
  if (item_metric) {
    text += item < 0 ? " of every " + layout.item_name
                     : " of " + layout.item_name + " " + std::to_string(item);
  }
  return text + (kind == Kind::kAtMost ? " <= " : " >= ") + FormatNumber(threshold);
}

void CriterionSpec::Resolve(const sim::MetricsLayout& layout) {
  if (kind == Kind::kStatusOk) return;
  std::vector<std::string> names;
  const auto has = [&](const std::vector<sim::MetricColumn>& columns) {
    bool found = false;
    for (const auto& column : columns) {
      names.push_back(column.name);
      found = found || column.name == metric;
    }
    return found;
  };
  const bool run = has(layout.run);
  const bool per_item = has(layout.item);
  if (!run && !per_item) {
    const std::string guess = ClosestMatch(metric, names);
    throw InputError(metric_where, path + ".metric",
                     "unknown metric '" + metric + "'" +
                         (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
                         " (docs/signals.md lists each model's metrics)");
  }
  item_metric = !run;
  if (run && item >= 0) {
    throw InputError(metric_where, path + ".item",
                     "'" + metric + "' is a run metric: it has no items");
  }
}

void SearchSpec::Resolve(const sim::MetricsLayout& layout) {
  if (kind == Kind::kBisect) {
    accept.Resolve(layout);
    return;
  }
  CriterionSpec objective_spec;
  objective_spec.kind = CriterionSpec::Kind::kAtMost;
  objective_spec.metric = objective;
  objective_spec.metric_where = objective_where;
  objective_spec.path = "search.minimize";
  objective_spec.Resolve(layout);
  if (objective_spec.item_metric) {
    throw InputError(objective_where, "search.minimize.metric",
                     "'" + objective + "' is a per-" + layout.item_name +
                         " metric: the objective must be a run metric");
  }
  for (CriterionSpec& constraint : constraints) constraint.Resolve(layout);
}

}  // namespace aquasim::config
