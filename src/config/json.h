// A small ordered JSON value, enough to write the experiment schema.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace aquasim::config {

class Json {
 public:
  using Array = std::vector<Json>;
  using Object = std::vector<std::pair<std::string, Json>>;  // keeps order

  Json() : value_(nullptr) {}
  Json(bool b) : value_(b) {}                         // NOLINT
  Json(double d) : value_(d) {}                       // NOLINT
  Json(long long i) : value_(i) {}                    // NOLINT
  Json(int i) : value_(static_cast<long long>(i)) {}  // NOLINT
  Json(const char* s) : value_(std::string(s)) {}     // NOLINT
  Json(std::string s) : value_(std::move(s)) {}       // NOLINT
  Json(Array a) : value_(std::move(a)) {}             // NOLINT
  Json(Object o) : value_(std::move(o)) {}            // NOLINT

  static Json MakeObject() { return Json(Object{}); }
  static Json MakeArray() { return Json(Array{}); }

  // Object access: inserts the key (at the end) if it is absent.
  Json& operator[](const std::string& key);
  // The members of an object value.
  Object& AsObject() { return std::get<Object>(value_); }
  // Array append.
  void Append(Json value);

  // Two-space indented text with a final newline.
  std::string Dump() const;

 private:
  void DumpTo(std::string& out, int indent) const;
  std::variant<std::nullptr_t, bool, double, long long, std::string, Array, Object> value_;
};

}  // namespace aquasim::config
