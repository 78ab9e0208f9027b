// Results file identity checks (see results_file.h).
#include "io/results_file.h"

#include <filesystem>

#include "io/content_checksum.h"
#include "io/results_layout.h"

namespace aquasim::io {

std::string ReadStringAttribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return "";
  const H5Handle attribute(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  const H5Handle stored(H5Aget_type(attribute.get()), H5Tclose);
  if (H5Tget_class(stored.get()) != H5T_STRING || H5Tis_variable_str(stored.get()) <= 0) {
    return "";
  }
  const H5Handle type = VariableString();
  char* value = nullptr;
  if (H5Aread(attribute.get(), type.get(), &value) < 0 || value == nullptr) return "";
  std::string text(value);
  H5free_memory(value);
  return text;
}

std::string ReadStringDataset(hid_t parent, const char* name) {
  if (H5Lexists(parent, name, H5P_DEFAULT) <= 0) return "";
  const H5Handle dataset(H5Dopen2(parent, name, H5P_DEFAULT), H5Dclose);
  if (!dataset.valid()) return "";
  const H5Handle type = VariableString();
  char* value = nullptr;
  if (H5Dread(dataset.get(), type.get(), H5S_ALL, H5S_ALL, SmallConversionBuffer().get(), &value) <
          0 ||
      value == nullptr) {
    return "";
  }
  std::string text(value);
  H5free_memory(value);
  return text;
}

// File access with HDF5's metadata cache bounded to 4 MiB (its default
// grows to 32 MiB as the chunk index of a large sweep grows), so memory does
// not grow with the number of runs.
H5Handle BoundedFileAccess() {
  H5Handle plist(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5AC_cache_config_t config;
  config.version = H5AC__CURR_CACHE_CONFIG_VERSION;
  H5Pget_mdc_config(plist.get(), &config);
  config.set_initial_size = true;
  config.initial_size = 1 << 20;
  config.min_size = 1 << 20;
  config.max_size = 4 << 20;
  H5Pset_mdc_config(plist.get(), &config);
  // The HDF5 1.10 file format: fixed-size signal datasets get a fixed-array
  // chunk index (direct lookup) instead of a version-1 B-tree, whose
  // insertions and lookups dominated merging 10^4-10^5 runs.
  H5Pset_libver_bounds(plist.get(), H5F_LIBVER_V110, H5F_LIBVER_LATEST);
  return plist;
}

hsize_t DatasetLength(hid_t dataset) {
  const H5Handle space(H5Dget_space(dataset), H5Sclose);
  if (H5Sget_simple_extent_ndims(space.get()) < 1) return 0;
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  return dims[0];
}

OpenResults OpenResultsFile(const std::string& path) {
  SilenceHdf5Errors();
  std::error_code error;
  if (!std::filesystem::exists(path, error)) throw IoError(path + ": no such results file");
  if (!std::filesystem::is_regular_file(path, error)) {
    throw IoError(path + ": not a results file (not a regular file)");
  }
  if (H5Fis_hdf5(path.c_str()) <= 0) {
    throw IoError(path + ": not an HDF5 file, or truncated (no HDF5 signature)");
  }
  OpenResults results;
  results.file =
      H5Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, BoundedFileAccess().get()), H5Fclose);
  if (!results.file.valid()) {
    throw IoError(path + ": cannot be opened as HDF5 (truncated or corrupted)");
  }
  const hid_t f = results.file.get();
  ResultsIdentity& id = results.identity;
  if (ReadStringAttribute(f, "format") != kFormatName) {
    throw IoError(path + ": an HDF5 file, but not an aquasim results file (no format=\"" +
                  kFormatName + "\" attribute)");
  }
  if (H5Aexists(f, "layout_version") <= 0) {
    throw IoError(path + ": an aquasim results file without a layout_version (corrupted)");
  }
  {
    const H5Handle attribute(H5Aopen(f, "layout_version", H5P_DEFAULT), H5Aclose);
    CheckH5(H5Aread(CheckH5(attribute.get(), path, "layout_version open"), H5T_NATIVE_INT,
                    &id.layout_version),
            path, "layout_version read");
  }
  if (id.layout_version > kLayoutVersion) {
    throw IoError(path + ": results layout version " + std::to_string(id.layout_version) +
                  " was written by a newer aquasim (" + ReadStringAttribute(f, "program_version") +
                  "); this aquasim reads layout " + std::to_string(kLayoutVersion) +
                  ": upgrade aquasim to read it");
  }
  if (id.layout_version < 1) {
    throw IoError(path + ": results layout version " + std::to_string(id.layout_version) +
                  " is not a layout aquasim ever wrote (corrupted?)");
  }
  id.program_version = ReadStringAttribute(f, "program_version");
  id.git_revision = ReadStringAttribute(f, "git_revision");
  id.command_line = ReadStringAttribute(f, "command_line");
  id.created_utc = ReadStringAttribute(f, "created_utc");
  id.shard = ReadStringAttribute(f, "shard");
  if (H5Aexists(f, "total_runs") > 0) {
    const H5Handle attribute(H5Aopen(f, "total_runs", H5P_DEFAULT), H5Aclose);
    unsigned long long total = 0;
    CheckH5(H5Aread(attribute.get(), H5T_NATIVE_ULLONG, &total), path, "total_runs read");
    id.total_runs = total;
  }
  if (H5Lexists(f, "experiment", H5P_DEFAULT) <= 0) {
    throw IoError(path + ": an aquasim results file without /experiment (corrupted)");
  }
  const H5Handle group(H5Gopen2(f, "experiment", H5P_DEFAULT), H5Gclose);
  CheckH5(group.get(), path, "/experiment open");
  id.experiment_name = ReadStringAttribute(group.get(), "name");
  id.source_path = ReadStringAttribute(group.get(), "source_path");
  id.source_text = ReadStringDataset(group.get(), "source");
  id.merged_text = ReadStringDataset(group.get(), "merged");
  id.resolved_text = ReadStringDataset(group.get(), "resolved");
  id.model_files = ReadStringAttribute(group.get(), "model_files");
  for (const char* required : {"runs", "metrics", "events", "time", "signals", "timing"}) {
    if (H5Lexists(f, required, H5P_DEFAULT) <= 0) {
      throw IoError(path + ": an aquasim results file without /" + required + " (corrupted)");
    }
  }
  CheckRowCounts(f, path);
  return results;
}

void CheckRowCounts(hid_t file, const std::string& path) {
  const auto length = [&](const char* name) {
    const H5Handle dataset(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
    CheckH5(dataset.get(), path, "dataset open");
    return DatasetLength(dataset.get());
  };
  const hsize_t runs = length("runs");
  for (const char* table : {"metrics", "timing/wall_time", "parameters"}) {
    if (H5Lexists(file, "timing", H5P_DEFAULT) <= 0 || H5Lexists(file, table, H5P_DEFAULT) <= 0) {
      if (std::string(table) == "parameters") continue;
      throw IoError(path + ": an aquasim results file without /" + table + " (corrupted)");
    }
    const hsize_t rows = length(table);
    if (rows != runs) {
      throw IoError(path + ": /" + table + " has " + std::to_string(rows) + " rows for " +
                    std::to_string(runs) + " runs (corrupted: a table was cut or extended)");
    }
  }
  const hsize_t samples = length("time");
  const H5Handle signals(H5Gopen2(file, "signals", H5P_DEFAULT), H5Gclose);
  CheckH5(signals.get(), path, "/signals open");
  for (const std::string& name : SignalNames(file, path)) {
    const H5Handle dataset(H5Dopen2(signals.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    CheckH5(dataset.get(), path, "signal open");
    const H5Handle space(H5Dget_space(dataset.get()), H5Sclose);
    hsize_t dims[2] = {0, 0};
    if (H5Sget_simple_extent_ndims(space.get()) != 2) {
      throw IoError(path + ": /signals/" + name + " is not a [run, sample] dataset (corrupted)");
    }
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    if (dims[0] != runs || dims[1] != samples) {
      throw IoError(path + ": /signals/" + name + " is " + std::to_string(dims[0]) + " x " +
                    std::to_string(dims[1]) + " for " + std::to_string(runs) + " runs of " +
                    std::to_string(samples) + " samples (corrupted)");
    }
  }
}

std::vector<std::string> SignalNames(hid_t file, const std::string& path) {
  const H5Handle group(H5Gopen2(file, "signals", H5P_DEFAULT), H5Gclose);
  CheckH5(group.get(), path, "/signals open");
  // One pass over the links in name order (by-index lookups rebuild the
  // group's name table for every index: quadratic in the signals).
  std::vector<std::string> names;
  const auto collect = [](hid_t, const char* name, const H5L_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->emplace_back(name);
    return 0;
  };
  hsize_t position = 0;
  CheckH5(H5Literate(group.get(), H5_INDEX_NAME, H5_ITER_INC, &position, collect, &names), path,
          "/signals listing");
  return names;
}

namespace {

// Calls visit(row, value) for each row of the uint64 field `column` of
// `table`, read in blocks so that memory does not grow with the rows.
template <class Visit>
void ForEachIndex(hid_t file, const std::string& table, const char* column, const std::string& path,
                  Visit&& visit) {
  const H5Handle dataset(H5Dopen2(file, table.c_str(), H5P_DEFAULT), H5Dclose);
  CheckH5(dataset.get(), path, "table open");
  const hsize_t rows = DatasetLength(dataset.get());
  const H5Handle memory(H5Tcreate(H5T_COMPOUND, sizeof(std::uint64_t)), H5Tclose);
  H5Tinsert(memory.get(), column, 0, H5T_NATIVE_UINT64);
  const H5Handle file_space(H5Dget_space(dataset.get()), H5Sclose);
  constexpr hsize_t kBlock = 65536;
  std::vector<std::uint64_t> block;
  for (hsize_t first = 0; first < rows; first += kBlock) {
    const hsize_t count = std::min(kBlock, rows - first);
    block.resize(count);
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, &first, nullptr, &count, nullptr);
    const H5Handle memory_space(H5Screate_simple(1, &count, nullptr), H5Sclose);
    if (H5Dread(dataset.get(), memory.get(), memory_space.get(), file_space.get(),
                SmallConversionBuffer().get(), block.data()) < 0) {
      throw IoError(path + ": /" + table + " cannot be read (corrupted)");
    }
    for (hsize_t i = 0; i < count; ++i) visit(first + i, block[i]);
  }
}

// The `run` column of a table: every value must be one of the file's runs,
// in ascending order (rows are grouped by run).
void CheckRunColumn(hid_t file, const std::string& table, const RunRanges& runs,
                    const std::string& path) {
  std::uint64_t previous = 0;
  ForEachIndex(file, table, "run", path, [&](hsize_t row, std::uint64_t run) {
    if (!runs.Contains(run) || run < previous) {
      throw IoError(path + ": /" + table + " row " + std::to_string(row) + " names run " +
                    std::to_string(run) +
                    ", which the file does not hold in that place (corrupted)");
    }
    previous = run;
  });
}

}  // namespace

RunRanges ReadRunRanges(hid_t file, const std::string& path) {
  RunRanges runs;
  ForEachIndex(file, "runs", "index", path, [&](hsize_t row, std::uint64_t index) {
    if (row > 0 && index <= runs.back()) {
      throw IoError(path + ": its runs are not in ascending order (corrupted)");
    }
    runs.Append(index);
  });
  return runs;
}

std::uint64_t VerifyResultsData(hid_t file, const std::string& path) {
  CheckRowCounts(file, path);
  std::uint64_t chunks = 0;
  const std::string item_table = [&] {
    const H5Handle metrics(H5Dopen2(file, "metrics", H5P_DEFAULT), H5Dclose);
    return ReadStringAttribute(metrics.get(), "item_table");
  }();
  // Tables: whole, through their checksums.
  std::vector<std::string> tables{"runs", "events", "metrics", "parameters", "timing/wall_time"};
  if (!item_table.empty()) tables.push_back(item_table);
  for (const std::string& table : tables) {
    if (H5Lexists(file, table.c_str(), H5P_DEFAULT) <= 0) {
      if (table == item_table) throw IoError(path + ": /" + table + " is missing (corrupted)");
      continue;
    }
    const H5Handle dataset(H5Dopen2(file, table.c_str(), H5P_DEFAULT), H5Dclose);
    const H5Handle stored(H5Dget_type(dataset.get()), H5Tclose);
    const H5Handle memory(H5Tget_native_type(stored.get(), H5T_DIR_DEFAULT), H5Tclose);
    const H5Handle space(H5Dget_space(dataset.get()), H5Sclose);
    std::vector<unsigned char> buffer(DatasetLength(dataset.get()) * H5Tget_size(memory.get()));
    if (buffer.empty()) continue;
    if (H5Dread(dataset.get(), memory.get(), H5S_ALL, H5S_ALL, SmallConversionBuffer().get(),
                buffer.data()) < 0) {
      throw IoError(path + ": /" + table + " is corrupted (checksum or decoding failed)");
    }
    H5Dvlen_reclaim(memory.get(), space.get(), H5P_DEFAULT, buffer.data());
    ++chunks;
  }
  // Rows of events and per-item metrics belong to the file's runs.
  const RunRanges runs = ReadRunRanges(file, path);
  CheckRunColumn(file, "events", runs, path);
  CheckRunColumn(file, "metrics", runs, path);
  if (!item_table.empty()) CheckRunColumn(file, item_table, runs, path);
  // Strings, /time, /experiment and attributes: the content checksums.
  VerifyContentChecksums(file, path);
  chunks += VerifySignalChunks(file, path);
  return chunks;
}

std::uint64_t VerifySignalChunks(hid_t file, const std::string& path) {
  std::uint64_t chunks = 0;
  // Signals: run row by run row.
  const H5Handle signals(H5Gopen2(file, "signals", H5P_DEFAULT), H5Gclose);
  for (const std::string& name : SignalNames(file, path)) {
    const H5Handle dataset(H5Dopen2(signals.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
    const H5Handle space(H5Dget_space(dataset.get()), H5Sclose);
    hsize_t dims[2] = {0, 0};
    H5Sget_simple_extent_dims(space.get(), dims, nullptr);
    std::vector<double> row(dims[1]);
    const hsize_t count[2] = {1, dims[1]};
    const H5Handle memory(H5Screate_simple(2, count, nullptr), H5Sclose);
    for (hsize_t r = 0; r < dims[0] && dims[1] > 0; ++r) {
      const hsize_t start[2] = {r, 0};
      H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
      if (H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, memory.get(), space.get(),
                  SmallConversionBuffer().get(), row.data()) < 0) {
        throw IoError(path + ": /signals/" + name + " is corrupted at run row " +
                      std::to_string(r) + " (checksum or decoding failed)");
      }
      ++chunks;
    }
  }
  return chunks;
}

StatusCounts ReadStatusCounts(hid_t file, const std::string& path) {
  const H5Handle dataset(H5Dopen2(file, "runs", H5P_DEFAULT), H5Dclose);
  CheckH5(dataset.get(), path, "/runs open");
  const hsize_t rows = DatasetLength(dataset.get());
  const H5Handle text = VariableString();
  // Each run's status, and its warnings where the file has them.
  const H5Handle stored(H5Dget_type(dataset.get()), H5Tclose);
  const bool warned = H5Tget_member_index(stored.get(), "warnings") >= 0;
  const std::size_t fields = warned ? 2 : 1;
  const H5Handle memory(H5Tcreate(H5T_COMPOUND, fields * sizeof(char*)), H5Tclose);
  H5Tinsert(memory.get(), "status", 0, text.get());
  if (warned) H5Tinsert(memory.get(), "warnings", sizeof(char*), text.get());
  std::vector<char*> values(rows * fields, nullptr);
  if (rows > 0 && H5Dread(dataset.get(), memory.get(), H5S_ALL, H5S_ALL,
                          SmallConversionBuffer().get(), values.data()) < 0) {
    throw IoError(path + ": /runs cannot be read (corrupted)");
  }
  StatusCounts counts;
  for (std::size_t r = 0; r < rows; ++r) {
    const char* value = values[r * fields];
    const std::string status = value != nullptr ? value : "";
    if (status == "ok") ++counts.ok;
    if (status == "failed") ++counts.failed;
    if (status == "incomplete") ++counts.incomplete;
    if (warned && values[r * fields + 1] != nullptr && values[r * fields + 1][0] != '\0') {
      ++counts.warned;
    }
  }
  for (char* value : values) H5free_memory(value);
  return counts;
}

}  // namespace aquasim::io
