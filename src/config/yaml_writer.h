// Writes the resolved configuration (every key, defaults filled in) as YAML
// from the Visit declaration. The text is stored in results files and reads
// back into the same configuration.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

#include "config/archive.h"

namespace aquasim::config {

class YamlWriter final : public Archive {
 public:
  template <class T>
  static std::string Write(const T& root) {
    YamlWriter writer;
    writer.out_ << YAML::BeginMap;
    T copy = root;
    copy.Visit(writer);
    writer.out_ << YAML::EndMap;
    return std::string(writer.out_.c_str()) + "\n";
  }

  void Number(std::string_view name, double& value, const NumberSpec& spec) override;
  void Integer(std::string_view name, int& value, const IntegerSpec& spec) override;
  void Boolean(std::string_view name, bool& value, const FieldDoc& doc) override;
  void Text(std::string_view name, std::string& value, const FieldDoc& doc) override;
  void Keyword(std::string_view name, std::string& value, const std::vector<std::string>& choices,
               const FieldDoc& doc) override;
  void NumberList(std::string_view name, std::vector<double>& value,
                  const NumberListSpec& spec) override;
  void KeywordList(std::string_view name, std::vector<std::string>& value,
                   const KeywordListSpec& spec) override;

 protected:
  bool BeginSection(std::string_view name, const FieldDoc& doc) override;
  void EndSection() override;
  bool BeginVariant(std::string_view name, const FieldDoc& doc,
                    const std::vector<std::string>& types, std::string& selected) override;
  void BeginAlternative(std::string_view, const char*) override {}
  void EndAlternative() override {}
  void EndVariant() override;

 private:
  YAML::Emitter out_;
};

}  // namespace aquasim::config
