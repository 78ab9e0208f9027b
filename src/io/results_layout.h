// The results-file layout (version 1), shared by writer and reader.
//
//   /                 attrs format="aquasim-results", layout_version=1,
//                     program_version, git_revision, command_line, created_utc,
//                     total_runs (of the sweep), shard ("K/N" in a shard's file)
//
// A file may hold a part of a sweep (a shard, a checkpoint batch): row k of
// every table and signal is then the file's k-th run, /runs/index its index
// in the sweep.
//   /experiment       attrs name, source_path
//   /experiment/source    the experiment file's text as given
//   /experiment/resolved  every key with its value (YAML)
//   /runs             table [run]: index, id, status, message, warnings
//                     (what an ok run did that its numbers should be read
//                     with, "; " between them; "" for none), samples,
//                     end_time [s], steps, rhs_evaluations
//   /time             [sample] sample times [s] (attr unit)
//   /signals/<name>   [run, sample] float64, attrs unit, description;
//                     NaN after a run's last sample (runs.samples)
//   /events           table [event]: run, time [s], kind, index, value
//   /timing/wall_time [run] wall-clock seconds per run (the only part of
//                     the datasets that differs between identical runs)
//   every object      attr content_checksum: FNV-1a 64 of its values, shape
//                     and attributes (content_checksum.h); files of layout 1
//                     from before it lack it and verify without it
#pragma once

namespace aquasim::io {

inline constexpr const char* kFormatName = "aquasim-results";
inline constexpr int kLayoutVersion = 1;

}  // namespace aquasim::io
