// Brush drop: the voltage lost across the motor brushes (eq 4.27, listing
// `applied-voltage` in motor.class.cl):
//   V_a = V_s − sgn(V_s)·V_bd,max·(1 − 0.5^(|V_s|/V_bd,half)),  V_a = 0 at V_s = 0.
#pragma once

#include <cmath>

#include "models/joint_actuator/joint_actuator_params.h"

namespace aquasim::joint_actuator {

// Voltage across the armature [V] for source voltage `source_voltage` [V].
inline double AppliedVoltage(const MotorParams& motor, double source_voltage) {
  if (source_voltage == 0.0) return 0.0;
  const double magnitude = std::abs(source_voltage);
  const double drop =
      motor.brush_drop_max * (1.0 - std::exp2(-magnitude / motor.brush_drop_half_voltage));
  return std::copysign(magnitude - drop, source_voltage);
}

}  // namespace aquasim::joint_actuator
