// A height map (see height_map_ground.h).
#include "models/hexapod/height_map_ground.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace aquasim::hexapod {

HeightMapGround::HeightMapGround(const HeightMapGroundParams& p)
    : grid_(p.grid), spacing_(p.spacing), origin_x_(p.origin_x), origin_y_(p.origin_y) {
  if (!grid_ || grid_->rows < 1 || grid_->columns < 1) {
    throw std::invalid_argument("height map '" + p.file + "' has not been read");
  }
}

double HeightMapGround::SurfaceZ(double x, double y) const {
  const HeightGrid& g = *grid_;
  // Grid coordinates, clamped to the grid.
  const double u = std::clamp((x - origin_x_) / spacing_, 0.0, static_cast<double>(g.columns - 1));
  const double v = std::clamp((y - origin_y_) / spacing_, 0.0, static_cast<double>(g.rows - 1));
  const std::size_t j = std::min(static_cast<std::size_t>(u), g.columns > 1 ? g.columns - 2 : 0);
  const std::size_t i = std::min(static_cast<std::size_t>(v), g.rows > 1 ? g.rows - 2 : 0);
  const double fu = g.columns > 1 ? u - static_cast<double>(j) : 0.0;
  const double fv = g.rows > 1 ? v - static_cast<double>(i) : 0.0;
  const auto at = [&](std::size_t r, std::size_t c) {
    return g.heights[std::min(r, g.rows - 1) * g.columns + std::min(c, g.columns - 1)];
  };
  const double height = (1 - fv) * ((1 - fu) * at(i, j) + fu * at(i, j + 1)) +
                        fv * ((1 - fu) * at(i + 1, j) + fu * at(i + 1, j + 1));
  return -height;
}

}  // namespace aquasim::hexapod
