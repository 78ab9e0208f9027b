// The grounds beyond the plane (docs/model.md "Ground"): slope and step
// against their closed forms, the height map's bilinear interpolation exact
// on a plane and clamped at its edge, height grids read from CSV and HDF5
// (and refused with the reason), and the loader finding a height map next
// to the experiment file, its contents in the run id.
#include <gtest/gtest.h>
#include <hdf5.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "common/errors.h"
#include "common/units.h"
#include "config/experiment_loader.h"
#include "io/height_grid_file.h"
#include "models/hexapod/height_map_ground.h"
#include "models/hexapod/slope_ground.h"
#include "models/hexapod/step_ground.h"

namespace aquasim::hexapod {
namespace {

TEST(Ground, ASlopeRisesFromItsStartLine) {
  SlopeGroundParams p;
  p.angle_deg = 10.0;
  p.direction_deg = 90.0;  // rising towards +y
  p.start = 1.0;
  const SlopeGround slope(p);
  const double gradient = std::tan(10.0 * units::kRadPerDeg);
  EXPECT_EQ(slope.SurfaceZ(5.0, 0.5), 0.0);                        // before the line
  EXPECT_NEAR(slope.SurfaceZ(-3.0, 3.0), -gradient * 2.0, 1e-15);  // 2 m up it; z down
  EXPECT_NEAR(slope.SurfaceZ(0.0, 1.0), 0.0, 1e-15);               // on the line
}

TEST(Ground, AStepAndADitch) {
  const StepGround step(StepGroundParams{0.1, 1.0, 0.0, 0.0});
  EXPECT_EQ(step.SurfaceZ(0.99, 7.0), 0.0);
  EXPECT_EQ(step.SurfaceZ(1.0, -7.0), -0.1);
  EXPECT_EQ(step.SurfaceZ(100.0, 0.0), -0.1);
  // A ditch 0.2 m deep and 0.5 m wide across the diagonal direction.
  const StepGround ditch(StepGroundParams{-0.2, 1.0, 45.0, 0.5});
  const double c = std::sqrt(0.5);
  EXPECT_EQ(ditch.SurfaceZ(0.9 * c, 0.9 * c), 0.0);
  EXPECT_DOUBLE_EQ(ditch.SurfaceZ(1.2 * c, 1.2 * c), 0.2);
  EXPECT_EQ(ditch.SurfaceZ(1.6 * c, 1.6 * c), 0.0);
}

HeightMapGroundParams PlaneMap(double a, double b, double c) {
  auto grid = std::make_shared<HeightGrid>();
  grid->rows = 4;
  grid->columns = 5;
  HeightMapGroundParams p;
  p.spacing = 0.25;
  p.origin_x = -0.5;
  p.origin_y = 1.0;
  for (std::size_t i = 0; i < grid->rows; ++i) {
    for (std::size_t j = 0; j < grid->columns; ++j) {
      const double x = p.origin_x + p.spacing * j, y = p.origin_y + p.spacing * i;
      grid->heights.push_back(a * x + b * y + c);
    }
  }
  p.grid = grid;
  return p;
}

TEST(Ground, AHeightMapIsBilinearBetweenSamplesAndClampedBeyond) {
  const HeightMapGround map(PlaneMap(0.3, -0.2, 0.05));
  // A plane is reproduced exactly by bilinear interpolation, anywhere in
  // the grid (x in [-0.5, 0.5], y in [1, 1.75]).
  for (const double x : {-0.5, -0.37, 0.0, 0.123, 0.5}) {
    for (const double y : {1.0, 1.1, 1.49, 1.75}) {
      EXPECT_NEAR(map.SurfaceZ(x, y), -(0.3 * x - 0.2 * y + 0.05), 1e-15) << x << " " << y;
    }
  }
  // Beyond the grid: the nearest edge's height.
  EXPECT_NEAR(map.SurfaceZ(3.0, 1.25), -(0.3 * 0.5 - 0.2 * 1.25 + 0.05), 1e-15);
  EXPECT_NEAR(map.SurfaceZ(-9.0, -9.0), -(0.3 * -0.5 - 0.2 * 1.0 + 0.05), 1e-15);
}

class GridFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("aquasim_ground_test_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  std::filesystem::path dir_;
};

std::string ReadError(const std::string& path) {
  try {
    io::ReadHeightGrid(path, "height");
  } catch (const io::HeightGridError& e) {
    return e.what();
  }
  return "";
}

TEST_F(GridFiles, CsvGridsAreReadAndBadOnesRefusedWithTheLine) {
  const HeightGrid grid =
      io::ReadHeightGrid(Write("ok.csv", "# a comment\n0, 0.1, 0.2\n\n0.3,0.4,0.5\r\n"), "");
  EXPECT_EQ(grid.rows, 2u);
  EXPECT_EQ(grid.columns, 3u);
  EXPECT_EQ(grid.heights[4], 0.4);
  EXPECT_NE(ReadError(Write("bad.csv", "0,1\n0,x\n")).find("line 2, field 2: 'x'"),
            std::string::npos);
  EXPECT_NE(ReadError(Write("ragged.csv", "0,1,2\n0,1\n")).find("line 2 has 2 heights"),
            std::string::npos);
  EXPECT_NE(ReadError(Write("empty.csv", "# nothing\n")).find("holds no heights"),
            std::string::npos);
  EXPECT_NE(ReadError(Write("inf.csv", "0,1e999\n")).find("not a finite number"),
            std::string::npos);
  EXPECT_NE(ReadError((dir_ / "missing.csv").string()).find("cannot be read"), std::string::npos);
}

TEST_F(GridFiles, Hdf5GridsAreReadFromTheirDataset) {
  const std::string path = (dir_ / "grid.h5").string();
  {
    const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    const hsize_t dims[2] = {2, 3};
    const hid_t space = H5Screate_simple(2, dims, nullptr);
    const hid_t set = H5Dcreate2(file, "terrain", H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                                 H5P_DEFAULT, H5P_DEFAULT);
    const double heights[6] = {0.0, 0.01, 0.02, 0.03, 0.04, 0.05};
    ASSERT_GE(H5Dwrite(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, heights), 0);
    const hsize_t line = 3;
    const hid_t line_space = H5Screate_simple(1, &line, nullptr);
    const hid_t flat = H5Dcreate2(file, "flat", H5T_NATIVE_DOUBLE, line_space, H5P_DEFAULT,
                                  H5P_DEFAULT, H5P_DEFAULT);
    ASSERT_GE(H5Dwrite(flat, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, heights), 0);
    H5Dclose(flat);
    H5Sclose(line_space);
    H5Dclose(set);
    H5Sclose(space);
    H5Fclose(file);
  }
  const HeightGrid grid = io::ReadHeightGrid(path, "terrain");
  EXPECT_EQ(grid.rows, 2u);
  EXPECT_EQ(grid.columns, 3u);
  EXPECT_EQ(grid.heights[5], 0.05);
  std::string why;
  try {
    io::ReadHeightGrid(path, "height");
  } catch (const io::HeightGridError& e) {
    why = e.what();
  }
  EXPECT_NE(why.find("no dataset 'height'"), std::string::npos) << why;
  why.clear();
  try {
    io::ReadHeightGrid(path, "flat");
  } catch (const io::HeightGridError& e) {
    why = e.what();
  }
  EXPECT_NE(why.find("not a 2-D grid"), std::string::npos) << why;
}

TEST_F(GridFiles, TheLoaderFindsTheMapNextToTheExperimentAndItsContentsAreInTheRunId) {
  const std::string experiment =
      "name: map\nmodel:\n  type: hexapod\n  ground: {type: height_map, file: terrain.csv, "
      "spacing: 0.5}\nstop: {time: 0.1}\n";
  const std::string path = Write("map.yaml", experiment);
  Write("terrain.csv", "0,0\n0,0\n");
  const config::LoadedRun first = config::Experiment::Load(path).LoadRun(0);
  Write("terrain.csv", "0,0\n0,0.01\n");
  const config::LoadedRun changed = config::Experiment::Load(path).LoadRun(0);
  EXPECT_EQ(first.resolved_text, changed.resolved_text);  // the file says the same
  EXPECT_NE(first.id, changed.id);                        // the runs are not
  const auto& map =
      std::get<HeightMapGroundParams>(*std::get<config::HexapodModel>(changed.config.model).ground);
  ASSERT_TRUE(map.grid);
  EXPECT_EQ(map.grid->heights[3], 0.01);
  EXPECT_EQ(map.resolved_file, (dir_ / "terrain.csv").lexically_normal().string());
  std::filesystem::remove(dir_ / "terrain.csv");
  try {
    config::LoadExperiment(path);
    ADD_FAILURE() << "a missing height map loaded";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("map.yaml:4:"), std::string::npos) << what;
    EXPECT_NE(what.find("model.ground.file"), std::string::npos) << what;
    EXPECT_NE(what.find("cannot be read"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace aquasim::hexapod
