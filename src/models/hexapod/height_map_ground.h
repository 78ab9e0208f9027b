// A height map (`ground: {type: height_map}`; docs/model.md "Hexapod, the
// ground"): heights on a square grid (ground_params.h's HeightGrid, read
// by the loader from the file), bilinear between the four samples around
// a point, clamped to the grid's edge beyond it.
#pragma once

#include <memory>

#include "models/hexapod/ground.h"
#include "models/hexapod/ground_params.h"

namespace aquasim::hexapod {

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
