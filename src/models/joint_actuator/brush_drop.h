// Brush drop: the voltage lost across the motor brushes (eq 4.27, listing
// `applied-voltage` in motor.class.cl):
//   V_a = V_s − sgn(V_s)·V_bd,max·(1 − 0.5^(|V_s|/V_bd,half)),  V_a = 0 at V_s = 0,
// its slope, and its inverse (V_a is increasing: slope in [1 − V_bd,max·ln2/V_bd,half, 1]).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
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

// The source voltages V_s whose armature voltages are `applied` [V], for
// N motors at once: Newton from the large-voltage inverse V_a + sgn·V_bd,max
// (a few iterations), lane by lane exactly as for one motor, so the lanes'
// independent iterations overlap in the processor.
template <std::size_t N>
std::array<double, N> SourceVoltagesFor(const std::array<const MotorParams*, N>& motors,
                                        const std::array<double, N>& applied) {
  std::array<double, N> source{};
  std::array<bool, N> done{};
  for (std::size_t k = 0; k < N; ++k) {
    done[k] = applied[k] == 0.0;
    source[k] = done[k] ? 0.0 : applied[k] + std::copysign(motors[k]->brush_drop_max, applied[k]);
  }
  for (int i = 0; i < 50; ++i) {
    bool all_done = true;
    for (std::size_t k = 0; k < N; ++k) {
      if (done[k]) continue;
      const AppliedVoltageAndSlope va = AppliedVoltageWithSlope(*motors[k], source[k]);
      const double residual = va.value - applied[k];
      source[k] -= residual / va.slope;
      done[k] = std::abs(residual) < 1e-12;
      all_done = all_done && done[k];
    }
    if (all_done) break;
  }
  return source;
}

}  // namespace aquasim::joint_actuator
