// Resolved-configuration YAML writer (see yaml_writer.h).
#include "config/yaml_writer.h"

#include "config/number_format.h"

namespace aquasim::config {

void YamlWriter::Number(std::string_view name, double& value, const NumberSpec&) {
  out_ << YAML::Key << std::string(name) << YAML::Value << FormatNumber(value);
}

void YamlWriter::Integer(std::string_view name, int& value, const IntegerSpec&) {
  out_ << YAML::Key << std::string(name) << YAML::Value << value;
}

void YamlWriter::Boolean(std::string_view name, bool& value, const FieldDoc&) {
  out_ << YAML::Key << std::string(name) << YAML::Value << (value ? "true" : "false");
}

void YamlWriter::Text(std::string_view name, std::string& value, const FieldDoc&) {
  out_ << YAML::Key << std::string(name) << YAML::Value << YAML::DoubleQuoted << value;
}

void YamlWriter::Keyword(std::string_view name, std::string& value, const std::vector<std::string>&,
                         const FieldDoc&) {
  out_ << YAML::Key << std::string(name) << YAML::Value << value;
}

void YamlWriter::NumberList(std::string_view name, std::vector<double>& value,
                            const NumberListSpec&) {
  out_ << YAML::Key << std::string(name) << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const double v : value) out_ << FormatNumber(v);
  out_ << YAML::EndSeq;
}

void YamlWriter::KeywordList(std::string_view name, std::vector<std::string>& value,
                             const KeywordListSpec&) {
  out_ << YAML::Key << std::string(name) << YAML::Value << YAML::Flow << YAML::BeginSeq;
  for (const auto& v : value) out_ << v;
  out_ << YAML::EndSeq;
}

bool YamlWriter::BeginSection(std::string_view name, const FieldDoc&) {
  out_ << YAML::Key << std::string(name) << YAML::Value << YAML::BeginMap;
  return true;
}

void YamlWriter::EndSection() { out_ << YAML::EndMap; }

bool YamlWriter::BeginVariant(std::string_view name, const FieldDoc&,
                              const std::vector<std::string>&, std::string& selected) {
  out_ << YAML::Key << std::string(name) << YAML::Value << YAML::BeginMap;
  out_ << YAML::Key << "type" << YAML::Value << selected;
  return true;
}

void YamlWriter::EndVariant() { out_ << YAML::EndMap; }

}  // namespace aquasim::config
