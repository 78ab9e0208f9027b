// A step, a ditch or a ridge (`ground: {type: step}`; docs/model.md
// "Hexapod, the ground"): with u = (x, y)·(cos d, sin d) the distance
// across the edge, the ground is at `height` for distance ≤ u (< distance
// + width when a width is given) and at 0 elsewhere.
#pragma once

#include <cmath>
#include <memory>

#include "common/units.h"
#include "models/hexapod/ground.h"
#include "models/hexapod/ground_params.h"

namespace aquasim::hexapod {

class StepGround final : public Ground {
 public:
  explicit StepGround(const StepGroundParams& p)
      : params_(p),
        cos_(std::cos(p.direction_deg * units::kRadPerDeg)),
        sin_(std::sin(p.direction_deg * units::kRadPerDeg)) {}
  double SurfaceZ(double x, double y) const override {
    const double u = x * cos_ + y * sin_ - params_.distance;
    const bool on = u >= 0.0 && (params_.width <= 0.0 || u < params_.width);
    return on ? -params_.height : 0.0;
  }

 private:
  StepGroundParams params_;
  double cos_, sin_;
};

inline std::unique_ptr<Ground> MakeGround(const StepGroundParams& p) {
  return std::make_unique<StepGround>(p);
}

}  // namespace aquasim::hexapod
