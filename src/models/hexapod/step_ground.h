// A step, a ditch or a ridge (`ground: {type: step}`; docs/model.md
// "Hexapod, the ground"): with u = (x, y)·(cos d, sin d) the distance
// across the edge, the ground is at `height` for distance ≤ u (< distance
// + width when a width is given) and at 0 elsewhere.
#pragma once

#include <cmath>
#include <memory>

#include "common/units.h"
#include "models/hexapod/ground.h"

namespace aquasim::hexapod {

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
