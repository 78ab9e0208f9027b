// Writes a results file (layout: results_layout.h) to a temporary file in
// the target's directory and renames it over the target only on Commit(),
// so the target path is never left truncated or half-written. Runs are
// appended one at a time (streamed), in the order WriteRun is called.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "io/chunk_encoder.h"
#include "io/hdf5_handle.h"
#include "io/search_tables.h"
#include "sim/metrics.h"
#include "sim/simulator.h"

namespace aquasim::io {

// A key the sweep or search sets, as the /runs table records it: a column
// of numbers, or of text.
struct RecordedKey {
  std::string path;
  bool numeric = true;
};

struct ResultsHeader {
  std::string experiment_name;
  std::string source_path;
  std::string source_text;
  std::string merged_text;    // extends merged, --set applied, sweep kept
  std::string resolved_text;  // run 0 with every key
  std::string model_files;    // lines "NAME DIGEST": the files the runs' models read
  std::string command_line;
  std::vector<sim::Channel> channels;
  std::vector<RecordedKey> swept_keys;
  sim::MetricsLayout metrics;
  std::size_t run_count = 1;     // runs in this file
  std::uint64_t total_runs = 1;  // runs of the whole sweep
  std::string shard;             // "K/N" for a shard's file, else empty
  std::size_t max_samples = 0;
  double sample_period = 0.0;  // [s]
  int compression = 1;
  bool float32_samples = false;  // signal datasets in single precision
};

// One finished run, as the writer stores it.
struct RunRecord {
  std::uint64_t index = 0;
  std::string id;
  std::uint64_t seed = 0;
  std::vector<std::string> swept_values;  // one per header.swept_keys
  sim::RunResult result;
  // Filled by RunEncoder::Encode (on a worker thread): each signal's
  // chunks, compressed; the raw result.columns are then released.
  std::vector<std::vector<EncodedChunk>> encoded;
};

// Samples per stored chunk of a signal row.
std::size_t ChunkSamples(std::size_t max_samples);

// Compresses a run's signals into the chunks the writer stores as they are.
// Depends only on the header's fixed settings, so worker threads share one.
class RunEncoder {
 public:
  explicit RunEncoder(const ResultsHeader& header);
  void Encode(RunRecord& record) const;

 private:
  std::size_t chunk_samples_;
  int compression_;
  bool float32_samples_;
};

// The tables of a results file, for copying rows between files (merge).
enum class ResultsTable { kRuns, kEvents, kWallTime, kParameters, kMetrics, kItemMetrics };

// A 1-D extendible table of fixed-size rows. Rows are buffered and stored
// a chunk at a time (an HDF5 append costs about as much for one row as for
// a thousand); text fields point into strings the table keeps until then.
class AppendableTable {
 public:
  AppendableTable() = default;
  AppendableTable(hid_t parent, const char* name, H5Handle memory_type, hsize_t chunk,
                  const std::string& file);
  // A copy of `text` that lives until the rows using it are stored.
  const char* Keep(const std::string& text);
  void Append(const void* rows, hsize_t count);
  // Stores the buffered rows.
  void Flush();
  // Stores `count` rows given in `memory_type` (converted by HDF5) now.
  void AppendAs(hid_t memory_type, const void* rows, hsize_t count);
  hid_t dataset() const { return dataset_.get(); }
  // Flushes and closes.
  void Close();
  // Closes without storing the buffered rows (the file is being abandoned).
  void Discard() noexcept;

 private:
  H5Handle dataset_;
  H5Handle type_;
  std::size_t row_size_ = 0;
  hsize_t chunk_ = 0;
  hsize_t rows_ = 0;
  std::vector<unsigned char> pending_;
  hsize_t pending_rows_ = 0;
  std::deque<std::string> kept_;
  std::string file_;
  // Extends the dataset by `count` rows given in `memory_type`.
  void Store(hid_t memory_type, const void* rows, hsize_t count);
};

class ResultsWriter {
 public:
  ResultsWriter(std::string final_path, const ResultsHeader& header);
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  ~ResultsWriter();

  // Appends a run (the next row of the file).
  void WriteRun(const RunRecord& record);
  // Writes a search's tables (search_tables.h); once, before Commit.
  void WriteSearch(const SearchTables& tables);
  // Closes the file and moves it to the final path. A file that received
  // fewer runs than the header announced is cut to the runs it has.
  void Commit();

  // Row-level copying from another results file of the same experiment
  // (merge): `count` rows of `table` in `memory_type`, stored as they are;
  // one stored chunk of signal `signal` at the file's row `row`; and the
  // number of runs so copied.
  void AppendRows(ResultsTable table, hid_t memory_type, const void* rows, hsize_t count);
  void WriteSignalChunk(std::size_t signal, hsize_t row, hsize_t first_sample,
                        std::uint32_t filter_mask, const void* bytes, std::size_t size);
  void AddCopiedRuns(std::size_t count) { rows_written_ += count; }
  std::size_t rows_written() const { return rows_written_; }
  // The signal datasets' names, in the file's order, and the bytes of one
  // stored sample (8, or 4 for float32 storage).
  const std::vector<std::string>& signal_names() const { return signal_names_; }
  std::size_t sample_bytes() const { return sample_bytes_; }

 private:
  // Closes every object and the file, and deletes the temporary file.
  void Abandon() noexcept;
  void WriteHeader(const ResultsHeader& header);
  void WriteStringAttribute(hid_t object, const char* key, const std::string& value);
  void WriteStringDataset(hid_t parent, const char* key, const std::string& value);
  void CreateTables(const ResultsHeader& header);
  void CreateParameterAndMetricTables(const ResultsHeader& header);
  // The parts of WriteRun: the swept values' row, the events and metrics
  // rows, the signals' row `file_row`.
  void WriteParameters(const RunRecord& record);
  void WriteEventsAndMetrics(const RunRecord& record);
  void WriteSignals(const RunRecord& record, hsize_t file_row);
  void CreateSignals(const ResultsHeader& header);
  AppendableTable& TableOf(ResultsTable table);

  std::string final_path_;
  std::string temp_path_;
  bool committed_ = false;
  std::size_t max_samples_ = 0;
  std::size_t run_count_ = 0;
  std::size_t rows_written_ = 0;
  std::vector<RecordedKey> swept_keys_;
  std::size_t run_metric_count_ = 0;
  std::size_t item_metric_count_ = 0;
  H5Handle file_;
  H5Handle string_type_;
  AppendableTable runs_;
  AppendableTable events_;
  AppendableTable wall_time_;
  AppendableTable parameters_;
  AppendableTable metrics_;
  AppendableTable item_metrics_;
  std::vector<H5Handle> signals_;
  std::vector<std::string> signal_names_;
  std::size_t sample_bytes_ = sizeof(double);
};

}  // namespace aquasim::io
