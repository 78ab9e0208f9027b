// The load-time check of a gait against the joint drive (gait_check.cc): its
// planned feet reachable, the joints within their types' angle limits and,
// unless `motor_limits: lag`, turning no faster than their motors can
// (ServoActuator::TopRate), from the ramp's start over the ramp and two
// cycles after it, or to the run's end. InvalidParameter naming the key
// (under joints.gait) and the limit broken; a gait beyond the motors' top
// rates is told the fastest speed it can be walked at.
#pragma once

#include "models/hexapod/hexapod_params.h"

namespace aquasim::hexapod {

// `flat`: the parameters of a servo hexapod with a gait, on the flat
// ground; `run_time`: how long the run lasts [s].
void CheckGait(const HexapodParams& flat, double run_time);

}  // namespace aquasim::hexapod
