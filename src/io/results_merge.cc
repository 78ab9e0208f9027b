// Results merge (see results_merge.h).
#include "io/results_merge.h"

#include <algorithm>

#include "common/errors.h"
#include "io/chunk_encoder.h"
#include "io/content_checksum.h"

namespace aquasim::io {
namespace {

// Rows read and written per block when copying a table.
constexpr hsize_t kBlockRows = 4096;

InputError PartError(const std::string& path, const std::string& message) {
  return InputError(SourceLocation{path, 0, 0}, "", message);
}

// What must be equal for two files to be parts of one sweep.
void CheckSameSweep(const ResultsPart& reference, const ResultsPart& part) {
  const ResultsIdentity& a = reference.identity;
  const ResultsIdentity& b = part.identity;
  const auto differs = [&](const std::string& what) {
    return PartError(part.path, "cannot be merged with " + reference.path + ": " + what);
  };
  if (a.program_version != b.program_version || a.git_revision != b.git_revision) {
    throw differs("written by aquasim " + b.program_version + " (" + b.git_revision +
                  "), the other by " + a.program_version + " (" + a.git_revision + ")");
  }
  if (a.layout_version != b.layout_version) throw differs("a different results layout");
  if (a.merged_text != b.merged_text || a.resolved_text != b.resolved_text) {
    throw differs("it comes from a different experiment (or other --set values)");
  }
  if (a.model_files != b.model_files) {
    throw differs("its runs read other model files (a height map's contents differ):\n" +
                  b.model_files + "the other's:\n" + a.model_files);
  }
  if (a.total_runs != b.total_runs) {
    throw differs("its sweep has " + std::to_string(b.total_runs) + " runs, the other's " +
                  std::to_string(a.total_runs));
  }
}

// The file-side compound (or atomic) type of a table, as native memory.
H5Handle NativeType(hid_t dataset) {
  const H5Handle stored(H5Dget_type(dataset), H5Tclose);
  return H5Handle(H5Tget_native_type(stored.get(), H5T_DIR_DEFAULT), H5Tclose);
}

void CopyTable(hid_t input, const char* name, const std::string& path, ResultsTable table,
               ResultsWriter& writer) {
  if (H5Lexists(input, name, H5P_DEFAULT) <= 0) return;
  const H5Handle dataset(H5Dopen2(input, name, H5P_DEFAULT), H5Dclose);
  CheckH5(dataset.get(), path, "table open");
  const H5Handle memory = NativeType(dataset.get());
  const std::size_t row_size = H5Tget_size(memory.get());
  const hsize_t rows = DatasetLength(dataset.get());
  std::vector<unsigned char> buffer;
  const H5Handle file_space(H5Dget_space(dataset.get()), H5Sclose);
  for (hsize_t first = 0; first < rows; first += kBlockRows) {
    const hsize_t count = std::min(kBlockRows, rows - first);
    buffer.assign(count * row_size, 0);
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &first, nullptr, &count, nullptr);
    const H5Handle memory_space(H5Screate_simple(1, &count, nullptr), H5Sclose);
    if (H5Dread(dataset.get(), memory.get(), memory_space.get(), file_space.get(),
                SmallConversionBuffer().get(), buffer.data()) < 0) {
      throw IoError(path + ": /" + name + " cannot be read (corrupted)");
    }
    writer.AppendRows(table, memory.get(), buffer.data(), count);
    H5Dvlen_reclaim(memory.get(), memory_space.get(), H5P_DEFAULT, buffer.data());
  }
}

}  // namespace

ResultsPart ReadResultsPart(const std::string& path) {
  OpenResults results = OpenResultsFile(path);
  ResultsPart part;
  part.path = path;
  part.identity = results.identity;
  part.runs = ReadRunRanges(results.file.get(), path);
  part.statuses = ReadStatusCounts(results.file.get(), path);
  if (H5Aexists(results.file.get(), "total_runs") <= 0) {
    throw IoError(path +
                  ": written by an aquasim from before shards and merging (no total_runs "
                  "attribute); `info` and the analysis scripts read it, but it cannot be "
                  "merged or resumed: run the experiment again");
  }
  return part;
}

namespace {

// Every index of [first, end) in exactly one part: the parts' ranges,
// sorted, must tile it (missing runs allowed with `allow_missing`).
void CheckTiling(const std::vector<ResultsPart>& parts, std::uint64_t first, std::uint64_t end,
                 bool allow_missing) {
  struct Piece {
    RunRange range;
    const ResultsPart* part;
  };
  std::vector<Piece> pieces;
  for (const ResultsPart& part : parts) {
    for (const RunRange& range : part.runs.ranges()) {
      if (range.first < first || range.end > end) {
        const std::uint64_t outside = range.first < first ? range.first : range.end - 1;
        throw PartError(part.path, "holds run " + std::to_string(outside) + ", outside runs " +
                                       std::to_string(first) + "-" + std::to_string(end - 1) +
                                       " of this merge");
      }
      pieces.push_back({range, &part});
    }
  }
  std::sort(pieces.begin(), pieces.end(),
            [](const Piece& a, const Piece& b) { return a.range.first < b.range.first; });
  RunRanges missing;
  RunRanges twice;
  std::string twice_where;
  std::uint64_t covered = first;  // every run below is in some part
  const ResultsPart* covering = nullptr;
  for (const Piece& piece : pieces) {
    if (piece.range.first > covered) missing.Append(covered, piece.range.first);
    if (piece.range.first < covered) {
      const std::uint64_t overlap_end = std::min(covered, piece.range.end);
      if (twice.empty()) {
        twice_where = "run " + std::to_string(piece.range.first) + " is in " + covering->path +
                      ", " + piece.part->path;
      }
      // Overlaps arrive in ascending order of their starts but may nest.
      const std::uint64_t from =
          twice.empty() ? piece.range.first : std::max(piece.range.first, twice.back() + 1);
      twice.Append(from, std::max(from, overlap_end));
    }
    if (piece.range.end > covered) {
      covered = piece.range.end;
      covering = piece.part;
    }
  }
  if (covered < end) missing.Append(covered, end);
  if (!twice.empty()) {
    throw InputError(SourceLocation{"cannot merge", 0, 0}, "",
                     std::to_string(twice.size()) + " run" + (twice.size() == 1 ? " is" : "s are") +
                         " in more than one file: runs " + twice.Describe() + " (" + twice_where +
                         ")");
  }
  if (!missing.empty() && !allow_missing) {
    throw InputError(SourceLocation{"cannot merge", 0, 0}, "",
                     std::to_string(missing.size()) + " of " + std::to_string(end - first) +
                         " runs are missing: runs " + missing.Describe() +
                         " (is a shard's file absent or incomplete?)");
  }
}

// The parts holding runs, in run order; their runs must not interleave.
std::vector<ResultsPart> InRunOrder(std::vector<ResultsPart> parts) {
  std::sort(parts.begin(), parts.end(), [](const ResultsPart& a, const ResultsPart& b) {
    const std::uint64_t fa = a.runs.empty() ? 0 : a.runs.front();
    const std::uint64_t fb = b.runs.empty() ? 0 : b.runs.front();
    return fa < fb;
  });
  std::vector<ResultsPart> ordered;
  for (ResultsPart& part : parts) {
    if (part.runs.empty()) continue;
    if (!ordered.empty() && ordered.back().runs.back() > part.runs.front()) {
      throw PartError(part.path, "its runs interleave with those of " + ordered.back().path +
                                     " (merge takes files that each hold a contiguous share)");
    }
    ordered.push_back(std::move(part));
  }
  return ordered;
}

// A part's signal dataset, opened for copying its chunks as stored.
struct StoredSignal {
  H5Handle dataset;
  int fletcher_filter = -1;  // Fletcher-32's place in the pipeline, or -1
};

// The part's [run, sample] signals of `names` (all chunked by run, with
// `runs` rows); their sample count and chunk length into `samples`,
// `chunk_samples`.
std::vector<StoredSignal> OpenStoredSignals(hid_t f, const std::string& path,
                                            const std::vector<std::string>& names, std::size_t runs,
                                            std::size_t sample_bytes, hsize_t& samples,
                                            hsize_t& chunk_samples) {
  const H5Handle signals(H5Gopen2(f, "signals", H5P_DEFAULT), H5Gclose);
  CheckH5(signals.get(), path, "/signals open");
  std::vector<StoredSignal> stored;
  for (const std::string& name : names) {
    if (H5Lexists(signals.get(), name.c_str(), H5P_DEFAULT) <= 0) {
      throw IoError(path + ": has no signal '" + name + "' (not from this experiment?)");
    }
    H5Handle dataset(H5Dopen2(signals.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    const H5Handle space(H5Dget_space(dataset.get()), H5Sclose);
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space.get()) != 2) {
      throw IoError(path + ": /signals/" + name + " is not a [run, sample] dataset");
    }
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    if (dims[0] != runs) {
      throw IoError(path + ": /signals/" + name + " has " + std::to_string(dims[0]) + " rows for " +
                    std::to_string(runs) + " runs (corrupted)");
    }
    samples = dims[1];
    const H5Handle type(H5Dget_type(dataset.get()), H5Tclose);
    if (H5Tget_size(type.get()) != sample_bytes) {
      throw IoError(path + ": /signals/" + name + " stores " +
                    std::to_string(8 * H5Tget_size(type.get())) + "-bit samples, the output " +
                    std::to_string(8 * sample_bytes) + "-bit (output.storage differs)");
    }
    const H5Handle plist(H5Dget_create_plist(dataset.get()), H5Pclose);
    hsize_t chunk[2] = {1, 1};
    if (H5Pget_layout(plist.get()) != H5D_CHUNKED || H5Pget_chunk(plist.get(), 2, chunk) != 2) {
      throw IoError(path + ": /signals/" + name + " is not chunked by run");
    }
    chunk_samples = chunk[1];
    int fletcher = -1;
    for (int k = 0; k < H5Pget_nfilters(plist.get()); ++k) {
      unsigned flags = 0;
      std::size_t values = 0;
      unsigned filter_config = 0;
      if (H5Pget_filter2(plist.get(), static_cast<unsigned>(k), &flags, &values, nullptr, 0,
                         nullptr, &filter_config) == H5Z_FILTER_FLETCHER32) {
        fletcher = k;
      }
    }
    stored.push_back({std::move(dataset), fletcher});
  }
  return stored;
}

// Copies signal `s`'s chunks of part row `row` as stored (checking their
// Fletcher-32, which the copy does not pass through) to writer row `to`.
void CopySignalRow(const StoredSignal& signal, std::size_t s, std::size_t row, std::size_t to,
                   hsize_t samples, hsize_t chunk_samples, const std::string& path,
                   ResultsWriter& writer, std::vector<unsigned char>& bytes) {
  for (hsize_t sample = 0; sample < samples; sample += chunk_samples) {
    const hsize_t offset[2] = {row, sample};
    // (H5Dget_chunk_storage_size is a direct index lookup; 1.10's
    // H5Dget_chunk_info_by_coord scans every chunk.)
    hsize_t size = 0;
    CheckH5(H5Dget_chunk_storage_size(signal.dataset.get(), offset, &size), path, "chunk lookup");
    if (size == 0) continue;  // never written: NaN fill
    bytes.resize(size);
    std::uint32_t mask = 0;
    if (H5Dread_chunk(signal.dataset.get(), H5P_DEFAULT, offset, &mask, bytes.data()) < 0) {
      throw IoError(path + ": a chunk of /signals/" + writer.signal_names()[s] +
                    " cannot be read (corrupted)");
    }
    const int fletcher = signal.fletcher_filter;
    if (fletcher >= 0 && (mask & (1u << fletcher)) == 0 &&
        !VerifyFletcher32(bytes.data(), bytes.size())) {
      throw IoError(path + ": /signals/" + writer.signal_names()[s] + " is corrupted at run row " +
                    std::to_string(row) + " (Fletcher-32 checksum mismatch)");
    }
    writer.WriteSignalChunk(s, to, sample, mask, bytes.data(), bytes.size());
  }
}

// The tables, which hold the global run index in every row.
void CopyTables(hid_t f, const std::string& path, ResultsWriter& writer) {
  const std::string item_table = [&] {
    const H5Handle metrics(H5Dopen2(f, "metrics", H5P_DEFAULT), H5Dclose);
    return ReadStringAttribute(metrics.get(), "item_table");
  }();
  CopyTable(f, "runs", path, ResultsTable::kRuns, writer);
  CopyTable(f, "events", path, ResultsTable::kEvents, writer);
  CopyTable(f, "timing/wall_time", path, ResultsTable::kWallTime, writer);
  CopyTable(f, "parameters", path, ResultsTable::kParameters, writer);
  CopyTable(f, "metrics", path, ResultsTable::kMetrics, writer);
  if (!item_table.empty())
    CopyTable(f, item_table.c_str(), path, ResultsTable::kItemMetrics, writer);
}

}  // namespace

std::vector<ResultsPart> PlanMerge(std::vector<ResultsPart> parts, std::uint64_t first,
                                   std::uint64_t end, bool allow_missing) {
  if (parts.empty())
    throw InputError(SourceLocation{"cannot merge", 0, 0}, "", "no results files given");
  for (const ResultsPart& part : parts) CheckSameSweep(parts.front(), part);
  CheckTiling(parts, first, end, allow_missing);
  return InRunOrder(std::move(parts));
}

bool CopyRuns(const ResultsPart& part, ResultsWriter& writer, const std::function<bool()>& stop) {
  OpenResults results = OpenResultsFile(part.path);
  const hid_t f = results.file.get();
  const std::string& path = part.path;
  const std::size_t runs = part.runs.size();
  const std::size_t first_row = writer.rows_written();
  // Strings, /time and the tables' values are checked before they are
  // copied (the signal chunks as they are copied).
  VerifyContentChecksums(f, path);

  // The signals, chunk by chunk, as stored.
  hsize_t samples = 0;
  hsize_t chunk_samples = 1;
  const std::vector<StoredSignal> signals = OpenStoredSignals(
      f, path, writer.signal_names(), runs, writer.sample_bytes(), samples, chunk_samples);
  std::vector<unsigned char> bytes;
  for (std::size_t row = 0; row < runs; ++row) {
    if (stop && row % 64 == 0 && stop()) return false;
    for (std::size_t s = 0; s < signals.size(); ++s) {
      CopySignalRow(signals[s], s, row, first_row + row, samples, chunk_samples, path, writer,
                    bytes);
    }
  }
  CopyTables(f, path, writer);
  writer.AddCopiedRuns(runs);
  return true;
}

}  // namespace aquasim::io
