// Results file summary reader (see results_reader.h).
#include "io/results_reader.h"

#include <filesystem>

#include "io/hdf5_handle.h"
#include "io/results_file.h"
#include "io/results_layout.h"

namespace aquasim::io {
namespace {

std::string StringAttribute(hid_t object, const char* name) {
  return ReadStringAttribute(object, name);
}

hsize_t Length(hid_t dataset) { return DatasetLength(dataset); }

// Every column of table `name` (absent: an empty table).
Table ReadCompoundTable(hid_t file, const char* name, const std::string& path) {
  Table table;
  table.name = name;
  if (H5Lexists(file, name, H5P_DEFAULT) <= 0) return table;
  const H5Handle dataset(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  CheckH5(dataset.get(), path, "table open");
  table.rows = Length(dataset.get());
  const H5Handle file_type(H5Dget_type(dataset.get()), H5Tclose);
  if (H5Tget_class(file_type.get()) != H5T_COMPOUND) {
    throw IoError(path + ": /" + name + " is not a table");
  }
  const int members = H5Tget_nmembers(file_type.get());
  for (int m = 0; m < members; ++m) {
    char* member_name = H5Tget_member_name(file_type.get(), static_cast<unsigned>(m));
    TableColumn column;
    column.name = member_name;
    H5free_memory(member_name);
    const H5Handle member_type(H5Tget_member_type(file_type.get(), static_cast<unsigned>(m)),
                               H5Tclose);
    column.numeric = H5Tget_class(member_type.get()) != H5T_STRING;
    column.unit = StringAttribute(dataset.get(), column.name.c_str());
    // Read this one member through a one-member memory type.
    if (column.numeric) {
      const H5Handle memory(H5Tcreate(H5T_COMPOUND, sizeof(double)), H5Tclose);
      H5Tinsert(memory.get(), column.name.c_str(), 0, H5T_NATIVE_DOUBLE);
      column.numbers.resize(table.rows);
      if (table.rows > 0) {
        CheckH5(H5Dread(dataset.get(), memory.get(), H5S_ALL, H5S_ALL,
                        SmallConversionBuffer().get(), column.numbers.data()),
                path, "table read");
      }
    } else {
      const H5Handle text = VariableString();
      const H5Handle memory(H5Tcreate(H5T_COMPOUND, sizeof(char*)), H5Tclose);
      H5Tinsert(memory.get(), column.name.c_str(), 0, text.get());
      std::vector<char*> values(table.rows, nullptr);
      if (table.rows > 0) {
        CheckH5(H5Dread(dataset.get(), memory.get(), H5S_ALL, H5S_ALL,
                        SmallConversionBuffer().get(), values.data()),
                path, "table read");
      }
      for (char* value : values) {
        column.texts.emplace_back(value != nullptr ? value : "");
        H5free_memory(value);
      }
    }
    table.columns.push_back(std::move(column));
  }
  return table;
}

}  // namespace

const TableColumn* Table::Find(const std::string& column) const {
  for (const auto& c : columns) {
    if (c.name == column) return &c;
  }
  return nullptr;
}

namespace {

// A table's columns by name, or an error naming the file and table.
class ColumnsOf {
 public:
  ColumnsOf(const Table& table, const std::string& path) : table_(table), path_(path) {}
  const std::vector<double>& Numbers(const char* name) const {
    const TableColumn* column = table_.Find(name);
    if (column == nullptr || !column->numeric) {
      throw IoError(path_ + ": /" + table_.name + " has no column '" + name + "'");
    }
    return column->numbers;
  }
  const std::vector<std::string>& Texts(const char* name) const {
    const TableColumn* column = table_.Find(name);
    if (column == nullptr || column->numeric) {
      throw IoError(path_ + ": /" + table_.name + " has no text column '" + name + "'");
    }
    return column->texts;
  }

 private:
  const Table& table_;
  const std::string& path_;
};

// The run table, with each run's wall time.
void ReadRuns(hid_t f, const std::string& path, ResultsSummary& summary) {
  const Table runs = ReadCompoundTable(f, "runs", path);
  const ColumnsOf c(runs, path);
  const bool warned = runs.Find("warnings") != nullptr;
  for (std::size_t r = 0; r < runs.rows; ++r) {
    summary.runs.push_back(
        {static_cast<std::uint64_t>(c.Numbers("index")[r]), c.Texts("id")[r], c.Texts("status")[r],
         c.Texts("message")[r], warned ? c.Texts("warnings")[r] : std::string(),
         static_cast<std::uint64_t>(c.Numbers("samples")[r]), c.Numbers("end_time")[r],
         static_cast<std::uint64_t>(c.Numbers("steps")[r]),
         static_cast<std::uint64_t>(c.Numbers("rhs_evaluations")[r]), 0.0});
  }
  const H5Handle dataset(H5Dopen2(f, "timing/wall_time", H5P_DEFAULT), H5Dclose);
  if (dataset.valid() && Length(dataset.get()) == summary.runs.size() && !summary.runs.empty()) {
    std::vector<double> wall(summary.runs.size());
    if (H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, SmallConversionBuffer().get(),
                wall.data()) >= 0) {
      for (std::size_t i = 0; i < wall.size(); ++i) summary.runs[i].wall_time = wall[i];
    }
  }
}

void ReadEvents(hid_t f, const std::string& path, ResultsSummary& summary) {
  const Table events = ReadCompoundTable(f, "events", path);
  const ColumnsOf c(events, path);
  for (std::size_t e = 0; e < events.rows; ++e) {
    summary.events.push_back({static_cast<std::uint64_t>(c.Numbers("run")[e]), c.Numbers("time")[e],
                              c.Texts("kind")[e], static_cast<int>(c.Numbers("index")[e]),
                              c.Numbers("value")[e]});
  }
}

// Swept parameters and metrics, with the per-item table the metrics name
// (move_metrics, leg_metrics, ...).
void ReadParametersAndMetrics(hid_t f, const std::string& path, ResultsSummary& summary) {
  summary.parameters = ReadCompoundTable(f, "parameters", path);
  summary.metrics = ReadCompoundTable(f, "metrics", path);
  std::string item_table;
  if (H5Lexists(f, "metrics", H5P_DEFAULT) > 0) {
    const H5Handle metrics(H5Dopen2(f, "metrics", H5P_DEFAULT), H5Dclose);
    item_table = StringAttribute(metrics.get(), "item_table");
  }
  if (!item_table.empty()) summary.item_metrics = ReadCompoundTable(f, item_table.c_str(), path);
  if (H5Lexists(f, "search", H5P_DEFAULT) > 0) {
    const H5Handle search(H5Gopen2(f, "search", H5P_DEFAULT), H5Gclose);
    CheckH5(search.get(), path, "group open");
    summary.search_kind = StringAttribute(search.get(), "kind");
    summary.search_criterion = StringAttribute(search.get(), "criterion");
    summary.search_plan = StringAttribute(search.get(), "plan");
    summary.search_evaluations = ReadCompoundTable(search.get(), "evaluations", path);
    summary.search_answers = ReadCompoundTable(search.get(), "answers", path);
  }
}

// The signals with their units, and the samples per run.
void ReadSignals(hid_t f, const std::string& path, ResultsSummary& summary) {
  const H5Handle time(H5Dopen2(f, "time", H5P_DEFAULT), H5Dclose);
  if (time.valid()) summary.samples_per_run = Length(time.get());
  const H5Handle group(H5Gopen2(f, "signals", H5P_DEFAULT), H5Gclose);
  for (const std::string& name : SignalNames(f, path)) {
    const H5Handle dataset(H5Dopen2(group.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    summary.signals.push_back({name, StringAttribute(dataset.get(), "unit"),
                               StringAttribute(dataset.get(), "description")});
  }
}

}  // namespace

ResultsSummary ReadResultsSummary(const std::string& path) {
  OpenResults results = OpenResultsFile(path);
  const hid_t f = results.file.get();
  const ResultsIdentity& id = results.identity;
  ResultsSummary summary;
  summary.layout_version = id.layout_version;
  summary.program_version = id.program_version;
  summary.git_revision = id.git_revision;
  summary.command_line = id.command_line;
  summary.created_utc = id.created_utc;
  summary.experiment_name = id.experiment_name;
  summary.source_path = id.source_path;
  summary.resolved_text = id.resolved_text;
  summary.total_runs = id.total_runs;
  summary.shard = id.shard;
  ReadRuns(f, path, summary);
  ReadEvents(f, path, summary);
  ReadParametersAndMetrics(f, path, summary);
  ReadSignals(f, path, summary);
  return summary;
}

}  // namespace aquasim::io
