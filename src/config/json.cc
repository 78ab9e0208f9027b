// Ordered JSON value and its text form.
#include "config/json.h"

#include <cstdio>

#include "common/errors.h"
#include "config/number_format.h"

namespace aquasim::config {
namespace {

void Quote(std::string& out, const std::string& text) {
  out += '"';
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  out += '"';
}

}  // namespace

Json& Json::operator[](const std::string& key) {
  auto* object = std::get_if<Object>(&value_);
  AQUASIM_DEMAND(object != nullptr);
  for (auto& [k, v] : *object) {
    if (k == key) return v;
  }
  object->emplace_back(key, Json());
  return object->back().second;
}

void Json::Append(Json value) {
  auto* array = std::get_if<Array>(&value_);
  AQUASIM_DEMAND(array != nullptr);
  array->push_back(std::move(value));
}

std::string Json::Dump() const {
  std::string out;
  DumpTo(out, 0);
  out += '\n';
  return out;
}

void Json::DumpTo(std::string& out, int indent) const {
  const std::string pad(static_cast<std::size_t>(indent + 2), ' ');
  const std::string close_pad(static_cast<std::size_t>(indent), ' ');
  if (std::holds_alternative<std::nullptr_t>(value_)) {
    out += "null";
  } else if (const bool* b = std::get_if<bool>(&value_)) {
    out += *b ? "true" : "false";
  } else if (const double* d = std::get_if<double>(&value_)) {
    out += FormatNumber(*d);
  } else if (const long long* i = std::get_if<long long>(&value_)) {
    out += std::to_string(*i);
  } else if (const std::string* s = std::get_if<std::string>(&value_)) {
    Quote(out, *s);
  } else if (const Array* a = std::get_if<Array>(&value_)) {
    if (a->empty()) {
      out += "[]";
      return;
    }
    out += "[\n";
    for (std::size_t k = 0; k < a->size(); ++k) {
      out += pad;
      (*a)[k].DumpTo(out, indent + 2);
      out += k + 1 < a->size() ? ",\n" : "\n";
    }
    out += close_pad + "]";
  } else if (const Object* o = std::get_if<Object>(&value_)) {
    if (o->empty()) {
      out += "{}";
      return;
    }
    out += "{\n";
    for (std::size_t k = 0; k < o->size(); ++k) {
      out += pad;
      Quote(out, (*o)[k].first);
      out += ": ";
      (*o)[k].second.DumpTo(out, indent + 2);
      out += k + 1 < o->size() ? ",\n" : "\n";
    }
    out += close_pad + "}";
  }
}

}  // namespace aquasim::config
