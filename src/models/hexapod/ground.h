// The ground the feet stand on, a part behind this interface (docs/model.md
// "Hexapod, the ground"): it answers where the surface is under a point.
// World z points down, so the surface's z is minus its height. A foot
// whose world z is beyond it (z > SurfaceZ) is in the ground and touches
// down there; the body centre beyond it ends the run (only the feet touch
// the ground in this model). Implementations: one header each (its
// parameters, class and MakeGround), listed in ground_params.h.
#pragma once

#include <memory>
#include <string>

namespace aquasim::hexapod {

class Ground {
 public:
  virtual ~Ground() = default;
  // World z [m] of the surface under the world point (x, y).
  virtual double SurfaceZ(double x, double y) const = 0;
};

}  // namespace aquasim::hexapod
