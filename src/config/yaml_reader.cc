// Strict YAML reader (see yaml_reader.h).
#include "config/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "config/number_format.h"
#include "config/number_text.h"

namespace aquasim::config {
namespace {

std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing (null)";
  if (node.IsMap()) return "a mapping";
  if (node.IsSequence()) return "a list";
  if (node.Tag() == "!") return "the quoted string \"" + node.Scalar() + "\"";
  return "'" + node.Scalar() + "'";
}

std::string JoinChoices(const std::vector<std::string>& choices) {
  std::string text;
  for (std::size_t i = 0; i < choices.size(); ++i) {
    if (i > 0) text += ", ";
    text += choices[i];
  }
  return text;
}

std::string RangeText(const NumberSpec& spec) {
  std::string lo = spec.min ? (spec.min_exclusive ? "> " : ">= ") + FormatNumber(*spec.min) : "";
  std::string hi = spec.max ? (spec.max_exclusive ? "< " : "<= ") + FormatNumber(*spec.max) : "";
  if (!lo.empty() && !hi.empty()) return lo + " and " + hi;
  return lo + hi;
}

bool IsPlainScalar(const YAML::Node& node) { return node.IsScalar() && node.Tag() != "!"; }

}  // namespace

std::size_t EditDistance(std::string_view a, std::string_view b) {
  // Optimal string alignment: insertions, deletions, substitutions and swaps
  // of neighbouring letters each count one edit. Keys are short: a full table.
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i) {
    for (std::size_t j = 1; j <= m; ++j) {
      d[i][j] = std::min(
          {d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
      }
    }
  }
  return d[n][m];
}

std::string ClosestMatch(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::numeric_limits<std::size_t>::max();
  for (const auto& candidate : candidates) {
    const std::size_t d = EditDistance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  // Close: at most a third of the word's letters differ (at least one).
  const std::size_t allowed = std::max<std::size_t>(1, word.size() / 3);
  return best_distance <= allowed ? best : "";
}

YamlReader::YamlReader(Provenance provenance, YAML::Node root, bool patch)
    : provenance_(std::move(provenance)), patch_(patch) {
  const SourceLocation where{provenance_.main_file(), 1, 1};
  if (!root.IsDefined() || root.IsNull()) {
    throw InputError(where, "", "the experiment file is empty");
  }
  if (!root.IsMap()) {
    Fail(root, "", "expected a mapping of keys at the top level, got " + Describe(root));
  }
  PushContext(root, "", where);
}

SourceLocation YamlReader::Locate(const std::string& key_path) const {
  std::string path = key_path;
  while (true) {
    const auto it = locations_.find(path);
    if (it != locations_.end()) return it->second;
    const auto cut = path.find_last_of(".[");
    if (cut == std::string::npos) break;
    path.resize(cut);
  }
  return SourceLocation{provenance_.FileOf(key_path), 0, 0};
}

std::string YamlReader::PathOf(std::string_view name) const {
  const std::string& parent = stack_.back().path;
  return parent.empty() ? std::string(name) : parent + "." + std::string(name);
}

SourceLocation YamlReader::Where(const YAML::Node& node, const std::string& path) const {
  // A value placed by a sweep or --set: where that was written.
  if (const auto placed = provenance_.OverrideOf(path)) return *placed;
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) {
    return stack_.empty() ? SourceLocation{provenance_.FileOf(path), 0, 0} : stack_.back().where;
  }
  return SourceLocation{provenance_.FileOf(path), mark.line + 1, mark.column + 1};
}

void YamlReader::Fail(const YAML::Node& node, const std::string& path,
                      const std::string& message) const {
  throw InputError(Where(node, path), path, message);
}

void YamlReader::PushContext(YAML::Node map, std::string path, SourceLocation where) {
  // Reject duplicate and non-scalar keys before anything is read from it.
  if (map.IsDefined() && map.IsMap()) {
    std::map<std::string, int> seen;
    for (const auto& entry : map) {
      const YAML::Node& key = entry.first;
      const std::string key_path = path.empty() ? key.Scalar() : path + "." + key.Scalar();
      if (!key.IsScalar()) {
        Fail(key, path, "keys must be plain words, got " + Describe(key));
      }
      const auto [it, inserted] = seen.emplace(key.Scalar(), key.Mark().line + 1);
      if (!inserted) {
        Fail(key, key_path,
             "duplicate key '" + key.Scalar() + "' (first given on line " +
                 std::to_string(it->second) + ")");
      }
    }
  }
  stack_.push_back(Context{map, std::move(path), std::move(where), {}});
}

void YamlReader::ReadBody(const std::function<void()>& body) {
  // A section of a complete document (root and at least this one open):
  // after an error in it, the contexts the error left open are closed and
  // its own is not checked for unknown keys.
  const std::size_t depth = stack_.size();
  if (depth < 2) {
    body();
    return;
  }
  if (!Leaf(body)) {
    stack_.resize(depth);
    stack_.back().abandoned = true;
  }
}

bool YamlReader::Leaf(const std::function<void()>& read) {
  if (patch_) {
    read();
    return true;
  }
  try {
    read();
    return true;
  } catch (const InputError& e) {
    Collect(e);
    return false;
  }
}

void YamlReader::Collect(const InputError& e) {
  if (errors_.size() < kMaxInputErrors) errors_.push_back(e);
}

void YamlReader::ThrowCollected() const {
  if (errors_.empty()) return;
  if (errors_.size() == 1) throw errors_.front();
  throw InputErrors(errors_);
}

void YamlReader::FinishContext() {
  Context& context = stack_.back();
  if (context.map.IsDefined() && context.map.IsMap() && !context.abandoned) {
    for (const auto& entry : context.map) {
      const std::string& key = entry.first.Scalar();
      if (std::find(context.declared.begin(), context.declared.end(), key) !=
          context.declared.end()) {
        continue;
      }
      const std::string key_path = context.path.empty() ? key : context.path + "." + key;
      const std::string guess = ClosestMatch(key, context.declared);
      std::string message = "unknown key '" + key + "'";
      message += guess.empty() ? "; expected one of: " + JoinChoices(context.declared)
                               : "; did you mean '" + guess + "'?";
      // Every unknown key of the mapping, with the other errors.
      Leaf([&] { Fail(entry.first, key_path, message); });
    }
  }
  stack_.pop_back();
}

YAML::Node YamlReader::Lookup(std::string_view name, bool required) {
  Context& context = stack_.back();
  context.declared.emplace_back(name);
  if (context.map.IsDefined() && context.map.IsMap()) {
    for (const auto& entry : context.map) {
      if (entry.first.Scalar() == name) {
        locations_[PathOf(name)] = Where(entry.first, PathOf(name));
        return entry.second;
      }
    }
  }
  if (required && !patch_) {
    throw InputError(context.where, PathOf(name),
                     "missing required key '" + std::string(name) + "'");
  }
  return YAML::Node(YAML::NodeType::Undefined);
}

double YamlReader::ReadNumber(const YAML::Node& node, const std::string& path,
                              const NumberSpec& spec) const {
  double value = 0.0;
  if (IsPlainScalar(node)) {
    const std::string problem = NumberTextProblem(node.Scalar());
    if (!problem.empty()) Fail(node, path, problem);
  }
  if (!IsPlainScalar(node) || !YAML::convert<double>::decode(node, value)) {
    Fail(node, path, "expected a number, got " + Describe(node));
  }
  if (!std::isfinite(value)) {
    Fail(node, path, "expected a finite number, got " + Describe(node));
  }
  const bool below = spec.min && (spec.min_exclusive ? value <= *spec.min : value < *spec.min);
  const bool above = spec.max && (spec.max_exclusive ? value >= *spec.max : value > *spec.max);
  if (below || above) {
    // (A dimensionless value's unit "1" is not written: "value 1 1".)
    const std::string unit = spec.unit[0] != '\0' && std::string_view(spec.unit) != "1"
                                 ? std::string(" ") + spec.unit
                                 : "";
    Fail(node, path,
         "value " + FormatNumber(value) + unit + " is out of range: must be " + RangeText(spec) +
             unit);
  }
  return value;
}

void YamlReader::Number(std::string_view name, double& value, const NumberSpec& spec) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, spec.required);
    if (node.IsDefined()) value = ReadNumber(node, PathOf(name), spec);
  });
}

void YamlReader::Integer(std::string_view name, int& value, const IntegerSpec& spec) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, spec.required);
    if (!node.IsDefined()) return;
    const std::string path = PathOf(name);
    long long parsed = 0;
    if (IsPlainScalar(node)) {
      const std::string problem = NumberTextProblem(node.Scalar());
      if (!problem.empty()) Fail(node, path, problem);
    }
    if (!IsPlainScalar(node) || !YAML::convert<long long>::decode(node, parsed)) {
      Fail(node, path, "expected a whole number, got " + Describe(node));
    }
    if (parsed < spec.min || parsed > spec.max) {
      Fail(node, path,
           "value " + std::to_string(parsed) + " is out of range: must be >= " +
               std::to_string(spec.min) + " and <= " + std::to_string(spec.max));
    }
    value = static_cast<int>(parsed);
  });
}

void YamlReader::Unsigned(std::string_view name, std::uint64_t& value, const UnsignedSpec& spec) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, spec.required);
    if (!node.IsDefined()) return;
    const std::string path = PathOf(name);
    if (IsPlainScalar(node)) {
      const std::string problem = NumberTextProblem(node.Scalar());
      if (!problem.empty()) Fail(node, path, problem);
    }
    const bool negative = node.IsScalar() && !node.Scalar().empty() && node.Scalar()[0] == '-';
    if (!IsPlainScalar(node) || negative || !YAML::convert<std::uint64_t>::decode(node, value)) {
      Fail(node, path, "expected a whole number >= 0, got " + Describe(node));
    }
  });
}

void YamlReader::KeyedMap(std::string_view name, const KeyedMapSpec& spec) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, spec.required);
    if (node.IsDefined() && !node.IsMap()) {
      Fail(node, PathOf(name),
           std::string("expected a mapping of key paths to ") +
               (spec.values == KeyedValues::kInterval ? "[low, high]"
                : spec.values == KeyedValues::kNumber ? "numbers"
                                                      : "values") +
               ", got " + Describe(node));
    }
  });
}

void YamlReader::MappingList(std::string_view name, const FieldDoc& doc) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, doc.required);
    if (node.IsDefined() && (!node.IsSequence() || node.size() == 0)) {
      Fail(node, PathOf(name), "expected a non-empty list of {key.path: value} sets");
    }
  });
}

void YamlReader::Boolean(std::string_view name, bool& value, const FieldDoc& doc) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, doc.required);
    if (!node.IsDefined()) return;
    if (!IsPlainScalar(node) || !YAML::convert<bool>::decode(node, value)) {
      Fail(node, PathOf(name), "expected true or false, got " + Describe(node));
    }
  });
}

void YamlReader::Text(std::string_view name, std::string& value, const FieldDoc& doc) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, doc.required);
    if (!node.IsDefined()) return;
    if (!node.IsScalar()) {
      Fail(node, PathOf(name), "expected text, got " + Describe(node));
    }
    value = node.Scalar();
  });
}

std::string YamlReader::ReadKeyword(const YAML::Node& node, const std::string& path,
                                    const std::vector<std::string>& choices) const {
  if (!node.IsScalar()) {
    Fail(node, path,
         (choices.empty() ? std::string("expected a name")
                          : "expected one of " + JoinChoices(choices)) +
             ", got " + Describe(node));
  }
  const std::string& word = node.Scalar();
  if (choices.empty() || std::find(choices.begin(), choices.end(), word) != choices.end()) {
    return word;
  }
  const std::string guess = ClosestMatch(word, choices);
  Fail(node, path,
       "unknown value '" + word + "'" + (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
           " Expected one of: " + JoinChoices(choices));
}

void YamlReader::Keyword(std::string_view name, std::string& value,
                         const std::vector<std::string>& choices, const FieldDoc& doc) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, doc.required);
    if (node.IsDefined()) value = ReadKeyword(node, PathOf(name), choices);
  });
}

void YamlReader::NumberList(std::string_view name, std::vector<double>& value,
                            const NumberListSpec& spec) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, spec.required);
    if (!node.IsDefined()) return;
    const std::string path = PathOf(name);
    if (!node.IsSequence()) {
      Fail(node, path, "expected a list of numbers, got " + Describe(node));
    }
    if (node.size() < spec.min_items || node.size() > spec.max_items) {
      Fail(node, path,
           "expected between " + std::to_string(spec.min_items) + " and " +
               std::to_string(spec.max_items) + " numbers, got " + std::to_string(node.size()));
    }
    NumberSpec element{.doc = spec.doc, .unit = spec.unit, .min = spec.min, .max = spec.max};
    std::vector<double> parsed;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string element_path = path + "[" + std::to_string(i) + "]";
      parsed.push_back(ReadNumber(node[i], element_path, element));
      locations_[element_path] = Where(node[i], element_path);
    }
    value = std::move(parsed);
  });
}

void YamlReader::KeywordList(std::string_view name, std::vector<std::string>& value,
                             const KeywordListSpec& spec) {
  Leaf([&] {
    const YAML::Node node = Lookup(name, spec.required);
    if (!node.IsDefined()) return;
    const std::string path = PathOf(name);
    if (!node.IsSequence()) {
      Fail(node, path, "expected a list, got " + Describe(node));
    }
    std::vector<std::string> parsed;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string element_path = path + "[" + std::to_string(i) + "]";
      std::string word = ReadKeyword(node[i], element_path, spec.choices);
      if (std::find(parsed.begin(), parsed.end(), word) != parsed.end()) {
        Fail(node[i], element_path, "'" + word + "' is listed twice");
      }
      locations_[element_path] = Where(node[i], element_path);
      parsed.push_back(std::move(word));
    }
    value = std::move(parsed);
  });
}

bool YamlReader::BeginSection(std::string_view name, const FieldDoc& doc) {
  const YAML::Node node = Lookup(name, doc.required);
  const std::string path = PathOf(name);
  if (node.IsDefined() && !node.IsMap()) {
    Fail(node, path, "expected a mapping of keys, got " + Describe(node));
  }
  if (patch_ && !node.IsDefined()) return false;
  // An absent section is read as an empty one, so that its required keys
  // are still reported (at the enclosing section).
  const SourceLocation where = node.IsDefined() ? Where(node, path) : stack_.back().where;
  PushContext(node, path, where);
  return true;
}

bool YamlReader::BeginOptionalSection(std::string_view name, const FieldDoc& doc) {
  const YAML::Node node = Lookup(name, doc.required);
  if (!node.IsDefined()) return false;
  const std::string path = PathOf(name);
  if (!node.IsMap()) Fail(node, path, "expected a mapping of keys, got " + Describe(node));
  PushContext(node, path, Where(node, path));
  return true;
}

bool YamlReader::VisitsOptional(std::string_view name, bool present) {
  // In the file: read it (into what the struct holds, for a patch).
  if (Lookup(name, false).IsDefined()) return true;
  return patch_ && present;
}

void YamlReader::EndSection() { FinishContext(); }

bool YamlReader::BeginVariant(std::string_view name, const FieldDoc& doc,
                              const std::vector<std::string>& types, std::string& selected) {
  const YAML::Node node = Lookup(name, doc.required);
  const std::string path = PathOf(name);
  if (!node.IsDefined()) return false;
  if (!node.IsMap()) {
    Fail(node, path,
         "expected a mapping with a 'type' key (one of " + JoinChoices(types) + "), got " +
             Describe(node));
  }
  PushContext(node, path, Where(node, path));
  const YAML::Node type = Lookup("type", false);
  if (!type.IsDefined() && !patch_) {
    // Its other keys depend on which alternative it is (a --set or a sweep
    // of one of them into a section the base lacks).
    throw InputError(Where(node, path), path + ".type",
                     "missing required key 'type': " + path + " is one of " + JoinChoices(types) +
                         " and its other keys depend on which: give " + path + ".type too");
  }
  if (type.IsDefined()) selected = ReadKeyword(type, path + ".type", types);
  return true;
}

void YamlReader::EndVariant() { FinishContext(); }

}  // namespace aquasim::config
