// Markdown key reference generation (see markdown_writer.h).
#include "config/markdown_writer.h"

#include "common/concat.h"
#include "config/number_format.h"

namespace aquasim::config {
namespace {

std::string Join(const std::vector<std::string>& words, const char* separator) {
  std::string text;
  for (const auto& word : words) text += (text.empty() ? "" : separator) + word;
  return text;
}

std::string Range(const std::optional<double>& min, const std::optional<double>& max,
                  bool min_exclusive, bool max_exclusive) {
  std::vector<std::string> parts;
  if (min) parts.push_back((min_exclusive ? "> " : ">= ") + FormatNumber(*min));
  if (max) parts.push_back((max_exclusive ? "< " : "<= ") + FormatNumber(*max));
  return Join(parts, ", ");
}

}  // namespace

std::string MarkdownCell(const std::string& text) {
  std::string cell;
  for (const char c : text) {
    if (c == '|') cell += '\\';
    cell += c;
  }
  return cell;
}

std::string MarkdownWriter::Path(std::string_view name) const {
  std::vector<std::string> parts = path_;
  parts.emplace_back(name);
  return Join(parts, ".");
}

void MarkdownWriter::AddRow(std::string_view name, std::string type, const char* unit,
                            std::string default_value, std::string range, const char* doc,
                            bool required) {
  sections_[current_.back()].rows.push_back({Concat({"`", Path(name), "`"}), std::move(type), unit,
                                             required ? "**required**" : std::move(default_value),
                                             std::move(range), doc});
}

void MarkdownWriter::Number(std::string_view name, double& value, const NumberSpec& spec) {
  AddRow(name, "number", spec.unit, FormatNumber(value),
         Range(spec.min, spec.max, spec.min_exclusive, spec.max_exclusive), spec.doc,
         spec.required);
}

void MarkdownWriter::Integer(std::string_view name, int& value, const IntegerSpec& spec) {
  AddRow(name, "integer", "", std::to_string(value),
         ">= " + std::to_string(spec.min) + ", <= " + std::to_string(spec.max), spec.doc,
         spec.required);
}

void MarkdownWriter::Boolean(std::string_view name, bool& value, const FieldDoc& doc) {
  AddRow(name, "boolean", doc.unit, value ? "true" : "false", "", doc.doc, doc.required);
}

void MarkdownWriter::Text(std::string_view name, std::string& value, const FieldDoc& doc) {
  AddRow(name, "text", doc.unit, value.empty() ? "\"\"" : value, "", doc.doc, doc.required);
}

void MarkdownWriter::Keyword(std::string_view name, std::string& value,
                             const std::vector<std::string>& choices, const FieldDoc& doc) {
  AddRow(name, "keyword", doc.unit, value, "one of " + Join(choices, ", "), doc.doc, doc.required);
}

void MarkdownWriter::NumberList(std::string_view name, std::vector<double>& value,
                                const NumberListSpec& spec) {
  std::vector<std::string> items;
  for (const double v : value) items.push_back(FormatNumber(v));
  std::string range =
      std::to_string(spec.min_items) + " to " + std::to_string(spec.max_items) + " items";
  const std::string bounds = Range(spec.min, spec.max, false, false);
  if (!bounds.empty()) range += ", each " + bounds;
  AddRow(name, "list of numbers", spec.unit, Concat({"[", Join(items, ", "), "]"}), range, spec.doc,
         spec.required);
}

void MarkdownWriter::KeywordList(std::string_view name, std::vector<std::string>& value,
                                 const KeywordListSpec& spec) {
  AddRow(name, "list of keywords", "", Concat({"[", Join(value, ", "), "]"}),
         spec.choices.empty() ? "" : "each one of " + Join(spec.choices, ", "), spec.doc,
         spec.required);
}

void MarkdownWriter::Extension(std::string_view name, const FieldDoc& doc) {
  AddRow(name, "text", "", "none", "see experiment-format.md", doc.doc, doc.required);
}

void MarkdownWriter::Unsigned(std::string_view name, std::uint64_t& value,
                              const UnsignedSpec& spec) {
  AddRow(name, "integer", "", std::to_string(value), ">= 0", spec.doc, spec.required);
}

void MarkdownWriter::KeyedMap(std::string_view name, const KeyedMapSpec& spec) {
  AddRow(name, "mapping", "", "none",
         spec.values == KeyedValues::kInterval ? "key path: [low, high]"
         : spec.values == KeyedValues::kNumber
             ? "key path: number"
             : "key path: [values] or {linspace: [first, last, count]} or {logspace: ...}",
         spec.doc, spec.required);
}

void MarkdownWriter::MappingList(std::string_view name, const FieldDoc& doc) {
  AddRow(name, "list of mappings", "", "none", "each {key.path: value, ...}", doc.doc,
         doc.required);
}

bool MarkdownWriter::BeginSection(std::string_view name, const FieldDoc&) {
  path_.emplace_back(name);
  return true;
}

void MarkdownWriter::EndSection() { path_.pop_back(); }

bool MarkdownWriter::BeginVariant(std::string_view name, const FieldDoc& doc,
                                  const std::vector<std::string>& types, std::string& selected) {
  AddRow(name, "mapping", "", "type: " + selected, "type: one of " + Join(types, ", "), doc.doc,
         doc.required);
  path_.emplace_back(name);
  return true;
}

void MarkdownWriter::BeginAlternative(std::string_view type, const char* doc) {
  sections_.push_back({Concat({"`", Join(path_, "."), "` with `type: ", type, "`"}), doc, {}});
  current_.push_back(sections_.size() - 1);
}

void MarkdownWriter::EndAlternative() { current_.pop_back(); }

void MarkdownWriter::EndVariant() { path_.pop_back(); }

std::string MarkdownWriter::Render(const char* title, const char* introduction) const {
  std::string out = std::string("# ") + title + "\n\n" + introduction + "\n";
  for (const DocSection& section : sections_) {
    out += "\n## " + section.heading + "\n\n";
    if (!section.doc.empty()) out += section.doc + ".\n\n";
    if (section.rows.empty()) {
      out += "No further keys.\n";
      continue;
    }
    out += "| key | type | unit | default | valid | meaning |\n";
    out += "| --- | --- | --- | --- | --- | --- |\n";
    for (const Row& row : section.rows) {
      out += Concat({"| ", row.key, " | ", row.type, " | ", row.unit, " | ", row.default_value,
                     " | ", row.range, " | ", MarkdownCell(row.description), " |\n"});
    }
  }
  return out;
}

}  // namespace aquasim::config
