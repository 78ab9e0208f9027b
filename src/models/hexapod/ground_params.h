// The kinds of ground under the hexapod (`model.ground`; docs/model.md
// "Hexapod, the ground"), their parameters in SI: the thesis's flat plane;
// a slope rising at an angle in a direction from a line on; a step (or,
// with a width, a strip: a ditch when its height is negative, a ridge when
// positive); a height map from a file. Directions are world angles about
// z from x (0: +x). Heights are up (the surface's world z is −height).
// Each kind is a class of its own (flat_ground.h, slope_ground.h,
// step_ground.h, height_map_ground.h) built by its MakeGround.
#pragma once

#include <memory>
#include <string>
#include <variant>
#include <vector>

namespace aquasim::hexapod {

struct FlatGroundParams {
  static constexpr const char* kType = "flat";
  static constexpr const char* kDoc = "the plane z = 0 (the thesis's ground)";
  template <class A>
  void Visit(A&) {}
};

struct SlopeGroundParams {
  static constexpr const char* kType = "slope";
  static constexpr const char* kDoc =
      "flat up to a line, then a plane rising at angle_deg in direction_deg";
  double angle_deg = 5.0;
  double direction_deg = 0.0;
  double start = 0.0;  // [m] along the direction, where the slope begins

  template <class A>
  void Visit(A& a) {
    a.Number("angle_deg", angle_deg,
             {.doc = "angle of the slope (negative: it falls)",
              .unit = "deg",
              .min = -60.0,
              .max = 60.0});
    a.Number("direction_deg", direction_deg,
             {.doc = "world direction in which it rises (0: +x)",
              .unit = "deg",
              .min = -360.0,
              .max = 360.0});
    a.Number("start", start,
             {.doc = "distance from the origin, along the direction, of the line where the "
                     "slope begins (flat before it)",
              .unit = "m",
              .min = -1e4,
              .max = 1e4});
  }
};

struct StepGroundParams {
  static constexpr const char* kType = "step";
  static constexpr const char* kDoc =
      "a step of the given height at a distance along a direction; with a width, a strip "
      "(height < 0: a ditch, > 0: a ridge)";
  double height = 0.05;   // [m], up
  double distance = 0.5;  // [m] from the origin along the direction to the edge
  double direction_deg = 0.0;
  double width = 0.0;  // [m]; 0: the step goes on

  template <class A>
  void Visit(A& a) {
    a.Number("height", height,
             {.doc = "height of the ground beyond the edge (negative: a drop or a ditch)",
              .unit = "m",
              .min = -10.0,
              .max = 10.0});
    a.Number("distance", distance,
             {.doc = "distance from the origin to the edge, along the direction",
              .unit = "m",
              .min = -1e4,
              .max = 1e4});
    a.Number("direction_deg", direction_deg,
             {.doc = "world direction across the edge (0: +x)",
              .unit = "deg",
              .min = -360.0,
              .max = 360.0});
    a.Number("width", width,
             {.doc = "width of the strip beyond the edge (0: the step goes on)",
              .unit = "m",
              .min = 0.0,
              .max = 1e4});
  }
};

// A grid of heights, row i at y = origin_y + i·spacing, column j at
// x = origin_x + j·spacing [m].
struct HeightGrid {
  std::size_t rows = 0, columns = 0;
  std::vector<double> heights;  // row-major [m], up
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

using GroundModel =
    std::variant<FlatGroundParams, SlopeGroundParams, StepGroundParams, HeightMapGroundParams>;

}  // namespace aquasim::hexapod
