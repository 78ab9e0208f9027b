// A height map (`ground: {type: height_map}`; docs/model.md "Hexapod, the
// ground"): heights on a square grid (HeightGrid below, read
// by the loader from the file), bilinear between the four samples around
// a point, clamped to the grid's edge beyond it.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "models/hexapod/ground.h"

namespace aquasim::hexapod {

// A grid of heights, row i at y = origin_y + i·spacing, column j at
// x = origin_x + j·spacing [m].
struct HeightGrid {
  std::size_t rows = 0, columns = 0;
  std::vector<double> heights;  // row-major [m], up
};

// A file that parameters name, which the loader finds and reads into them
// (config/model_files.h): the key naming it (under `model.`), the name as
// written (rewritten relative to the experiment file's folder), the path it
// was found at, and the grid read from it (the one kind of model file: a
// height grid, from `dataset` of an HDF5 file or from CSV). A parameter
// struct that names files has `std::vector<ModelFileField> Files()`.
struct ModelFileField {
  std::string key;
  std::string* file;
  std::string* resolved_file;
  const std::string* dataset;
  std::shared_ptr<const HeightGrid>* grid;
};

struct HeightMapGroundParams {
  static constexpr const char* kType = "height_map";
  static constexpr const char* kDoc =
      "heights on a square grid from a file (CSV: one row of the grid per line; HDF5: a 2-D "
      "dataset), bilinear between the samples, the edge's beyond the grid";
  std::string file;  // relative to the experiment file's folder, once read
  std::string dataset = "height";
  double spacing = 0.1;   // [m]
  double origin_x = 0.0;  // [m], world x of column 0
  double origin_y = 0.0;  // [m], world y of row 0
  // Not in the file: the file's path as found and its grid (the loader's).
  std::string resolved_file;
  std::shared_ptr<const HeightGrid> grid;

  // The file it names, for the loader to find and read (ModelFileField).
  std::vector<ModelFileField> Files() {
    return {{"ground.file", &file, &resolved_file, &dataset, &grid}};
  }

  template <class A>
  void Visit(A& a) {
    a.Text("file", file,
           {.doc = "the grid: .csv (rows of comma-separated heights, row i at y = origin_y + "
                   "i*spacing) or .h5/.hdf5 (dataset `dataset`, rows by columns); a regular file "
                   "of at most 256 MiB and 2^24 heights; relative to the file that sets it "
                   "(a --set: to the experiment file)",
            .required = true});
    a.Text("dataset", dataset, {.doc = "the HDF5 dataset holding the heights (HDF5 files only)"});
    a.Number("spacing", spacing,
             {.doc = "distance between grid samples",
              .unit = "m",
              .min = 0.0,
              .max = 1e3,
              .min_exclusive = true});
    a.Number("origin_x", origin_x,
             {.doc = "world x of the grid's first column", .unit = "m", .min = -1e4, .max = 1e4});
    a.Number("origin_y", origin_y,
             {.doc = "world y of the grid's first row", .unit = "m", .min = -1e4, .max = 1e4});
  }
};

class HeightMapGround final : public Ground {
 public:
  explicit HeightMapGround(const HeightMapGroundParams& p);
  double SurfaceZ(double x, double y) const override;

 private:
  std::shared_ptr<const HeightGrid> grid_;
  double spacing_, origin_x_, origin_y_;
};

inline std::unique_ptr<Ground> MakeGround(const HeightMapGroundParams& p) {
  return std::make_unique<HeightMapGround>(p);
}

}  // namespace aquasim::hexapod
