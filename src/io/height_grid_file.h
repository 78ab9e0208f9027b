// Reading a terrain's height grid (the hexapod's `ground: {type:
// height_map}`) from a file: CSV, one grid row per line of comma-separated
// heights [m] (blank lines and lines starting with # skipped; every row as
// long as the first), or HDF5, a 2-D dataset of heights (rows by columns).
// Failures are HeightGridError with the reason (the CSV line and field).
// Limits, as for experiment files: a regular file only (never a FIFO or a
// device), at most kMaxHeightMapBytes, and at most kMaxHeightMapCells
// heights (2^24: a 4 km square at 1 m, 128 MiB of doubles), checked before
// any allocation (an HDF5 file of 1 KB can declare 200000 x 200000).
// Not thread-safe for HDF5 files (the library is not): the loader reads
// grids once, on its own thread, and shares them.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "models/hexapod/ground_params.h"

namespace aquasim::io {

inline constexpr std::uintmax_t kMaxHeightMapBytes = std::uintmax_t{256} << 20;
inline constexpr std::uintmax_t kMaxHeightMapCells = std::uintmax_t{1} << 24;

class HeightGridError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

hexapod::HeightGrid ReadHeightGrid(const std::string& path, const std::string& dataset);

}  // namespace aquasim::io
