// The tables of a search in a results file (layout 1, optional group):
//
//   /search              attrs kind ("bisect" | "minimize"), parameters
//                        (key paths, comma-separated), criterion,
//                        objective, constraints, settings (text)
//   /search/evaluations  [evaluation] search (run of the sweep), run (its
//                        /runs index), round, point, start, the searched
//                        parameters' values (one field each, by key path),
//                        value (criterion metric or objective), accepted
//                        (1/0), violation, bracket_low, bracket_high, best
//   /search/answers      [search] search, found (1/0), outcome (text), run
//                        (the answer's /runs index, -1 if none), the
//                        parameters' values, value, bracket_low,
//                        bracket_high, evaluations, rounds
//
// Numbers are float64 (NaN where a field does not apply), counts int64.
#pragma once

#include <hdf5.h>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "io/hdf5_handle.h"

namespace aquasim::io {

struct SearchEvaluationRow {
  std::uint64_t search = 0;
  std::uint64_t run = 0;
  std::int64_t round = 0;
  std::int64_t point = 0;
  std::int64_t start = 0;
  std::vector<double> values;
  double value = 0.0;
  bool accepted = false;
  double violation = 0.0;
  double bracket_low = 0.0;
  double bracket_high = 0.0;
  double best = 0.0;
};

struct SearchAnswerRow {
  std::uint64_t search = 0;
  bool found = false;
  std::string outcome;
  std::int64_t run = -1;
  std::vector<double> values;
  double value = 0.0;
  double bracket_low = 0.0;
  double bracket_high = 0.0;
  std::int64_t evaluations = 0;
  std::int64_t rounds = 0;
};

struct SearchTables {
  std::vector<std::pair<std::string, std::string>> attributes;  // of /search
  std::vector<std::string> parameters;                          // key paths
  std::vector<SearchEvaluationRow> evaluations;
  std::vector<SearchAnswerRow> answers;
};

// Rows packed for HDF5: the compound type and the bytes (strings point into
// the SearchTables, which must outlive them).
struct PackedRows {
  H5Handle type;
  std::vector<unsigned char> bytes;
  hsize_t rows = 0;
};
PackedRows PackEvaluations(const SearchTables& tables);
PackedRows PackAnswers(const SearchTables& tables, hid_t string_type);

}  // namespace aquasim::io
