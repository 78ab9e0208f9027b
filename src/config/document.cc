// Experiment document assembly: extends chains, deep merge, --set (see document.h).
#include "config/document.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "common/bounded_file.h"
#include "common/concat.h"
#include "config/yaml_shape.h"

namespace aquasim::config {
namespace {

SourceLocation MarkIn(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {file, 0, 0};
  return {file, mark.line + 1, mark.column + 1};
}

std::string Child(const std::string& path, const std::string& key) {
  return path.empty() ? key : Concat({path, ".", key});
}

// Rejects duplicate keys anywhere in a file's tree (merging would hide them)
// and records the file of every key.
void Survey(const YAML::Node& node, const std::string& path, const std::string& file,
            Provenance& provenance) {
  if (node.IsMap()) {
    std::vector<std::string> seen;
    for (const auto& entry : node) {
      if (!entry.first.IsScalar()) {
        throw InputError(MarkIn(file, entry.first), path, "keys must be plain words");
      }
      const std::string& key = entry.first.Scalar();
      const std::string key_path = Child(path, key);
      if (std::find(seen.begin(), seen.end(), key) != seen.end()) {
        throw InputError(MarkIn(file, entry.first), key_path,
                         Concat({"duplicate key '", key, "'"}));
      }
      seen.push_back(key);
      provenance.SetFile(key_path, file);
      Survey(entry.second, key_path, file, provenance);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      Survey(node[i], Concat({path, "[", std::to_string(i), "]"}), file, provenance);
    }
  }
}

// Whether `over` selects another alternative than `base` (a different `type`).
bool SwitchesType(const YAML::Node& base, const YAML::Node& over) {
  const YAML::Node a = base["type"], b = over["type"];
  return a && b && a.IsScalar() && b.IsScalar() && a.Scalar() != b.Scalar();
}

// Mappings merge key by key, except that a mapping choosing another `type`
// replaces the base's whole; anything else in `over` replaces `base`. The
// parsed key nodes are inserted themselves, keeping their line and column.
void DeepMerge(YAML::Node base, const YAML::Node& over) {
  for (const auto& entry : over) {
    const std::string& key = entry.first.Scalar();
    YAML::Node existing;
    for (const auto& base_entry : base) {
      if (base_entry.first.Scalar() == key) existing.reset(base_entry.second);
    }
    if (existing.IsDefined() && existing.IsMap() && entry.second.IsMap() &&
        !SwitchesType(existing, entry.second)) {
      DeepMerge(existing, entry.second);
    } else {
      if (existing.IsDefined()) base.remove(key);
      base.force_insert(entry.first, entry.second);
    }
  }
}

// Largest experiment file read [bytes]: a bigger one is a mistake, not an
// experiment, and would cost the YAML parser minutes.
constexpr std::uintmax_t kMaxFileBytes = 10u << 20;

// Rejects text that YAML could not read sensibly: invalid UTF-8, tabs in
// indentation. The location is the offending byte's line and column.
void CheckText(const std::string& text, const std::string& label) {
  int line = 1, column = 1;
  bool indentation = true;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    // UTF-8: the sequence length from the lead byte, then continuation bytes.
    std::size_t length = c < 0x80           ? 1
                         : (c >> 5) == 0x6  ? 2
                         : (c >> 4) == 0xE  ? 3
                         : (c >> 3) == 0x1E ? 4
                                            : 0;
    bool valid = length > 0 && i + length <= text.size();
    for (std::size_t k = 1; valid && k < length; ++k) {
      valid = (static_cast<unsigned char>(text[i + k]) >> 6) == 0x2;
    }
    if (!valid) {
      throw InputError(
          SourceLocation{label, line, column},
          "", "the file is not valid UTF-8 text (byte 0x" + [&] {
            char hex[3];
            std::snprintf(hex, sizeof(hex), "%02x", c);
            return std::string(hex);
          }() + ")");
    }
    if (c == '\t' && indentation) {
      throw InputError(SourceLocation{label, line, column}, "",
                       "a tab in the indentation: YAML indents with spaces only");
    }
    if (c == '\n') {
      ++line;
      column = 1;
      indentation = true;
    } else {
      if (c != ' ' && c != '\t') indentation = false;
      ++column;
    }
    i += length;
  }
}

YAML::Node Parse(const std::string& text, const std::string& label) {
  CheckText(text, label);
  CheckYamlShape(text, label);
  try {
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(SourceLocation{label, e.mark.line + 1, e.mark.column + 1}, "",
                     "YAML syntax error: " + e.msg);
  }
}

}  // namespace

std::string ReadTextFile(const std::string& path, const SourceLocation& asked_from,
                         const std::string& key) {
  const SourceLocation where = asked_from.line > 0 ? asked_from : SourceLocation{path, 0, 0};
  try {
    return ReadBoundedFile(path, kMaxFileBytes);
  } catch (const BoundedFileError& e) {
    switch (e.reason()) {
      case BoundedFileError::Reason::kNotRegular:
        throw InputError(where, key,
                         Concat({"'", path, "' is ", e.what(),
                                 ", not a regular file: experiment files are read from regular "
                                 "files only"}));
      case BoundedFileError::Reason::kTooLarge:
        throw InputError(asked_from.line > 0 ? asked_from : SourceLocation{path, 1, 1}, key,
                         Concat({"'", path, "' is ", e.what(), "; experiment files are limited to ",
                                 std::to_string(kMaxFileBytes >> 20), " MiB"}));
      case BoundedFileError::Reason::kUnreadable:
        break;
    }
    throw UnreadableInput(where, key, Concat({"cannot read '", path, "': ", e.what()}));
  }
}

namespace {

// Reads `path` and, first, the files it extends.
YAML::Node ReadWithBases(const std::string& path, const SourceLocation& asked_from,
                         const TextSource& source, std::vector<std::string>& chain,
                         ExperimentDocument& document) {
  const std::string content = source(path, asked_from, asked_from.line > 0 ? "extends" : "");
  if (document.files.empty()) document.main_text = content;
  document.files.push_back(path);
  YAML::Node root = Parse(content, path);
  if (!root.IsDefined() || root.IsNull()) {
    throw InputError(SourceLocation{path, 1, 1}, "", "the experiment file is empty");
  }
  if (!root.IsMap()) {
    throw InputError(MarkIn(path, root), "", "expected a mapping of keys at the top level");
  }
  Provenance own(path);
  Survey(root, "", path, own);

  YAML::Node merged(YAML::NodeType::Map);
  const YAML::Node extends = root["extends"];
  if (!extends.IsDefined()) {
    Survey(root, "", path, document.provenance);
    return root;
  }
  {
    const SourceLocation where = MarkIn(path, extends);
    if (!extends.IsScalar() || extends.Scalar().empty()) {
      throw InputError(where, "extends", "expected the path of a base experiment file");
    }
    const std::filesystem::path base = std::filesystem::path(path).parent_path() / extends.Scalar();
    std::error_code error;
    const std::string canonical = std::filesystem::weakly_canonical(base, error).string();
    if (std::find(chain.begin(), chain.end(), canonical) != chain.end()) {
      std::string cycle;
      for (const auto& file : chain) cycle += file + " -> ";
      throw InputError(where, "extends", Concat({"extends cycle: ", cycle, canonical}));
    }
    chain.push_back(canonical);
    merged = ReadWithBases(base.string(), where, source, chain, document);
    chain.pop_back();
    root.remove("extends");
  }
  // This file's keys win, and its provenance is recorded over the bases'.
  Survey(root, "", path, document.provenance);
  DeepMerge(merged, root);
  return merged;
}

}  // namespace

void SetPath(YAML::Node root, const std::string& path, const YAML::Node& value,
             const SourceLocation& where, Provenance& provenance) {
  YAML::Node node = root;
  std::string walked;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (key.empty()) throw InputError(where, path, "empty key in the key path");
    walked = Child(walked, key);
    if (dot == std::string::npos) {
      node[key] = value;
      break;
    }
    YAML::Node next = node[key];
    if (!next.IsDefined() || next.IsNull()) {
      node[key] = YAML::Node(YAML::NodeType::Map);
      next.reset(node[key]);
      provenance.SetOverride(walked, where);  // a key this override created
    } else if (!next.IsMap()) {
      throw InputError(
          where, path,
          Concat({"cannot set it: '", walked, "' holds a value, not a mapping of keys"}));
    }
    node.reset(next);  // rebinds; `=` would overwrite the mapping
    start = dot + 1;
  }
  provenance.SetOverride(path, where);
}

void ApplySetArgument(ExperimentDocument& document, const std::string& argument) {
  const SourceLocation where{Concat({"--set ", argument}), 0, 0};
  const auto equals = argument.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw InputError(where, "", "expected key.path=value");
  }
  const std::string path = argument.substr(0, equals);
  if (path.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.") !=
      std::string::npos) {
    throw InputError(where, path, "a key path is dotted words, e.g. model.driver.error_gain");
  }
  if (path == "extends" || path.rfind("extends.", 0) == 0) {
    throw InputError(where, path,
                     "extends cannot be set with --set: the extends chain is read before the "
                     "overrides apply; write it in the experiment file");
  }
  const std::string text = argument.substr(equals + 1);
  YAML::Node value;
  try {
    CheckYamlShape(text, "--set value");
    value = YAML::Load(text);
  } catch (const InputError& e) {
    const std::string syntax = "YAML syntax error: ";
    const std::string& m = e.message();
    throw InputError(where, path,
                     m.rfind(syntax, 0) == 0
                         ? "the value is not valid YAML: " + m.substr(syntax.size())
                         : "the value is not valid here: " + m);
  } catch (const YAML::ParserException& e) {
    throw InputError(where, path, "the value is not valid YAML: " + e.msg);
  }
  if (!value.IsDefined() || value.IsNull()) {
    throw InputError(where, path, "missing value after '='");
  }
  SetPath(document.root, path, value, where, document.provenance);
}

ExperimentDocument AssembleDocument(const std::string& path, const TextSource& source,
                                    const std::vector<std::string>& sets) {
  ExperimentDocument document;
  document.provenance = Provenance(path);
  std::error_code error;
  std::vector<std::string> chain{std::filesystem::weakly_canonical(path, error).string()};
  document.root = ReadWithBases(path, SourceLocation{path, 0, 0}, source, chain, document);
  for (const std::string& set : sets) ApplySetArgument(document, set);
  return document;
}

}  // namespace aquasim::config
