// Writes the key reference of experiment files as Markdown tables from the
// Visit declaration: every key path with its type, unit, default, valid
// range and meaning; one table per `type` alternative of a variant.
// docs/experiment-keys.md is this output, checked in and tested.
#pragma once

#include <string>
#include <vector>

#include "config/archive.h"

namespace aquasim::config {

// A markdown table cell's text: a '|' in it would end the cell.
std::string MarkdownCell(const std::string& text);

class MarkdownWriter final : public Archive {
 public:
  template <class T>
  static std::string Write(const char* title, const char* introduction) {
    MarkdownWriter writer;
    writer.sections_.push_back({"Top-level keys", "", {}});
    writer.current_.push_back(0);
    T root{};
    root.Visit(writer);
    return writer.Render(title, introduction);
  }

  AQUASIM_ARCHIVE_FIELDS(, override)
  void Extension(std::string_view name, const FieldDoc& doc) override;
  void Unsigned(std::string_view name, std::uint64_t& value, const UnsignedSpec& spec) override;
  void KeyedMap(std::string_view name, const KeyedMapSpec& spec) override;
  void MappingList(std::string_view name, const FieldDoc& doc) override;

 protected:
  bool BeginSection(std::string_view name, const FieldDoc& doc) override;
  void EndSection() override;
  bool BeginVariant(std::string_view name, const FieldDoc& doc,
                    const std::vector<std::string>& types, std::string& selected) override;
  void BeginAlternative(std::string_view type, const char* doc) override;
  void EndAlternative() override;
  void EndVariant() override;
  bool VisitsAllAlternatives() const override { return true; }
  bool DescribesGrammars() const override { return true; }

 private:
  struct Row {
    std::string key, type, unit, default_value, range, description;
  };
  struct DocSection {
    std::string heading;
    std::string doc;
    std::vector<Row> rows;
  };

  std::string Path(std::string_view name) const;
  void AddRow(std::string_view name, std::string type, const char* unit, std::string default_value,
              std::string range, const char* doc, bool required);
  std::string Render(const char* title, const char* introduction) const;

  std::vector<std::string> path_;
  std::vector<DocSection> sections_;
  std::vector<std::size_t> current_;  // stack of section indices
};

}  // namespace aquasim::config
