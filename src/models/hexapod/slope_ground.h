// A slope (`ground: {type: slope}`; docs/model.md "Hexapod, the ground"):
// flat up to the line at `start` along the direction d, then rising at the
// angle a: height = tan(a)·max(0, (x, y)·(cos d, sin d) − start).
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>

#include "common/units.h"
#include "models/hexapod/ground.h"

namespace aquasim::hexapod {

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
