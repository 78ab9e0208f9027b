// The resolved-configuration writer gives exactly the text of yaml-cpp's
// emitter (the reference below is the emitter-based writer it replaced), so
// run ids, which hash that text, are unchanged; and the text reads back.
#include "config/yaml_writer.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "config/experiment_loader.h"
#include "config/number_format.h"

namespace aquasim::config {
namespace {

class ReferenceYamlWriter final : public Archive {
 public:
  template <class T>
  static std::string Write(const T& root) {
    ReferenceYamlWriter writer;
    writer.out_ << YAML::BeginMap;
    T copy = root;
    copy.Visit(writer);
    writer.out_ << YAML::EndMap;
    return std::string(writer.out_.c_str()) + "\n";
  }
  void Number(std::string_view name, double& value, const NumberSpec&) override {
    out_ << YAML::Key << std::string(name) << YAML::Value << FormatNumber(value);
  }
  void Integer(std::string_view name, int& value, const IntegerSpec&) override {
    out_ << YAML::Key << std::string(name) << YAML::Value << value;
  }
  void Boolean(std::string_view name, bool& value, const FieldDoc&) override {
    out_ << YAML::Key << std::string(name) << YAML::Value << (value ? "true" : "false");
  }
  void Text(std::string_view name, std::string& value, const FieldDoc&) override {
    out_ << YAML::Key << std::string(name) << YAML::Value << YAML::DoubleQuoted << value;
  }
  void Keyword(std::string_view name, std::string& value, const std::vector<std::string>&,
               const FieldDoc&) override {
    out_ << YAML::Key << std::string(name) << YAML::Value << value;
  }
  void NumberList(std::string_view name, std::vector<double>& value,
                  const NumberListSpec&) override {
    out_ << YAML::Key << std::string(name) << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const double v : value) out_ << FormatNumber(v);
    out_ << YAML::EndSeq;
  }
  void KeywordList(std::string_view name, std::vector<std::string>& value,
                   const KeywordListSpec&) override {
    out_ << YAML::Key << std::string(name) << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& v : value) out_ << v;
    out_ << YAML::EndSeq;
  }

 protected:
  bool BeginSection(std::string_view name, const FieldDoc&) override {
    out_ << YAML::Key << std::string(name) << YAML::Value << YAML::BeginMap;
    return true;
  }
  void EndSection() override { out_ << YAML::EndMap; }
  bool BeginVariant(std::string_view name, const FieldDoc&, const std::vector<std::string>&,
                    std::string& selected) override {
    out_ << YAML::Key << std::string(name) << YAML::Value << YAML::BeginMap;
    out_ << YAML::Key << "type" << YAML::Value << selected;
    return true;
  }
  void BeginAlternative(std::string_view, const char*) override {}
  void EndAlternative() override {}
  void EndVariant() override { out_ << YAML::EndMap; }

 private:
  YAML::Emitter out_;
};

TEST(YamlWriter, GivesYamlCppsTextForEveryExperimentFile) {
  int files = 0;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(AQUASIM_SOURCE_DIR) / "experiments")) {
    if (entry.path().extension() != ".yaml" || entry.path().parent_path().filename() == "base") {
      continue;
    }
    const Experiment experiment = Experiment::Load(entry.path().string());
    for (std::uint64_t i = 0; i < std::min<std::uint64_t>(experiment.RunCount(), 8); ++i) {
      const ExperimentConfig config = experiment.LoadRun(i).config;
      EXPECT_EQ(YamlWriter::Write(config), ReferenceYamlWriter::Write(config))
          << entry.path() << " run " << i;
    }
    ++files;
  }
  EXPECT_GE(files, 15);
}

TEST(YamlWriter, QuotesTextLikeYamlCppAndReadsBack) {
  ExperimentConfig config =
      LoadExperiment(std::string(AQUASIM_SOURCE_DIR) + "/experiments/thesis/fig6_5b.yaml").config;
  for (const char* text : {"", "plain words", "a \"quoted\" \\ backslash", "tab\there",
                           "two\nlines", "Unicode: \xc3\xa9 \xe2\x86\x92", "# not a comment",
                           "- not a list", "colon: inside", "bell \x07"}) {
    config.description = text;
    const std::string written = YamlWriter::Write(config);
    EXPECT_EQ(written, ReferenceYamlWriter::Write(config)) << text;
    EXPECT_EQ(YAML::Load(written)["description"].as<std::string>(), text);
  }
  const LoadedExperiment back = LoadExperimentText(YamlWriter::Write(config), "written.yaml");
  EXPECT_EQ(back.config.description, config.description);
}

}  // namespace
}  // namespace aquasim::config
