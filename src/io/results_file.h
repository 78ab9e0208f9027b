// Opens an existing results file and checks what it is before anything reads
// it (`info`, `merge`, `run --resume`): a missing, truncated or corrupted
// file, an HDF5 file that aquasim did not write, and a file of a layout
// version this program does not read are refused with an IoError saying
// which. Also reads the identity that decides whether two files can be
// merged (same experiment, same program) and which runs a file holds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/run_ranges.h"
#include "io/hdf5_handle.h"

namespace aquasim::io {

struct ResultsIdentity {
  int layout_version = 0;
  std::string program_version;
  std::string git_revision;
  std::string command_line;
  std::string created_utc;
  std::uint64_t total_runs = 0;  // runs of the whole sweep
  std::string shard;             // "K/N", or empty
  std::string experiment_name;
  std::string source_path;
  std::string source_text;
  std::string merged_text;
  std::string resolved_text;
  std::string model_files;  // lines "NAME DIGEST" ("" without model files)
};

// An open results file with its identity checked.
struct OpenResults {
  H5Handle file;
  ResultsIdentity identity;
};

OpenResults OpenResultsFile(const std::string& path);

// File access properties of every results file aquasim opens or creates:
// the HDF5 1.10 format and a bounded metadata cache.
H5Handle BoundedFileAccess();

// A string attribute or scalar string dataset, or "" when absent.
std::string ReadStringAttribute(hid_t object, const char* name);
std::string ReadStringDataset(hid_t parent, const char* name);
// First dimension of a dataset.
hsize_t DatasetLength(hid_t dataset);

// The names of the datasets under /signals, in name order.
std::vector<std::string> SignalNames(hid_t file, const std::string& path);

// The run indices (/runs/index) a file holds; IoError unless they ascend
// strictly (row order is index order in every file aquasim writes).
RunRanges ReadRunRanges(hid_t file, const std::string& path);

// Every table and signal has one row per run (signals also one column per
// sample time); IoError naming the dataset otherwise. OpenResultsFile checks it.
void CheckRowCounts(hid_t file, const std::string& path);

// Reads every signal chunk and table row through HDF5's filters, so that a
// corrupted chunk (its Fletcher-32 checksum, or a deflate stream that does
// not decode) is found; checks that events and metric rows name the file's
// runs, and every content checksum (content_checksum.h): strings, /time,
// /experiment, attributes. Throws IoError naming the dataset (and run row).
// Returns the number of chunks checked.
std::uint64_t VerifyResultsData(hid_t file, const std::string& path);
// The signal part of it: every signal chunk, run row by run row.
std::uint64_t VerifySignalChunks(hid_t file, const std::string& path);

// How many runs of a file have each status, and how many have warnings.
struct StatusCounts {
  std::uint64_t ok = 0;
  std::uint64_t failed = 0;
  std::uint64_t incomplete = 0;
  std::uint64_t warned = 0;
};
StatusCounts ReadStatusCounts(hid_t file, const std::string& path);

}  // namespace aquasim::io
