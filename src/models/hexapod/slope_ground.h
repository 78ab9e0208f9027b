// A slope (`ground: {type: slope}`; docs/model.md "Hexapod, the ground"):
// flat up to the line at `start` along the direction d, then rising at the
// angle a: height = tan(a)·max(0, (x, y)·(cos d, sin d) − start).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/units.h"
#include "models/hexapod/ground.h"
#include "models/hexapod/ground_params.h"

namespace aquasim::hexapod {

class SlopeGround final : public Ground {
 public:
  explicit SlopeGround(const SlopeGroundParams& p)
      : gradient_(std::tan(p.angle_deg * units::kRadPerDeg)),
        cos_(std::cos(p.direction_deg * units::kRadPerDeg)),
        sin_(std::sin(p.direction_deg * units::kRadPerDeg)),
        start_(p.start) {}
  double SurfaceZ(double x, double y) const override {
    return -gradient_ * std::max(0.0, x * cos_ + y * sin_ - start_);
  }

 private:
  double gradient_, cos_, sin_, start_;
};

inline std::unique_ptr<Ground> MakeGround(const SlopeGroundParams& p) {
  return std::make_unique<SlopeGround>(p);
}

}  // namespace aquasim::hexapod
