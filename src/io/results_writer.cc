// Results file writer (see results_writer.h and results_layout.h).
#include "io/results_writer.h"

#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>

#include "common/build_info.h"
#include "io/content_checksum.h"
#include "io/output_paths.h"
#include "io/results_file.h"
#include "io/results_layout.h"

namespace aquasim::io {
namespace {

// Row of /runs in memory.
struct RunRow {
  std::uint64_t index;
  const char* id;
  const char* status;
  const char* message;
  const char* warnings;
  std::uint64_t samples;
  double end_time;
  std::uint64_t steps;
  std::uint64_t rhs_evaluations;
  std::uint64_t jacobian_evaluations;
  std::uint64_t error_test_failures;
  std::uint64_t nonlinear_failures;
  std::uint64_t root_events;
  std::uint64_t restarts;
  std::uint64_t seed;
};

// Row of /events in memory.
struct EventRow {
  std::uint64_t run;
  double time;
  const char* kind;
  std::int32_t index;
  double value;
};

// Property list that keeps creation times out of object headers, so that
// identical experiments give identical files apart from the root attributes.
H5Handle NoTimesPlist(hid_t plist_class) {
  H5Handle plist(H5Pcreate(plist_class), H5Pclose);
  H5Pset_obj_track_times(plist.get(), false);
  return plist;
}

// Dataset access with a chunk cache of one chunk: tables are appended and
// signal rows written a chunk at a time, never reread, so HDF5's default
// cache (1 MiB a dataset) would only fill up with chunks already stored.
H5Handle OneChunkCache(std::size_t chunk_bytes) {
  H5Handle plist(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
  H5Pset_chunk_cache(plist.get(), 11, chunk_bytes, 1.0);
  return plist;
}

std::string UtcNow() {
  const std::time_t now = std::time(nullptr);
  std::tm utc{};
  gmtime_r(&now, &utc);
  char buffer[32];
  std::strftime(buffer, sizeof(buffer), "%Y-%m-%dT%H:%M:%SZ", &utc);
  return buffer;
}

}  // namespace

AppendableTable::AppendableTable(hid_t parent, const char* name, H5Handle memory_type,
                                 hsize_t chunk, const std::string& file)
    : type_(std::move(memory_type)), chunk_(chunk), file_(file) {
  row_size_ = H5Tget_size(type_.get());
  const hsize_t dims[1] = {0};
  const hsize_t max_dims[1] = {H5S_UNLIMITED};
  const H5Handle space(H5Screate_simple(1, dims, max_dims), H5Sclose);
  const H5Handle plist = NoTimesPlist(H5P_DATASET_CREATE);
  H5Pset_chunk(plist.get(), 1, &chunk);
  H5Pset_fletcher32(plist.get());
  dataset_ = H5Handle(H5Dcreate2(parent, name, type_.get(), space.get(), H5P_DEFAULT, plist.get(),
                                 OneChunkCache(row_size_ * chunk).get()),
                      H5Dclose);
  CheckH5(dataset_.get(), file_, "table create");
}

const char* AppendableTable::Keep(const std::string& text) {
  kept_.push_back(text);
  return kept_.back().c_str();
}

void AppendableTable::Append(const void* rows, hsize_t count) {
  const auto* bytes = static_cast<const unsigned char*>(rows);
  pending_.insert(pending_.end(), bytes, bytes + count * row_size_);
  pending_rows_ += count;
  if (pending_rows_ >= chunk_) Flush();
}

void AppendableTable::AppendAs(hid_t memory_type, const void* rows, hsize_t count) {
  Flush();
  Store(memory_type, rows, count);
}

void AppendableTable::Store(hid_t memory_type, const void* rows, hsize_t count) {
  if (count == 0) return;
  const hsize_t new_size[1] = {rows_ + count};
  CheckH5(H5Dset_extent(dataset_.get(), new_size), file_, "table extend");
  const H5Handle file_space(H5Dget_space(dataset_.get()), H5Sclose);
  const hsize_t start[1] = {rows_};
  const hsize_t counts[1] = {count};
  H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, counts, nullptr);
  const H5Handle memory_space(H5Screate_simple(1, counts, nullptr), H5Sclose);
  CheckH5(H5Dwrite(dataset_.get(), memory_type, memory_space.get(), file_space.get(),
                   SmallConversionBuffer().get(), rows),
          file_, "table write");
  rows_ += count;
}

void AppendableTable::Close() {
  if (dataset_.valid()) Flush();
  dataset_.Reset();
}

void AppendableTable::Discard() noexcept {
  pending_.clear();
  pending_rows_ = 0;
  kept_.clear();
  dataset_.Reset();
}

void AppendableTable::Flush() {
  Store(type_.get(), pending_.data(), pending_rows_);
  pending_.clear();
  pending_rows_ = 0;
  kept_.clear();
}

std::size_t ChunkSamples(std::size_t max_samples) {
  return std::min<std::size_t>(std::max<std::size_t>(max_samples, 1), 1u << 16);
}

RunEncoder::RunEncoder(const ResultsHeader& header)
    : chunk_samples_(ChunkSamples(header.max_samples)),
      compression_(header.compression),
      float32_samples_(header.float32_samples) {}

void RunEncoder::Encode(RunRecord& record) const {
  // The chunk bytes are the file's (little-endian doubles or floats): on
  // other hosts, and without compression, HDF5 converts and stores them.
  if (compression_ == 0 || std::endian::native != std::endian::little) return;
  const ChunkEncoder encoder(
      chunk_samples_, compression_,
      float32_samples_ ? ChunkEncoder::Samples::kFloat32 : ChunkEncoder::Samples::kFloat64);
  record.encoded.clear();
  for (std::vector<double>& column : record.result.columns) {
    record.encoded.push_back(encoder.Encode(column));
    std::vector<double>().swap(column);
  }
}

ResultsWriter::ResultsWriter(std::string final_path, const ResultsHeader& header)
    : final_path_(std::move(final_path)),
      max_samples_(header.max_samples),
      run_count_(header.run_count),
      swept_keys_(header.swept_keys),
      run_metric_count_(header.metrics.run.size()),
      item_metric_count_(header.metrics.item.size()) {
  SilenceHdf5Errors();
  // A hidden name in the target's directory, so the rename is atomic.
  temp_path_ = TemporaryPath(final_path_);
  file_ =
      H5Handle(H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, BoundedFileAccess().get()),
               H5Fclose);
  if (!file_.valid()) {
    throw IoError("cannot create '" + temp_path_ + "' next to the output '" + final_path_ +
                  "' (is the directory writable?)");
  }
  string_type_ = VariableString();
  WriteHeader(header);
  CreateTables(header);
  CreateSignals(header);
}

ResultsWriter::~ResultsWriter() {
  if (!committed_) Abandon();
}

void ResultsWriter::Abandon() noexcept {
  // Every object closes before the file (buffered rows are dropped: the
  // file is deleted), so that no close of a doomed file is left to HDF5.
  signals_.clear();
  for (AppendableTable* table :
       {&runs_, &events_, &wall_time_, &parameters_, &metrics_, &item_metrics_}) {
    table->Discard();
  }
  // Its contents emptied first: on a full disk (the usual reason to
  // abandon a file, with a second one open) HDF5's closing flush then finds
  // the space, and its close does not fail half-way (which leaks).
  if (file_.valid()) {
    [[maybe_unused]] const int emptied = ::truncate(temp_path_.c_str(), 0);  // best effort
    if (H5Fclose(file_.Release()) < 0) NoteFailedFileClose();
  }
  std::remove(temp_path_.c_str());
}

void ResultsWriter::WriteStringAttribute(hid_t object, const char* key, const std::string& value) {
  const H5Handle scalar(H5Screate(H5S_SCALAR), H5Sclose);
  H5Handle attribute(
      H5Acreate2(object, key, string_type_.get(), scalar.get(), H5P_DEFAULT, H5P_DEFAULT),
      H5Aclose);
  const char* data = value.c_str();
  CheckH5(H5Awrite(CheckH5(attribute.get(), final_path_, "attribute create"), string_type_.get(),
                   &data),
          final_path_, "attribute write");
}

void ResultsWriter::WriteStringDataset(hid_t parent, const char* key, const std::string& value) {
  const H5Handle scalar(H5Screate(H5S_SCALAR), H5Sclose);
  const H5Handle plist = NoTimesPlist(H5P_DATASET_CREATE);
  H5Handle dataset(H5Dcreate2(parent, key, string_type_.get(), scalar.get(), H5P_DEFAULT,
                              plist.get(), H5P_DEFAULT),
                   H5Dclose);
  const char* data = value.c_str();
  CheckH5(H5Dwrite(CheckH5(dataset.get(), final_path_, "dataset create"), string_type_.get(),
                   H5S_ALL, H5S_ALL, SmallConversionBuffer().get(), &data),
          final_path_, "dataset write");
}

void ResultsWriter::WriteHeader(const ResultsHeader& header) {
  const hid_t file = file_.get();
  // Root attributes: format, layout version, provenance.
  WriteStringAttribute(file, "format", kFormatName);
  {
    const H5Handle scalar(H5Screate(H5S_SCALAR), H5Sclose);
    H5Handle attribute(
        H5Acreate2(file, "layout_version", H5T_STD_I32LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    const int version = kLayoutVersion;
    CheckH5(H5Awrite(attribute.get(), H5T_NATIVE_INT, &version), final_path_, "attribute write");
  }
  WriteStringAttribute(file, "program_version", ProgramVersion());
  WriteStringAttribute(file, "git_revision", GitRevision());
  WriteStringAttribute(file, "command_line", header.command_line);
  WriteStringAttribute(file, "created_utc", UtcNow());
  {
    const H5Handle scalar(H5Screate(H5S_SCALAR), H5Sclose);
    H5Handle attribute(
        H5Acreate2(file, "total_runs", H5T_STD_U64LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    const std::uint64_t total = header.total_runs;
    CheckH5(H5Awrite(CheckH5(attribute.get(), final_path_, "attribute create"), H5T_NATIVE_UINT64,
                     &total),
            final_path_, "attribute write");
  }
  if (!header.shard.empty()) WriteStringAttribute(file, "shard", header.shard);

  // The experiment as given, merged, and resolved.
  const H5Handle group_plist = NoTimesPlist(H5P_GROUP_CREATE);
  const H5Handle group(H5Gcreate2(file, "experiment", H5P_DEFAULT, group_plist.get(), H5P_DEFAULT),
                       H5Gclose);
  CheckH5(group.get(), final_path_, "group create");
  WriteStringAttribute(group.get(), "name", header.experiment_name);
  WriteStringAttribute(group.get(), "source_path", header.source_path);
  WriteStringDataset(group.get(), "source", header.source_text);
  WriteStringDataset(group.get(), "merged", header.merged_text);
  WriteStringDataset(group.get(), "resolved", header.resolved_text);
  if (!header.model_files.empty()) {
    WriteStringAttribute(group.get(), "model_files", header.model_files);
  }

  // The shared sample times.
  const hsize_t dims[1] = {static_cast<hsize_t>(header.max_samples)};
  const H5Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
  const H5Handle plist = NoTimesPlist(H5P_DATASET_CREATE);
  H5Handle time(
      H5Dcreate2(file, "time", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT),
      H5Dclose);
  std::vector<double> times(header.max_samples);
  for (std::size_t k = 0; k < times.size(); ++k) {
    times[k] = static_cast<double>(k) * header.sample_period;
  }
  CheckH5(H5Dwrite(CheckH5(time.get(), final_path_, "dataset create"), H5T_NATIVE_DOUBLE, H5S_ALL,
                   H5S_ALL, SmallConversionBuffer().get(), times.data()),
          final_path_, "dataset write");
  WriteStringAttribute(time.get(), "unit", "s");
  WriteStringAttribute(time.get(), "description", "sample times");
}

void ResultsWriter::CreateTables(const ResultsHeader& header) {
  const hid_t file = file_.get();
  const hid_t text = string_type_.get();

  H5Handle run_type(H5Tcreate(H5T_COMPOUND, sizeof(RunRow)), H5Tclose);
  H5Tinsert(run_type.get(), "index", HOFFSET(RunRow, index), H5T_NATIVE_UINT64);
  H5Tinsert(run_type.get(), "id", HOFFSET(RunRow, id), text);
  H5Tinsert(run_type.get(), "status", HOFFSET(RunRow, status), text);
  H5Tinsert(run_type.get(), "message", HOFFSET(RunRow, message), text);
  H5Tinsert(run_type.get(), "warnings", HOFFSET(RunRow, warnings), text);
  H5Tinsert(run_type.get(), "samples", HOFFSET(RunRow, samples), H5T_NATIVE_UINT64);
  H5Tinsert(run_type.get(), "end_time", HOFFSET(RunRow, end_time), H5T_NATIVE_DOUBLE);
  H5Tinsert(run_type.get(), "steps", HOFFSET(RunRow, steps), H5T_NATIVE_UINT64);
  H5Tinsert(run_type.get(), "rhs_evaluations", HOFFSET(RunRow, rhs_evaluations), H5T_NATIVE_UINT64);
  H5Tinsert(run_type.get(), "jacobian_evaluations", HOFFSET(RunRow, jacobian_evaluations),
            H5T_NATIVE_UINT64);
  H5Tinsert(run_type.get(), "error_test_failures", HOFFSET(RunRow, error_test_failures),
            H5T_NATIVE_UINT64);
  H5Tinsert(run_type.get(), "nonlinear_failures", HOFFSET(RunRow, nonlinear_failures),
            H5T_NATIVE_UINT64);
  H5Tinsert(run_type.get(), "root_events", HOFFSET(RunRow, root_events), H5T_NATIVE_UINT64);
  H5Tinsert(run_type.get(), "restarts", HOFFSET(RunRow, restarts), H5T_NATIVE_UINT64);
  H5Tinsert(run_type.get(), "seed", HOFFSET(RunRow, seed), H5T_NATIVE_UINT64);
  runs_ = AppendableTable(file, "runs", std::move(run_type), 256, final_path_);

  H5Handle event_type(H5Tcreate(H5T_COMPOUND, sizeof(EventRow)), H5Tclose);
  H5Tinsert(event_type.get(), "run", HOFFSET(EventRow, run), H5T_NATIVE_UINT64);
  H5Tinsert(event_type.get(), "time", HOFFSET(EventRow, time), H5T_NATIVE_DOUBLE);
  H5Tinsert(event_type.get(), "kind", HOFFSET(EventRow, kind), text);
  H5Tinsert(event_type.get(), "index", HOFFSET(EventRow, index), H5T_NATIVE_INT32);
  H5Tinsert(event_type.get(), "value", HOFFSET(EventRow, value), H5T_NATIVE_DOUBLE);
  events_ = AppendableTable(file, "events", std::move(event_type), 1024, final_path_);

  const H5Handle group_plist = NoTimesPlist(H5P_GROUP_CREATE);
  const H5Handle timing(H5Gcreate2(file, "timing", H5P_DEFAULT, group_plist.get(), H5P_DEFAULT),
                        H5Gclose);
  wall_time_ = AppendableTable(timing.get(), "wall_time",
                               H5Handle(H5Tcopy(H5T_NATIVE_DOUBLE), H5Tclose), 256, final_path_);
  WriteStringAttribute(wall_time_.dataset(), "unit", "s");
  CreateParameterAndMetricTables(header);
}

void ResultsWriter::CreateParameterAndMetricTables(const ResultsHeader& header) {
  const hid_t file = file_.get();
  const hid_t text = string_type_.get();
  // Swept parameters: one field per swept key, numbers or text, 8 bytes each.
  if (!header.swept_keys.empty()) {
    H5Handle type(H5Tcreate(H5T_COMPOUND, 8 * header.swept_keys.size()), H5Tclose);
    for (std::size_t i = 0; i < header.swept_keys.size(); ++i) {
      const RecordedKey& key = header.swept_keys[i];
      H5Tinsert(type.get(), key.path.c_str(), 8 * i, key.numeric ? H5T_NATIVE_DOUBLE : text);
    }
    parameters_ = AppendableTable(file, "parameters", std::move(type), 256, final_path_);
  }

  // Metrics: run-level [run], per item [row] (run, item index, columns).
  const auto metric_type = [&](std::size_t header_fields, const char* first, const char* second,
                               const std::vector<sim::MetricColumn>& columns) {
    H5Handle type(H5Tcreate(H5T_COMPOUND, 8 * (header_fields + columns.size())), H5Tclose);
    H5Tinsert(type.get(), first, 0, H5T_NATIVE_UINT64);
    if (second != nullptr) H5Tinsert(type.get(), second, 8, H5T_NATIVE_INT64);
    for (std::size_t i = 0; i < columns.size(); ++i) {
      H5Tinsert(type.get(), columns[i].name.c_str(), 8 * (header_fields + i), H5T_NATIVE_DOUBLE);
    }
    return type;
  };
  const auto label_units = [&](hid_t dataset, const std::vector<sim::MetricColumn>& columns) {
    for (const auto& column : columns) {
      WriteStringAttribute(dataset, column.name.c_str(), column.unit);
    }
  };
  metrics_ = AppendableTable(file, "metrics", metric_type(1, "run", nullptr, header.metrics.run),
                             256, final_path_);
  label_units(metrics_.dataset(), header.metrics.run);
  WriteStringAttribute(metrics_.dataset(), "item_table", header.metrics.item_table);
  if (!header.metrics.item_table.empty()) {
    item_metrics_ = AppendableTable(
        file, header.metrics.item_table.c_str(),
        metric_type(2, "run", header.metrics.item_name.c_str(), header.metrics.item), 1024,
        final_path_);
    label_units(item_metrics_.dataset(), header.metrics.item);
  }
}

void ResultsWriter::WriteSearch(const SearchTables& tables) {
  const H5Handle group_plist = NoTimesPlist(H5P_GROUP_CREATE);
  const H5Handle group(
      H5Gcreate2(file_.get(), "search", H5P_DEFAULT, group_plist.get(), H5P_DEFAULT), H5Gclose);
  CheckH5(group.get(), final_path_, "group create");
  for (const auto& [key, value] : tables.attributes) {
    WriteStringAttribute(group.get(), key.c_str(), value);
  }
  PackedRows evaluations = PackEvaluations(tables);
  AppendableTable evaluation_table(group.get(), "evaluations", std::move(evaluations.type), 256,
                                   final_path_);
  if (evaluations.rows > 0) evaluation_table.Append(evaluations.bytes.data(), evaluations.rows);
  evaluation_table.Close();
  PackedRows answers = PackAnswers(tables, string_type_.get());
  AppendableTable answer_table(group.get(), "answers", std::move(answers.type), 64, final_path_);
  if (answers.rows > 0) answer_table.Append(answers.bytes.data(), answers.rows);
  answer_table.Close();
}

void ResultsWriter::CreateSignals(const ResultsHeader& header) {
  // One [run, sample] dataset per signal, NaN-filled, chunked by run.
  const H5Handle group_plist = NoTimesPlist(H5P_GROUP_CREATE);
  const H5Handle signals(
      H5Gcreate2(file_.get(), "signals", H5P_DEFAULT, group_plist.get(), H5P_DEFAULT), H5Gclose);
  CheckH5(signals.get(), final_path_, "group create");
  const hsize_t dims[2] = {static_cast<hsize_t>(header.run_count),
                           static_cast<hsize_t>(header.max_samples)};
  const hsize_t chunk[2] = {1, static_cast<hsize_t>(ChunkSamples(header.max_samples))};
  const H5Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
  const H5Handle plist = NoTimesPlist(H5P_DATASET_CREATE);
  H5Pset_chunk(plist.get(), 2, chunk);
  const double fill = std::numeric_limits<double>::quiet_NaN();
  H5Pset_fill_value(plist.get(), H5T_NATIVE_DOUBLE, &fill);  // converted to the file's type
  if (header.compression > 0) {
    H5Pset_shuffle(plist.get());
    H5Pset_deflate(plist.get(), static_cast<unsigned>(header.compression));
  }
  H5Pset_fletcher32(plist.get());  // last: the checksum of the stored bytes
  sample_bytes_ = header.float32_samples ? sizeof(float) : sizeof(double);
  const hid_t file_type = header.float32_samples ? H5T_IEEE_F32LE : H5T_IEEE_F64LE;
  const H5Handle access = OneChunkCache(sample_bytes_ * chunk[1]);
  for (const sim::Channel& channel : header.channels) {
    H5Handle dataset(H5Dcreate2(signals.get(), channel.name.c_str(), file_type, space.get(),
                                H5P_DEFAULT, plist.get(), access.get()),
                     H5Dclose);
    CheckH5(dataset.get(), final_path_, "signal dataset create");
    WriteStringAttribute(dataset.get(), "unit", channel.unit);
    WriteStringAttribute(dataset.get(), "description", channel.description);
    signals_.push_back(std::move(dataset));
    signal_names_.push_back(channel.name);
  }
}

AppendableTable& ResultsWriter::TableOf(ResultsTable table) {
  switch (table) {
    case ResultsTable::kRuns:
      return runs_;
    case ResultsTable::kEvents:
      return events_;
    case ResultsTable::kWallTime:
      return wall_time_;
    case ResultsTable::kParameters:
      return parameters_;
    case ResultsTable::kMetrics:
      return metrics_;
    case ResultsTable::kItemMetrics:
      return item_metrics_;
  }
  AQUASIM_DEMAND(false);
  return runs_;
}

void ResultsWriter::AppendRows(ResultsTable table, hid_t memory_type, const void* rows,
                               hsize_t count) {
  TableOf(table).AppendAs(memory_type, rows, count);
}

void ResultsWriter::WriteSignalChunk(std::size_t signal, hsize_t row, hsize_t first_sample,
                                     std::uint32_t filter_mask, const void* bytes,
                                     std::size_t size) {
  AQUASIM_DEMAND(signal < signals_.size() && row < run_count_);
  const hsize_t offset[2] = {row, first_sample};
  CheckH5(H5Dwrite_chunk(signals_[signal].get(), H5P_DEFAULT, filter_mask, offset, size, bytes),
          final_path_, "signal chunk write");
}

void ResultsWriter::WriteRun(const RunRecord& record) {
  const sim::RunResult& result = record.result;
  AQUASIM_DEMAND(result.columns.size() == signals_.size());
  AQUASIM_DEMAND(result.samples <= max_samples_);
  AQUASIM_DEMAND(record.swept_values.size() == swept_keys_.size());
  AQUASIM_DEMAND(result.metrics.run.size() == run_metric_count_);
  AQUASIM_DEMAND(rows_written_ < run_count_);
  const hsize_t file_row = rows_written_++;

  // The run table, wall time and swept parameters.
  const integrators::IntegratorStats& stats = result.stats;
  const RunRow row{record.index,
                   runs_.Keep(record.id),
                   sim::StatusName(result.status),
                   runs_.Keep(result.message),
                   runs_.Keep(sim::WarningsText(result.metrics.warnings)),
                   result.samples,
                   result.end_time,
                   stats.steps,
                   stats.rhs_evaluations,
                   stats.jacobian_evaluations,
                   stats.error_test_failures,
                   stats.nonlinear_failures,
                   stats.root_events,
                   stats.restarts,
                   record.seed};
  runs_.Append(&row, 1);
  wall_time_.Append(&result.wall_time, 1);
  WriteParameters(record);
  WriteEventsAndMetrics(record);
  WriteSignals(record, file_row);
}

void ResultsWriter::WriteParameters(const RunRecord& record) {
  if (!swept_keys_.empty()) {
    std::vector<unsigned char> buffer(8 * swept_keys_.size());
    for (std::size_t i = 0; i < swept_keys_.size(); ++i) {
      if (swept_keys_[i].numeric) {
        char* end = nullptr;
        const std::string& text = record.swept_values[i];
        double value = std::strtod(text.c_str(), &end);
        if (end == text.c_str()) value = std::numeric_limits<double>::quiet_NaN();
        std::memcpy(&buffer[8 * i], &value, 8);
      } else {
        const char* text = parameters_.Keep(record.swept_values[i]);
        std::memcpy(&buffer[8 * i], &text, sizeof(text));
      }
    }
    parameters_.Append(buffer.data(), 1);
  }
}

void ResultsWriter::WriteEventsAndMetrics(const RunRecord& record) {
  const sim::RunResult& result = record.result;
  std::vector<EventRow> events;
  events.reserve(result.events.size());
  for (const sim::Event& event : result.events) {
    events.push_back(
        {record.index, event.time, sim::EventKindName(event.kind), event.FileIndex(), event.value});
  }
  events_.Append(events.data(), events.size());
  std::vector<double> metric_row(1 + run_metric_count_);
  const std::uint64_t run = record.index;
  std::memcpy(&metric_row[0], &run, 8);
  std::copy(result.metrics.run.begin(), result.metrics.run.end(), metric_row.begin() + 1);
  metrics_.Append(metric_row.data(), 1);
  if (!result.metrics.items.empty()) {
    std::vector<double> item_rows;
    for (std::size_t i = 0; i < result.metrics.items.size(); ++i) {
      AQUASIM_DEMAND(result.metrics.items[i].size() == item_metric_count_);
      double head[2];
      const std::int64_t item = static_cast<std::int64_t>(i);
      std::memcpy(&head[0], &run, 8);
      std::memcpy(&head[1], &item, 8);
      item_rows.insert(item_rows.end(), head, head + 2);
      item_rows.insert(item_rows.end(), result.metrics.items[i].begin(),
                       result.metrics.items[i].end());
    }
    item_metrics_.Append(item_rows.data(), result.metrics.items.size());
  }
}

void ResultsWriter::WriteSignals(const RunRecord& record, hsize_t file_row) {
  const sim::RunResult& result = record.result;
  // Row `file_row` of every signal dataset: encoded chunks as they are, or
  // the first `samples` columns through HDF5's own filters.
  if (!record.encoded.empty()) {
    AQUASIM_DEMAND(record.encoded.size() == signals_.size());
    for (std::size_t c = 0; c < signals_.size(); ++c) {
      for (const EncodedChunk& chunk : record.encoded[c]) {
        const hsize_t offset[2] = {file_row, chunk.first_sample};
        CheckH5(H5Dwrite_chunk(signals_[c].get(), H5P_DEFAULT, 0, offset, chunk.bytes.size(),
                               chunk.bytes.data()),
                final_path_, "signal chunk write");
      }
    }
    return;
  }
  if (result.samples == 0) return;
  const hsize_t start[2] = {file_row, 0};
  const hsize_t count[2] = {1, result.samples};
  const H5Handle memory_space(H5Screate_simple(2, count, nullptr), H5Sclose);
  for (std::size_t c = 0; c < signals_.size(); ++c) {
    const H5Handle file_space(H5Dget_space(signals_[c].get()), H5Sclose);
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
    CheckH5(H5Dwrite(signals_[c].get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                     SmallConversionBuffer().get(), result.columns[c].data()),
            final_path_, "signal write");
  }
}

void ResultsWriter::Commit() {
  try {
    // A file cut short (an interrupted batch) keeps only the rows it has.
    if (rows_written_ < run_count_) {
      const hsize_t dims[2] = {rows_written_, max_samples_};
      for (const H5Handle& signal : signals_) {
        CheckH5(H5Dset_extent(signal.get(), dims), final_path_, "signal resize");
      }
    }
    // Close everything so the file is complete on disk before it is renamed.
    signals_.clear();
    for (AppendableTable* table :
         {&runs_, &events_, &wall_time_, &parameters_, &metrics_, &item_metrics_}) {
      table->Close();
    }
    WriteContentChecksums(file_.get(), temp_path_);
    // Everything to disk before the close: a flush that fails (a full
    // disk) leaves the file to Abandon, whose close then succeeds; a close
    // that fails half-way leaks HDF5's state.
    if (H5Fflush(file_.get(), H5F_SCOPE_LOCAL) < 0) {
      const std::string reason = Hdf5FailureReason();
      throw IoError("cannot finish writing '" + temp_path_ + "'" +
                    (reason.empty() ? std::string() : ": " + reason));
    }
  } catch (const IoError&) {
    Abandon();
    throw;
  }
  if (H5Fclose(file_.Release()) < 0) {
    const std::string reason = Hdf5FailureReason();
    NoteFailedFileClose();
    std::remove(temp_path_.c_str());
    throw IoError("cannot finish writing '" + temp_path_ + "'" +
                  (reason.empty() ? std::string() : ": " + reason));
  }
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_path_.c_str());
    throw IoError("cannot move the results to '" + final_path_ + "': " + reason);
  }
  committed_ = true;
}

}  // namespace aquasim::io
