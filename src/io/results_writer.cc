// Results file writer (see results_writer.h and results_layout.h).
#include "io/results_writer.h"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <limits>

#include "common/build_info.h"
#include "io/results_layout.h"

namespace aquasim::io {
namespace {

// Row of /runs in memory.
struct RunRow {
  std::uint64_t index;
  const char* id;
  const char* status;
  const char* message;
  std::uint64_t samples;
  double end_time;
  std::uint64_t steps;
  std::uint64_t rhs_evaluations;
};

// Row of /events in memory.
struct EventRow {
  std::uint64_t run;
  double time;
  const char* kind;
  std::int32_t index;
  double value;
};

H5Handle VariableString() {
  H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

// Property list that keeps creation times out of object headers, so that
// identical experiments give identical files apart from the root attributes.
H5Handle NoTimesPlist(hid_t plist_class) {
  H5Handle plist(H5Pcreate(plist_class), H5Pclose);
  H5Pset_obj_track_times(plist.get(), false);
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

ResultsWriter::ResultsWriter(std::string final_path, const ResultsHeader& header)
    : final_path_(std::move(final_path)), max_samples_(header.max_samples) {
  SilenceHdf5Errors();
  const std::filesystem::path target(final_path_);
  // A hidden name in the target's directory, so the rename is atomic.
  std::string temp_name = ".";
  temp_name.append(target.filename().string());
  temp_name.append(".tmp-").append(std::to_string(::getpid()));
  temp_path_ = (target.parent_path() / temp_name).string();
  file_ =
      H5Handle(H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file_.valid()) {
    throw IoError("cannot create '" + temp_path_ + "' next to the output '" + final_path_ +
                  "' (is the directory writable?)");
  }
  string_type_ = VariableString();
  WriteHeader(header);
}

ResultsWriter::~ResultsWriter() {
  if (!committed_) {
    file_.Reset();
    std::remove(temp_path_.c_str());
  }
}

void ResultsWriter::WriteHeader(const ResultsHeader& header) {
  const hid_t file = file_.get();
  const std::string& name = final_path_;
  const H5Handle group_plist = NoTimesPlist(H5P_GROUP_CREATE);
  const H5Handle scalar(H5Screate(H5S_SCALAR), H5Sclose);

  const auto write_string_attribute = [&](hid_t object, const char* key, const std::string& value) {
    H5Handle attribute(
        H5Acreate2(object, key, string_type_.get(), scalar.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    const char* data = value.c_str();
    CheckH5(H5Awrite(CheckH5(attribute.get(), name, "attribute create"), string_type_.get(), &data),
            name, "attribute write");
  };
  const auto write_string_dataset = [&](hid_t parent, const char* key, const std::string& value) {
    const H5Handle plist = NoTimesPlist(H5P_DATASET_CREATE);
    H5Handle dataset(H5Dcreate2(parent, key, string_type_.get(), scalar.get(), H5P_DEFAULT,
                                plist.get(), H5P_DEFAULT),
                     H5Dclose);
    const char* data = value.c_str();
    CheckH5(H5Dwrite(CheckH5(dataset.get(), name, "dataset create"), string_type_.get(), H5S_ALL,
                     H5S_ALL, H5P_DEFAULT, &data),
            name, "dataset write");
  };

  // Root attributes: format, layout version, provenance.
  write_string_attribute(file, "format", kFormatName);
  {
    H5Handle attribute(
        H5Acreate2(file, "layout_version", H5T_STD_I32LE, scalar.get(), H5P_DEFAULT, H5P_DEFAULT),
        H5Aclose);
    const int version = kLayoutVersion;
    CheckH5(H5Awrite(attribute.get(), H5T_NATIVE_INT, &version), name, "attribute write");
  }
  write_string_attribute(file, "program_version", ProgramVersion());
  write_string_attribute(file, "git_revision", GitRevision());
  write_string_attribute(file, "command_line", header.command_line);
  write_string_attribute(file, "created_utc", UtcNow());

  // The experiment as given and as resolved.
  {
    H5Handle group(H5Gcreate2(file, "experiment", H5P_DEFAULT, group_plist.get(), H5P_DEFAULT),
                   H5Gclose);
    CheckH5(group.get(), name, "group create");
    write_string_attribute(group.get(), "name", header.experiment_name);
    write_string_attribute(group.get(), "source_path", header.source_path);
    write_string_dataset(group.get(), "source", header.source_text);
    write_string_dataset(group.get(), "resolved", header.resolved_text);
  }

  // Tables, appended run by run.
  run_type_ = H5Handle(H5Tcreate(H5T_COMPOUND, sizeof(RunRow)), H5Tclose);
  H5Tinsert(run_type_.get(), "index", HOFFSET(RunRow, index), H5T_NATIVE_UINT64);
  H5Tinsert(run_type_.get(), "id", HOFFSET(RunRow, id), string_type_.get());
  H5Tinsert(run_type_.get(), "status", HOFFSET(RunRow, status), string_type_.get());
  H5Tinsert(run_type_.get(), "message", HOFFSET(RunRow, message), string_type_.get());
  H5Tinsert(run_type_.get(), "samples", HOFFSET(RunRow, samples), H5T_NATIVE_UINT64);
  H5Tinsert(run_type_.get(), "end_time", HOFFSET(RunRow, end_time), H5T_NATIVE_DOUBLE);
  H5Tinsert(run_type_.get(), "steps", HOFFSET(RunRow, steps), H5T_NATIVE_UINT64);
  H5Tinsert(run_type_.get(), "rhs_evaluations", HOFFSET(RunRow, rhs_evaluations),
            H5T_NATIVE_UINT64);
  event_type_ = H5Handle(H5Tcreate(H5T_COMPOUND, sizeof(EventRow)), H5Tclose);
  H5Tinsert(event_type_.get(), "run", HOFFSET(EventRow, run), H5T_NATIVE_UINT64);
  H5Tinsert(event_type_.get(), "time", HOFFSET(EventRow, time), H5T_NATIVE_DOUBLE);
  H5Tinsert(event_type_.get(), "kind", HOFFSET(EventRow, kind), string_type_.get());
  H5Tinsert(event_type_.get(), "index", HOFFSET(EventRow, index), H5T_NATIVE_INT32);
  H5Tinsert(event_type_.get(), "value", HOFFSET(EventRow, value), H5T_NATIVE_DOUBLE);

  const auto create_table = [&](const char* key, hid_t type, hsize_t chunk) {
    const hsize_t dims[1] = {0};
    const hsize_t max_dims[1] = {H5S_UNLIMITED};
    const H5Handle space(H5Screate_simple(1, dims, max_dims), H5Sclose);
    const H5Handle plist = NoTimesPlist(H5P_DATASET_CREATE);
    H5Pset_chunk(plist.get(), 1, &chunk);
    H5Handle dataset(
        H5Dcreate2(file, key, type, space.get(), H5P_DEFAULT, plist.get(), H5P_DEFAULT), H5Dclose);
    CheckH5(dataset.get(), name, "table create");
    return dataset;
  };
  runs_ = create_table("runs", run_type_.get(), 256);
  events_ = create_table("events", event_type_.get(), 1024);
  {
    H5Handle group(H5Gcreate2(file, "timing", H5P_DEFAULT, group_plist.get(), H5P_DEFAULT),
                   H5Gclose);
    wall_time_ = create_table("timing/wall_time", H5T_NATIVE_DOUBLE, 256);
  }

  // The shared sample times.
  {
    const hsize_t dims[1] = {static_cast<hsize_t>(header.max_samples)};
    const H5Handle space(H5Screate_simple(1, dims, nullptr), H5Sclose);
    const H5Handle plist = NoTimesPlist(H5P_DATASET_CREATE);
    H5Handle dataset(H5Dcreate2(file, "time", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, plist.get(),
                                H5P_DEFAULT),
                     H5Dclose);
    std::vector<double> times(header.max_samples);
    for (std::size_t k = 0; k < times.size(); ++k) {
      times[k] = static_cast<double>(k) * header.sample_period;
    }
    CheckH5(H5Dwrite(CheckH5(dataset.get(), name, "dataset create"), H5T_NATIVE_DOUBLE, H5S_ALL,
                     H5S_ALL, H5P_DEFAULT, times.data()),
            name, "dataset write");
    write_string_attribute(dataset.get(), "unit", "s");
    write_string_attribute(dataset.get(), "description", "sample times");
  }

  // One [run, sample] dataset per signal, NaN-filled, chunked by run.
  H5Handle signals(H5Gcreate2(file, "signals", H5P_DEFAULT, group_plist.get(), H5P_DEFAULT),
                   H5Gclose);
  CheckH5(signals.get(), name, "group create");
  const hsize_t dims[2] = {static_cast<hsize_t>(header.run_count),
                           static_cast<hsize_t>(header.max_samples)};
  const hsize_t chunk[2] = {1, std::min<hsize_t>(dims[1], 1u << 16)};
  const H5Handle space(H5Screate_simple(2, dims, nullptr), H5Sclose);
  const H5Handle plist = NoTimesPlist(H5P_DATASET_CREATE);
  H5Pset_chunk(plist.get(), 2, chunk);
  const double fill = std::numeric_limits<double>::quiet_NaN();
  H5Pset_fill_value(plist.get(), H5T_NATIVE_DOUBLE, &fill);
  if (header.compression > 0) {
    H5Pset_shuffle(plist.get());
    H5Pset_deflate(plist.get(), static_cast<unsigned>(header.compression));
  }
  for (const sim::Channel& channel : header.channels) {
    H5Handle dataset(H5Dcreate2(signals.get(), channel.name.c_str(), H5T_IEEE_F64LE, space.get(),
                                H5P_DEFAULT, plist.get(), H5P_DEFAULT),
                     H5Dclose);
    CheckH5(dataset.get(), name, "signal dataset create");
    write_string_attribute(dataset.get(), "unit", channel.unit);
    write_string_attribute(dataset.get(), "description", channel.description);
    channel_names_.push_back(channel.name);
    signals_.push_back(std::move(dataset));
  }
}

void ResultsWriter::AppendRunRow(std::uint64_t index, const std::string& id,
                                 const sim::RunResult& result) {
  const RunRow row{index,
                   id.c_str(),
                   sim::StatusName(result.status),
                   result.message.c_str(),
                   result.samples,
                   result.end_time,
                   result.stats.steps,
                   result.stats.rhs_evaluations};
  const auto append = [&](hid_t dataset, hid_t type, const void* data) {
    const hsize_t new_size[1] = {run_rows_ + 1};
    CheckH5(H5Dset_extent(dataset, new_size), final_path_, "table extend");
    const H5Handle file_space(H5Dget_space(dataset), H5Sclose);
    const hsize_t start[1] = {run_rows_};
    const hsize_t count[1] = {1};
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
    const H5Handle memory_space(H5Screate_simple(1, count, nullptr), H5Sclose);
    CheckH5(H5Dwrite(dataset, type, memory_space.get(), file_space.get(), H5P_DEFAULT, data),
            final_path_, "table write");
  };
  append(runs_.get(), run_type_.get(), &row);
  append(wall_time_.get(), H5T_NATIVE_DOUBLE, &result.wall_time);
  ++run_rows_;
}

void ResultsWriter::AppendEvents(std::uint64_t index, const sim::RunResult& result) {
  if (result.events.empty()) return;
  std::vector<EventRow> rows;
  rows.reserve(result.events.size());
  for (const sim::Event& event : result.events) {
    rows.push_back({index, event.time, event.kind.c_str(), event.index, event.value});
  }
  const hsize_t count[1] = {rows.size()};
  const hsize_t new_size[1] = {event_rows_ + rows.size()};
  CheckH5(H5Dset_extent(events_.get(), new_size), final_path_, "table extend");
  const H5Handle file_space(H5Dget_space(events_.get()), H5Sclose);
  const hsize_t start[1] = {event_rows_};
  H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
  const H5Handle memory_space(H5Screate_simple(1, count, nullptr), H5Sclose);
  CheckH5(H5Dwrite(events_.get(), event_type_.get(), memory_space.get(), file_space.get(),
                   H5P_DEFAULT, rows.data()),
          final_path_, "events write");
  event_rows_ += rows.size();
}

void ResultsWriter::WriteRun(std::uint64_t index, const std::string& id,
                             const sim::RunResult& result) {
  AQUASIM_DEMAND(result.columns.size() == signals_.size());
  AQUASIM_DEMAND(result.samples <= max_samples_);
  AppendRunRow(index, id, result);
  AppendEvents(index, result);
  if (result.samples == 0) return;
  // Row `index` of every signal dataset, its first `samples` columns.
  const hsize_t start[2] = {index, 0};
  const hsize_t count[2] = {1, result.samples};
  const H5Handle memory_space(H5Screate_simple(2, count, nullptr), H5Sclose);
  for (std::size_t c = 0; c < signals_.size(); ++c) {
    const H5Handle file_space(H5Dget_space(signals_[c].get()), H5Sclose);
    H5Sselect_hyperslab(file_space.get(), H5S_SELECT_SET, start, nullptr, count, nullptr);
    CheckH5(H5Dwrite(signals_[c].get(), H5T_NATIVE_DOUBLE, memory_space.get(), file_space.get(),
                     H5P_DEFAULT, result.columns[c].data()),
            final_path_, "signal write");
  }
}

void ResultsWriter::Commit() {
  // Close everything so the file is complete on disk before it is renamed.
  signals_.clear();
  runs_.Reset();
  events_.Reset();
  wall_time_.Reset();
  if (H5Fclose(file_.Release()) < 0) {
    std::remove(temp_path_.c_str());
    throw IoError("cannot finish writing '" + temp_path_ + "'");
  }
  if (std::rename(temp_path_.c_str(), final_path_.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temp_path_.c_str());
    throw IoError("cannot move the results to '" + final_path_ + "': " + reason);
  }
  committed_ = true;
}

}  // namespace aquasim::io
