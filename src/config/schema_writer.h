// Writes the JSON Schema (draft-07) of a config struct from its Visit
// declaration: types, ranges, units (as "x-unit"), defaults, required keys,
// and `type`-selected alternatives as oneOf.
#pragma once

#include <string>
#include <vector>

#include "config/archive.h"
#include "config/json.h"

namespace aquasim::config {

class SchemaWriter final : public Archive {
 public:
  template <class T>
  static Json Write(const char* title, const char* description) {
    SchemaWriter writer;
    writer.Push("", false);
    T root{};
    root.Visit(writer);
    Json schema = Json::MakeObject();
    schema["$schema"] = "http://json-schema.org/draft-07/schema#";
    schema["title"] = title;
    schema["description"] = description;
    for (auto& [key, value] : writer.Pop().object) schema[key] = std::move(value);
    return schema;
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
  // An object schema under construction.
  struct Frame {
    std::string name;
    bool required = false;
    Json object = Json::MakeObject();
    Json properties = Json::MakeObject();
    std::vector<std::string> required_keys;
  };
  struct Finished {
    std::string name;
    bool required;
    Json::Object object;
  };

  void Push(std::string name, bool required, const FieldDoc* doc = nullptr);
  Finished Pop();
  void Add(std::string_view name, bool required, Json schema);
  static Json Described(const char* doc, const char* unit);
  static void AddBounds(Json& schema, const std::optional<double>& min,
                        const std::optional<double>& max, bool min_exclusive, bool max_exclusive);

  std::vector<Frame> stack_;
  // Variants under construction: their oneOf lists.
  struct VariantFrame {
    std::string name;
    bool required;
    Json schema;
  };
  std::vector<VariantFrame> variants_;
};

}  // namespace aquasim::config
