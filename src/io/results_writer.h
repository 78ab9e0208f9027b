// Writes a results file (layout: results_layout.h) to a temporary file in
// the target's directory and renames it over the target only on Commit(),
// so the target path is never left truncated or half-written.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "io/hdf5_handle.h"
#include "sim/simulator.h"

namespace aquasim::io {

struct ResultsHeader {
  std::string experiment_name;
  std::string source_path;
  std::string source_text;
  std::string resolved_text;
  std::string command_line;
  std::vector<sim::Channel> channels;
  std::size_t run_count = 1;
  std::size_t max_samples = 0;
  double sample_period = 0.0;  // [s]
  int compression = 4;
};

class ResultsWriter {
 public:
  ResultsWriter(std::string final_path, const ResultsHeader& header);
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  ~ResultsWriter();

  // Stores run `index` (0-based, < run_count) with its id.
  void WriteRun(std::uint64_t index, const std::string& id, const sim::RunResult& result);
  // Closes the file and moves it to the final path.
  void Commit();

 private:
  void WriteHeader(const ResultsHeader& header);
  void AppendRunRow(std::uint64_t index, const std::string& id, const sim::RunResult& result);
  void AppendEvents(std::uint64_t index, const sim::RunResult& result);

  std::string final_path_;
  std::string temp_path_;
  bool committed_ = false;
  std::size_t max_samples_ = 0;
  std::vector<std::string> channel_names_;
  H5Handle file_;
  H5Handle string_type_;
  H5Handle run_type_;
  H5Handle event_type_;
  H5Handle runs_;
  H5Handle events_;
  H5Handle wall_time_;
  std::vector<H5Handle> signals_;
  hsize_t run_rows_ = 0;
  hsize_t event_rows_ = 0;
};

}  // namespace aquasim::io
