// The kinds of ground under the hexapod (`model.ground`; docs/model.md
// "Hexapod, the ground"), their parameters in SI: the thesis's flat plane;
// a slope rising at an angle in a direction from a line on; a step (or,
// with a width, a strip: a ditch when its height is negative, a ridge when
// positive); a height map from a file. Directions are world angles about
// z from x (0: +x). Heights are up (the surface's world z is −height).
// Each kind is one header of its own (flat_ground.h, slope_ground.h,
// step_ground.h, height_map_ground.h): its parameters, its class and the
// MakeGround that builds it from them; this file lists them.
#pragma once

#include <variant>

#include "models/hexapod/flat_ground.h"
#include "models/hexapod/height_map_ground.h"
#include "models/hexapod/slope_ground.h"
#include "models/hexapod/step_ground.h"

namespace aquasim::hexapod {

// The kinds, in the order the schema lists them: a new kind's header
// (its parameters with kType, kDoc and Visit, its Ground, its MakeGround)
// is included above and named here, and that is all the C++ needs.
using GroundModel =
    std::variant<FlatGroundParams, SlopeGroundParams, StepGroundParams, HeightMapGroundParams>;

}  // namespace aquasim::hexapod
