// Resolved-configuration YAML writer (see yaml_writer.h).
#include "config/yaml_writer.h"

#include <yaml-cpp/yaml.h>

#include "config/number_format.h"

namespace aquasim::config {
namespace {

// Text yaml-cpp writes as a plain scalar unchanged in block and flow
// context: identifiers and numbers (what keys, keywords and FormatNumber
// give).
bool SafePlain(std::string_view text) {
  if (text.empty()) return false;
  for (const char c : text) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '+' || c == '-';
    if (!ok) return false;
  }
  // A leading '-' must not be followed by a blank (it is not: no blanks).
  return text != "-";
}

// yaml-cpp's rendering of a scalar, for anything not SafePlain.
std::string Emitted(const std::string& value, bool double_quoted) {
  YAML::Emitter out;
  if (double_quoted) out << YAML::DoubleQuoted;
  out << value;
  return out.c_str();
}

std::string Plain(std::string_view text) {
  return SafePlain(text) ? std::string(text) : Emitted(std::string(text), false);
}

std::string DoubleQuoted(const std::string& value) {
  // Printable ASCII needs only \" and \\; the rest goes through yaml-cpp.
  std::string quoted = "\"";
  for (const char c : value) {
    if (c < 0x20 || c > 0x7e) return Emitted(value, true);
    if (c == '"' || c == '\\') quoted += '\\';
    quoted += c;
  }
  return quoted + "\"";
}

}  // namespace

void YamlWriter::Key(std::string_view name) {
  if (!empty_.empty()) empty_.back() = false;
  if (!out_.empty()) out_ += '\n';
  out_.append(2 * empty_.size(), ' ');
  out_ += Plain(name);
  out_ += ':';
}

void YamlWriter::Entry(std::string_view name, std::string_view value) {
  Key(name);
  out_ += ' ';
  out_ += value;
}

void YamlWriter::Open(std::string_view name) {
  Key(name);
  empty_.push_back(true);
}

void YamlWriter::Close() {
  const bool empty = empty_.back();
  if (empty) {
    out_ += '\n';
    out_.append(2 * empty_.size(), ' ');
    out_ += "{}";
  }
  empty_.pop_back();
}

void YamlWriter::Number(std::string_view name, double& value, const NumberSpec&) {
  Entry(name, Plain(FormatNumber(value)));
}

void YamlWriter::Integer(std::string_view name, int& value, const IntegerSpec&) {
  Entry(name, std::to_string(value));
}

void YamlWriter::Boolean(std::string_view name, bool& value, const FieldDoc&) {
  Entry(name, value ? "true" : "false");
}

void YamlWriter::Text(std::string_view name, std::string& value, const FieldDoc&) {
  Entry(name, DoubleQuoted(value));
}

void YamlWriter::Keyword(std::string_view name, std::string& value, const std::vector<std::string>&,
                         const FieldDoc&) {
  Entry(name, Plain(value));
}

void YamlWriter::NumberList(std::string_view name, std::vector<double>& value,
                            const NumberListSpec&) {
  std::string list = "[";
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (i > 0) list += ", ";
    list += FormatNumber(value[i]);
  }
  Entry(name, list + "]");
}

void YamlWriter::KeywordList(std::string_view name, std::vector<std::string>& value,
                             const KeywordListSpec&) {
  std::string list = "[";
  for (std::size_t i = 0; i < value.size(); ++i) {
    if (!SafePlain(value[i])) {
      // Quoting rules differ inside a flow list: let yaml-cpp write it all.
      YAML::Emitter out;
      out << YAML::Flow << YAML::BeginSeq;
      for (const auto& v : value) out << v;
      out << YAML::EndSeq;
      Entry(name, out.c_str());
      return;
    }
    if (i > 0) list += ", ";
    list += value[i];
  }
  Entry(name, list + "]");
}

bool YamlWriter::BeginSection(std::string_view name, const FieldDoc&) {
  Open(name);
  return true;
}

void YamlWriter::EndSection() { Close(); }

bool YamlWriter::BeginVariant(std::string_view name, const FieldDoc&,
                              const std::vector<std::string>&, std::string& selected) {
  Open(name);
  Entry("type", Plain(selected));
  return true;
}

void YamlWriter::EndVariant() { Close(); }

}  // namespace aquasim::config
