// The thesis's ground: the flat plane z = 0 (Chapter V.A; docs/model.md
// "Hexapod, the ground").
#pragma once

#include <memory>

#include "models/hexapod/ground.h"
#include "models/hexapod/ground_params.h"

namespace aquasim::hexapod {

class FlatGround final : public Ground {
 public:
  double SurfaceZ(double, double) const override { return 0.0; }
};

inline std::unique_ptr<Ground> MakeGround(const FlatGroundParams&) {
  return std::make_unique<FlatGround>();
}

}  // namespace aquasim::hexapod
