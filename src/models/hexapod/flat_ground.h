// The thesis's ground: the flat plane z = 0 (Chapter V.A; docs/model.md
// "Hexapod, the ground").
#pragma once

#include "models/hexapod/ground.h"

namespace aquasim::hexapod {

class FlatGround final : public Ground {
 public:
  double SurfaceZ(double, double) const override { return 0.0; }
};

}  // namespace aquasim::hexapod
