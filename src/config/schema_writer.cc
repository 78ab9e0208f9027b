// JSON Schema generation from Visit declarations (see schema_writer.h).
#include "config/schema_writer.h"

#include "common/errors.h"

namespace aquasim::config {

Json SchemaWriter::Described(const char* doc, const char* unit) {
  Json schema = Json::MakeObject();
  std::string text = doc;
  if (unit[0] != '\0') text += " [" + std::string(unit) + "]";
  schema["description"] = text;
  if (unit[0] != '\0') schema["x-unit"] = unit;
  return schema;
}

void SchemaWriter::AddBounds(Json& schema, const std::optional<double>& min,
                             const std::optional<double>& max, bool min_exclusive,
                             bool max_exclusive) {
  if (min) schema[min_exclusive ? "exclusiveMinimum" : "minimum"] = *min;
  if (max) schema[max_exclusive ? "exclusiveMaximum" : "maximum"] = *max;
}

void SchemaWriter::Add(std::string_view name, bool required, Json schema) {
  Frame& frame = stack_.back();
  frame.properties[std::string(name)] = std::move(schema);
  if (required) frame.required_keys.emplace_back(name);
}

void SchemaWriter::Number(std::string_view name, double& value, const NumberSpec& spec) {
  Json schema = Described(spec.doc, spec.unit);
  schema["type"] = "number";
  AddBounds(schema, spec.min, spec.max, spec.min_exclusive, spec.max_exclusive);
  if (!spec.required) schema["default"] = value;
  Add(name, spec.required, std::move(schema));
}

void SchemaWriter::Integer(std::string_view name, int& value, const IntegerSpec& spec) {
  Json schema = Described(spec.doc, "");
  schema["type"] = "integer";
  schema["minimum"] = spec.min;
  schema["maximum"] = spec.max;
  if (!spec.required) schema["default"] = value;
  Add(name, spec.required, std::move(schema));
}

void SchemaWriter::Boolean(std::string_view name, bool& value, const FieldDoc& doc) {
  Json schema = Described(doc.doc, doc.unit);
  schema["type"] = "boolean";
  if (!doc.required) schema["default"] = value;
  Add(name, doc.required, std::move(schema));
}

void SchemaWriter::Text(std::string_view name, std::string& value, const FieldDoc& doc) {
  Json schema = Described(doc.doc, doc.unit);
  schema["type"] = "string";
  if (!doc.required) schema["default"] = value;
  Add(name, doc.required, std::move(schema));
}

void SchemaWriter::Keyword(std::string_view name, std::string& value,
                           const std::vector<std::string>& choices, const FieldDoc& doc) {
  Json schema = Described(doc.doc, doc.unit);
  schema["type"] = "string";
  Json values = Json::MakeArray();
  for (const auto& choice : choices) values.Append(choice);
  schema["enum"] = std::move(values);
  if (!doc.required) schema["default"] = value;
  Add(name, doc.required, std::move(schema));
}

void SchemaWriter::NumberList(std::string_view name, std::vector<double>& value,
                              const NumberListSpec& spec) {
  Json schema = Described(spec.doc, spec.unit);
  schema["type"] = "array";
  Json items = Json::MakeObject();
  items["type"] = "number";
  AddBounds(items, spec.min, spec.max, false, false);
  schema["items"] = std::move(items);
  schema["minItems"] = static_cast<long long>(spec.min_items);
  schema["maxItems"] = static_cast<long long>(spec.max_items);
  if (!spec.required) {
    Json defaults = Json::MakeArray();
    for (const double v : value) defaults.Append(v);
    schema["default"] = std::move(defaults);
  }
  Add(name, spec.required, std::move(schema));
}

void SchemaWriter::KeywordList(std::string_view name, std::vector<std::string>& value,
                               const KeywordListSpec& spec) {
  Json schema = Described(spec.doc, "");
  schema["type"] = "array";
  Json items = Json::MakeObject();
  items["type"] = "string";
  if (!spec.choices.empty()) {
    Json values = Json::MakeArray();
    for (const auto& choice : spec.choices) values.Append(choice);
    items["enum"] = std::move(values);
  }
  schema["items"] = std::move(items);
  schema["uniqueItems"] = true;
  if (!spec.required) {
    Json defaults = Json::MakeArray();
    for (const auto& v : value) defaults.Append(v);
    schema["default"] = std::move(defaults);
  }
  Add(name, spec.required, std::move(schema));
}

void SchemaWriter::Extension(std::string_view name, const FieldDoc& doc) {
  Json schema = Json::MakeObject();
  schema["type"] = "string";
  schema["description"] = doc.doc;
  Add(name, doc.required, std::move(schema));
}

void SchemaWriter::Unsigned(std::string_view name, std::uint64_t& value, const UnsignedSpec& spec) {
  Json schema = Described(spec.doc, "");
  schema["type"] = "integer";
  schema["minimum"] = 0;
  if (!spec.required) schema["default"] = static_cast<long long>(value);
  Add(name, spec.required, std::move(schema));
}

namespace {

// The values a swept key takes: a non-empty list, or one range.
Json SweptValuesSchema() {
  Json list = Json::MakeObject();
  list["type"] = "array";
  list["minItems"] = 1;
  Json triple = Json::MakeObject();
  triple["type"] = "array";
  triple["minItems"] = 3;
  triple["maxItems"] = 3;
  Json ranges = Json::MakeObject();
  ranges["linspace"] = triple;
  ranges["logspace"] = triple;
  Json range = Json::MakeObject();
  range["type"] = "object";
  range["minProperties"] = 1;
  range["maxProperties"] = 1;
  range["properties"] = std::move(ranges);
  range["additionalProperties"] = false;
  Json choices = Json::MakeArray();
  choices.Append(std::move(list));
  choices.Append(std::move(range));
  Json any = Json::MakeObject();
  any["oneOf"] = std::move(choices);
  return any;
}

Json IntervalSchema() {
  Json interval = Json::MakeObject();
  interval["type"] = "array";
  interval["minItems"] = 2;
  interval["maxItems"] = 2;
  Json number = Json::MakeObject();
  number["type"] = "number";
  interval["items"] = std::move(number);
  return interval;
}

}  // namespace

void SchemaWriter::KeyedMap(std::string_view name, const KeyedMapSpec& spec) {
  Json schema = Described(spec.doc, "");
  schema["type"] = "object";
  schema["minProperties"] = 1;
  if (spec.values == KeyedValues::kNumber) {
    Json number = Json::MakeObject();
    number["type"] = "number";
    schema["additionalProperties"] = std::move(number);
  } else {
    schema["additionalProperties"] =
        spec.values == KeyedValues::kInterval ? IntervalSchema() : SweptValuesSchema();
  }
  Add(name, spec.required, std::move(schema));
}

void SchemaWriter::MappingList(std::string_view name, const FieldDoc& doc) {
  Json schema = Described(doc.doc, doc.unit);
  schema["type"] = "array";
  schema["minItems"] = 1;
  Json item = Json::MakeObject();
  item["type"] = "object";
  schema["items"] = std::move(item);
  Add(name, doc.required, std::move(schema));
}

void SchemaWriter::Push(std::string name, bool required, const FieldDoc* doc) {
  Frame frame;
  frame.name = std::move(name);
  frame.required = required;
  if (doc != nullptr) frame.object = Described(doc->doc, doc->unit);
  frame.object["type"] = "object";
  stack_.push_back(std::move(frame));
}

SchemaWriter::Finished SchemaWriter::Pop() {
  Frame frame = std::move(stack_.back());
  stack_.pop_back();
  frame.object["additionalProperties"] = false;
  frame.object["properties"] = std::move(frame.properties);
  if (!frame.required_keys.empty()) {
    Json required = Json::MakeArray();
    for (const auto& key : frame.required_keys) required.Append(key);
    frame.object["required"] = std::move(required);
  }
  return Finished{frame.name, frame.required, std::move(frame.object.AsObject())};
}

bool SchemaWriter::BeginSection(std::string_view name, const FieldDoc& doc) {
  Push(std::string(name), doc.required, &doc);
  return true;
}

void SchemaWriter::EndSection() {
  Finished done = Pop();
  Add(done.name, done.required, Json(std::move(done.object)));
}

bool SchemaWriter::BeginVariant(std::string_view name, const FieldDoc& doc,
                                const std::vector<std::string>&, std::string&) {
  Json schema = Described(doc.doc, doc.unit);
  schema["type"] = "object";
  schema["oneOf"] = Json::MakeArray();
  variants_.push_back(VariantFrame{std::string(name), doc.required, std::move(schema)});
  return true;
}

void SchemaWriter::BeginAlternative(std::string_view type, const char* doc) {
  FieldDoc alternative_doc{.doc = doc};
  Push(std::string(type), false, &alternative_doc);
  Json selector = Json::MakeObject();
  selector["const"] = std::string(type);
  Add("type", true, std::move(selector));
}

void SchemaWriter::EndAlternative() {
  Finished done = Pop();
  variants_.back().schema["oneOf"].Append(Json(std::move(done.object)));
}

void SchemaWriter::EndVariant() {
  VariantFrame done = std::move(variants_.back());
  variants_.pop_back();
  Add(done.name, done.required, std::move(done.schema));
}

}  // namespace aquasim::config
