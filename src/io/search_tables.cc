// Packing of the search tables (see search_tables.h).
#include "io/search_tables.h"

#include <cstring>

namespace aquasim::io {
namespace {

// A compound of 8-byte fields, built and filled field by field.
class RowPacker {
 public:
  void Field(const std::string& name, hid_t type) { fields_.emplace_back(name, type); }
  H5Handle Type() const {
    H5Handle type(H5Tcreate(H5T_COMPOUND, 8 * fields_.size()), H5Tclose);
    for (std::size_t i = 0; i < fields_.size(); ++i) {
      H5Tinsert(type.get(), fields_[i].first.c_str(), 8 * i, fields_[i].second);
    }
    return type;
  }
  template <class T>
  void Put(const T& value) {
    static_assert(sizeof(T) == 8);
    const auto* bytes = reinterpret_cast<const unsigned char*>(&value);
    bytes_.insert(bytes_.end(), bytes, bytes + 8);
  }
  std::vector<unsigned char>& bytes() { return bytes_; }

 private:
  std::vector<std::pair<std::string, hid_t>> fields_;
  std::vector<unsigned char> bytes_;
};

}  // namespace

PackedRows PackEvaluations(const SearchTables& tables) {
  RowPacker packer;
  packer.Field("search", H5T_NATIVE_UINT64);
  packer.Field("run", H5T_NATIVE_UINT64);
  packer.Field("round", H5T_NATIVE_INT64);
  packer.Field("point", H5T_NATIVE_INT64);
  packer.Field("start", H5T_NATIVE_INT64);
  for (const std::string& parameter : tables.parameters) packer.Field(parameter, H5T_NATIVE_DOUBLE);
  for (const char* name :
       {"value", "accepted", "violation", "bracket_low", "bracket_high", "best"}) {
    packer.Field(name, std::strcmp(name, "accepted") == 0 ? H5T_NATIVE_INT64 : H5T_NATIVE_DOUBLE);
  }
  for (const SearchEvaluationRow& row : tables.evaluations) {
    packer.Put(row.search);
    packer.Put(row.run);
    packer.Put(row.round);
    packer.Put(row.point);
    packer.Put(row.start);
    for (const double value : row.values) packer.Put(value);
    packer.Put(row.value);
    packer.Put(static_cast<std::int64_t>(row.accepted ? 1 : 0));
    packer.Put(row.violation);
    packer.Put(row.bracket_low);
    packer.Put(row.bracket_high);
    packer.Put(row.best);
  }
  return {packer.Type(), std::move(packer.bytes()), tables.evaluations.size()};
}

PackedRows PackAnswers(const SearchTables& tables, hid_t string_type) {
  RowPacker packer;
  packer.Field("search", H5T_NATIVE_UINT64);
  packer.Field("found", H5T_NATIVE_INT64);
  packer.Field("outcome", string_type);
  packer.Field("run", H5T_NATIVE_INT64);
  for (const std::string& parameter : tables.parameters) packer.Field(parameter, H5T_NATIVE_DOUBLE);
  for (const char* name : {"value", "bracket_low", "bracket_high"}) {
    packer.Field(name, H5T_NATIVE_DOUBLE);
  }
  packer.Field("evaluations", H5T_NATIVE_INT64);
  packer.Field("rounds", H5T_NATIVE_INT64);
  for (const SearchAnswerRow& row : tables.answers) {
    packer.Put(row.search);
    packer.Put(static_cast<std::int64_t>(row.found ? 1 : 0));
    packer.Put(row.outcome.c_str());
    packer.Put(row.run);
    for (const double value : row.values) packer.Put(value);
    packer.Put(row.value);
    packer.Put(row.bracket_low);
    packer.Put(row.bracket_high);
    packer.Put(row.evaluations);
    packer.Put(row.rounds);
  }
  return {packer.Type(), std::move(packer.bytes()), tables.answers.size()};
}

}  // namespace aquasim::io
