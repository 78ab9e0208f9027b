// Brush drop: the voltage lost across the motor brushes (eq 4.27, listing
// `applied-voltage` in motor.class.cl):
//   V_a = V_s − sgn(V_s)·V_bd,max·(1 − 0.5^(|V_s|/V_bd,half)),  V_a = 0 at V_s = 0,
// its slope, and its inverse (V_a is increasing: slope in [1 − V_bd,max·ln2/V_bd,half, 1]).
#pragma once

#include <cmath>
#include <numbers>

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

// V_a and its derivative dV_a/dV_s at V_s, from one exponential.
struct AppliedVoltageAndSlope {
  double value;  // V_a [V]
  double slope;  // dV_a/dV_s [1]
};
inline AppliedVoltageAndSlope AppliedVoltageWithSlope(const MotorParams& motor,
                                                      double source_voltage) {
  const double magnitude = std::abs(source_voltage);
  const double decay = std::exp2(-magnitude / motor.brush_drop_half_voltage);
  const double value =
      source_voltage == 0.0
          ? 0.0
          : std::copysign(magnitude - motor.brush_drop_max * (1.0 - decay), source_voltage);
  return {value,
          1.0 - motor.brush_drop_max * std::numbers::ln2 / motor.brush_drop_half_voltage * decay};
}

// The source voltage V_s whose armature voltage is `applied` [V]: Newton
// from the large-voltage inverse V_a + sgn·V_bd,max (a few iterations).
inline double SourceVoltageFor(const MotorParams& motor, double applied) {
  if (applied == 0.0) return 0.0;
  double source = applied + std::copysign(motor.brush_drop_max, applied);
  for (int i = 0; i < 50; ++i) {
    const AppliedVoltageAndSlope va = AppliedVoltageWithSlope(motor, source);
    const double residual = va.value - applied;
    source -= residual / va.slope;
    if (std::abs(residual) < 1e-12) break;
  }
  return source;
}

}  // namespace aquasim::joint_actuator
