// Writes a results file (layout: results_layout.h) to a temporary file in
// the target's directory and renames it over the target only on Commit(),
// so the target path is never left truncated or half-written. Runs are
// appended one at a time (streamed), in the order WriteRun is called.
#pragma once

#include <cstdint>
#include <deque>
#include <string>
#include <vector>

#include "config/sweep.h"
#include "io/chunk_encoder.h"
#include "io/hdf5_handle.h"
#include "sim/metrics.h"
#include "sim/simulator.h"

namespace aquasim::io {

struct ResultsHeader {
  std::string experiment_name;
  std::string source_path;
  std::string source_text;
  std::string merged_text;    // extends merged, --set applied, sweep kept
  std::string resolved_text;  // run 0 with every key
  std::string command_line;
  std::vector<sim::Channel> channels;
  std::vector<config::SweptKey> swept_keys;
  sim::MetricsLayout metrics;
  std::size_t run_count = 1;
  std::size_t max_samples = 0;
  double sample_period = 0.0;  // [s]
  int compression = 1;
};

// One finished run, as the writer stores it.
struct RunRecord {
  std::uint64_t index = 0;
  std::string id;
  std::uint64_t seed = 0;
  std::vector<std::string> swept_values;  // one per header.swept_keys
  sim::RunResult result;
  // Filled by ResultsWriter::Encode (on a worker thread): each signal's
  // chunks, compressed; the raw result.columns are then released.
  std::vector<std::vector<EncodedChunk>> encoded;
};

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
  hid_t dataset() const { return dataset_.get(); }
  // Flushes and closes.
  void Close();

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
};

class ResultsWriter {
 public:
  ResultsWriter(std::string final_path, const ResultsHeader& header);
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  ~ResultsWriter();

  // Compresses a run's signals for WriteRun; thread-safe (reads only the
  // writer's fixed settings), so workers call it in parallel.
  void Encode(RunRecord& record) const;
  void WriteRun(const RunRecord& record);
  // Closes the file and moves it to the final path.
  void Commit();

 private:
  void WriteHeader(const ResultsHeader& header);
  void WriteStringAttribute(hid_t object, const char* key, const std::string& value);
  void WriteStringDataset(hid_t parent, const char* key, const std::string& value);
  void CreateTables(const ResultsHeader& header);
  void CreateSignals(const ResultsHeader& header);

  std::string final_path_;
  std::string temp_path_;
  bool committed_ = false;
  std::size_t max_samples_ = 0;
  std::size_t chunk_samples_ = 0;
  int compression_ = 0;
  std::vector<config::SweptKey> swept_keys_;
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
};

}  // namespace aquasim::io
