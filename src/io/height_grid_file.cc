// Reading a terrain's height grid (see height_grid_file.h).
#include "io/height_grid_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "common/bounded_file.h"
#include "io/hdf5_handle.h"

namespace aquasim::io {
namespace {

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() &&
         text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// One CSV line's heights; throws with the line and field on a bad number.
std::vector<double> ParseRow(const std::string& line, std::size_t line_number) {
  std::vector<double> row;
  std::stringstream fields(line);
  std::string field;
  while (std::getline(fields, field, ',')) {
    const char* begin = field.c_str();
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(begin, &end);
    while (end != nullptr && (*end == ' ' || *end == '\t' || *end == '\r')) ++end;
    if (end == begin || end == nullptr || *end != '\0' || errno == ERANGE ||
        !std::isfinite(value)) {
      throw HeightGridError("line " + std::to_string(line_number) + ", field " +
                            std::to_string(row.size() + 1) + ": '" + field +
                            "' is not a finite number of metres");
    }
    row.push_back(value);
  }
  return row;
}

// The reason a bounded read failed, worded for a height map.
[[noreturn]] void ThrowUnreadable(const BoundedFileError& e) {
  switch (e.reason()) {
    case BoundedFileError::Reason::kNotRegular:
      throw HeightGridError(std::string("is ") + e.what() +
                            ", not a regular file: height maps are read from regular files only");
    case BoundedFileError::Reason::kTooLarge:
      throw HeightGridError(std::string("is ") + e.what() + "; height map files are limited to " +
                            std::to_string(kMaxHeightMapBytes >> 20) + " MiB");
    case BoundedFileError::Reason::kUnreadable:
      break;
  }
  throw HeightGridError(std::string("cannot be read: ") + e.what());
}

void CheckCells(std::uintmax_t rows, std::uintmax_t columns) {
  // (The product checked by division: 2^32 + 1 rows by 2^32 columns wraps.)
  if (rows != 0 && columns > kMaxHeightMapCells / rows) {
    throw HeightGridError("holds a grid of " + std::to_string(rows) + " x " +
                          std::to_string(columns) + " heights; height maps are limited to " +
                          std::to_string(kMaxHeightMapCells) + " heights");
  }
}

hexapod::HeightGrid ReadCsv(const std::string& path) {
  std::istringstream in;
  try {
    in.str(ReadBoundedFile(path, kMaxHeightMapBytes));
  } catch (const BoundedFileError& e) {
    ThrowUnreadable(e);
  }
  hexapod::HeightGrid grid;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<double> row = ParseRow(line, line_number);
    if (grid.rows == 0) grid.columns = row.size();
    if (row.size() != grid.columns) {
      throw HeightGridError("line " + std::to_string(line_number) + " has " +
                            std::to_string(row.size()) + " heights, the first row " +
                            std::to_string(grid.columns));
    }
    CheckCells(grid.rows + 1, grid.columns);
    grid.heights.insert(grid.heights.end(), row.begin(), row.end());
    ++grid.rows;
  }
  if (grid.rows == 0) throw HeightGridError("holds no heights");
  return grid;
}

hexapod::HeightGrid ReadHdf5(const std::string& path, const std::string& name) {
  try {
    CheckBoundedFile(path, kMaxHeightMapBytes);
  } catch (const BoundedFileError& e) {
    ThrowUnreadable(e);
  }
  H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw HeightGridError("is not a readable HDF5 file");
  if (H5Lexists(file.get(), name.c_str(), H5P_DEFAULT) <= 0) {
    throw HeightGridError("has no dataset '" + name + "'");
  }
  H5Handle dataset(H5Dopen2(file.get(), name.c_str(), H5P_DEFAULT), H5Dclose);
  H5Handle space(H5Dget_space(dataset.get()), H5Sclose);
  if (!dataset.valid() || !space.valid() || H5Sget_simple_extent_ndims(space.get()) != 2) {
    throw HeightGridError("dataset '" + name + "' is not a 2-D grid");
  }
  hsize_t dims[2] = {0, 0};
  H5Sget_simple_extent_dims(space.get(), dims, nullptr);
  CheckCells(dims[0], dims[1]);
  hexapod::HeightGrid grid;
  grid.rows = dims[0];
  grid.columns = dims[1];
  grid.heights.resize(grid.rows * grid.columns);
  if (grid.heights.empty() || H5Dread(dataset.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL,
                                      SmallConversionBuffer().get(), grid.heights.data()) < 0) {
    throw HeightGridError("dataset '" + name + "' could not be read as numbers");
  }
  for (const double h : grid.heights) {
    if (!std::isfinite(h))
      throw HeightGridError("dataset '" + name + "' holds a non-finite height");
  }
  return grid;
}

}  // namespace

hexapod::HeightGrid ReadHeightGrid(const std::string& path, const std::string& dataset) {
  if (EndsWith(path, ".h5") || EndsWith(path, ".hdf5")) return ReadHdf5(path, dataset);
  return ReadCsv(path);
}

}  // namespace aquasim::io
