// Collects every leaf key of a config as "dotted.key.path" → value text (the
// same text the resolved YAML holds), for the run table's swept parameters.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "common/concat.h"
#include "config/archive.h"
#include "config/number_format.h"

namespace aquasim::config {

class FlatValues final : public Archive {
 public:
  template <class T>
  static std::map<std::string, std::string> Collect(const T& root) {
    FlatValues archive;
    T copy = root;
    copy.Visit(archive);
    return std::move(archive.values_);
  }

  void Number(std::string_view name, double& value, const NumberSpec&) override {
    Put(name, FormatNumber(value));
  }
  void Integer(std::string_view name, int& value, const IntegerSpec&) override {
    Put(name, std::to_string(value));
  }
  void Boolean(std::string_view name, bool& value, const FieldDoc&) override {
    Put(name, value ? "true" : "false");
  }
  void Text(std::string_view name, std::string& value, const FieldDoc&) override {
    Put(name, value);
  }
  void Keyword(std::string_view name, std::string& value, const std::vector<std::string>&,
               const FieldDoc&) override {
    Put(name, value);
  }
  void NumberList(std::string_view name, std::vector<double>& value,
                  const NumberListSpec&) override {
    std::string text = "[";
    for (std::size_t i = 0; i < value.size(); ++i) {
      text.append(i > 0 ? ", " : "").append(FormatNumber(value[i]));
    }
    Put(name, text + "]");
  }
  void KeywordList(std::string_view name, std::vector<std::string>& value,
                   const KeywordListSpec&) override {
    std::string text = "[";
    for (std::size_t i = 0; i < value.size(); ++i) text.append(i > 0 ? ", " : "").append(value[i]);
    Put(name, text + "]");
  }

 protected:
  bool BeginSection(std::string_view name, const FieldDoc&) override {
    path_.emplace_back(name);
    return true;
  }
  void EndSection() override { path_.pop_back(); }
  bool BeginVariant(std::string_view name, const FieldDoc&, const std::vector<std::string>&,
                    std::string& selected) override {
    path_.emplace_back(name);
    Put("type", selected);
    return true;
  }
  void BeginAlternative(std::string_view, const char*) override {}
  void EndAlternative() override {}
  void EndVariant() override { path_.pop_back(); }

 private:
  void Put(std::string_view name, std::string value) {
    std::string path;
    for (const auto& part : path_) path.append(part).append(".");
    path.append(name);
    values_[path] = std::move(value);
  }
  std::vector<std::string> path_;
  std::map<std::string, std::string> values_;
};

}  // namespace aquasim::config
