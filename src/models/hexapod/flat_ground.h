// The thesis's ground: the flat plane z = 0 (Chapter V.A; docs/model.md
// "Hexapod, the ground").
#pragma once

#include <memory>

#include "models/hexapod/ground.h"

namespace aquasim::hexapod {

struct FlatGroundParams {
  static constexpr const char* kType = "flat";
  static constexpr const char* kDoc = "the plane z = 0 (the thesis's ground)";
  template <class A>
  void Visit(A&) {}
};

class FlatGround final : public Ground {
 public:
  double SurfaceZ(double, double) const override { return 0.0; }
};

inline std::unique_ptr<Ground> MakeGround(const FlatGroundParams&) {
  return std::make_unique<FlatGround>();
}

}  // namespace aquasim::hexapod
