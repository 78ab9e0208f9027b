// Reads the summary of a results file for `aquasim info` and checks that it
// is an aquasim results file of a layout this program knows.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace aquasim::io {

struct RunSummary {
  std::uint64_t index = 0;
  std::string id;
  std::string status;
  std::string message;
  std::string warnings;  // "" for none (and in files from before warnings)
  std::uint64_t samples = 0;
  double end_time = 0.0;
  std::uint64_t steps = 0;
  std::uint64_t rhs_evaluations = 0;
  double wall_time = 0.0;
};

struct SignalSummary {
  std::string name;
  std::string unit;
  std::string description;
};

struct EventSummary {
  std::uint64_t run = 0;
  double time = 0.0;
  std::string kind;
  int index = -1;
  double value = 0.0;
};

// A column of a table: numbers, or text.
struct TableColumn {
  std::string name;
  std::string unit;  // from the table's attribute of the same name, if any
  bool numeric = true;
  std::vector<double> numbers;
  std::vector<std::string> texts;
};

// Every column of a compound table.
struct Table {
  std::string name;
  std::vector<TableColumn> columns;
  std::size_t rows = 0;
  const TableColumn* Find(const std::string& column) const;
};

struct ResultsSummary {
  int layout_version = 0;
  std::string program_version;
  std::string git_revision;
  std::string command_line;
  std::string created_utc;
  std::string experiment_name;
  std::string source_path;
  std::string resolved_text;
  std::uint64_t total_runs = 0;
  std::string shard;
  std::vector<RunSummary> runs;
  std::vector<SignalSummary> signals;
  std::vector<EventSummary> events;
  Table parameters;    // empty when there is no sweep
  Table metrics;       // [run]
  Table item_metrics;  // e.g. move_metrics [row]
  std::size_t samples_per_run = 0;
  // A search's tables (io/search_tables.h), empty without one.
  std::string search_kind;
  std::string search_criterion;
  std::string search_plan;
  Table search_evaluations;
  Table search_answers;
};

// Throws IoError for a file that cannot be opened, is not an aquasim results
// file, or has a layout this program does not read.
ResultsSummary ReadResultsSummary(const std::string& path);

}  // namespace aquasim::io
