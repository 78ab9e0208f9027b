// Reading a terrain's height grid (the hexapod's `ground: {type:
// height_map}`) from a file: CSV, one grid row per line of comma-separated
// heights [m] (blank lines and lines starting with # skipped; every row as
// long as the first), or HDF5, a 2-D dataset of heights (rows by columns).
// Failures are HeightGridError with the reason (the CSV line and field).
// Not thread-safe for HDF5 files (the library is not): the loader reads
// grids once, on its own thread, and shares them.
#pragma once

#include <stdexcept>
#include <string>

#include "models/hexapod/ground_params.h"

namespace aquasim::io {

class HeightGridError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

hexapod::HeightGrid ReadHeightGrid(const std::string& path, const std::string& dataset);

}  // namespace aquasim::io
