// The motor driver as an analog amplifier (docs/model.md, "Continuous
// controller"):
// the current-feedback loop of eq 3.4 closed instantaneously,
//   V_s = clip(u + G_i·I_a(V_s), ±V_max),  u = G_e·count − G_v·k_fv·ω_m,
//   I_a(V_s) = (V_a(V_s) − K_b·ω_m)/R_a,  V_a from the brush drop (eq 4.27),
// solved exactly at every evaluation instead of feeding back the current of
// the previous update (the sampled form, motor_driver.h).
//
// h(V) = u + G_i·I_a(V) has slope G_i·V_a'(V)/R_a ∈ (0, G_i/R_a], so with
// G_i < R_a the equation V = h(V) has exactly one root V*, found by Newton's
// method on V − h(V) (slope ≥ 1 − G_i/R_a > 0); and because the clip is
// monotone, V_s = clip(V*) solves the clipped equation (if V* > V_max then
// h(V_max) > V_max, so clip(h(V_max)) = V_max). Newton may start from a
// previous solution (a warm start): the evaluations along a trajectory are
// close to each other, and that halves the iterations (Figure 6.5b: 1.9
// instead of 3.6 per solve, 10 % of a CVODE run); the root is the same to
// rounding from any start.
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include "models/joint_actuator/brush_drop.h"
#include "models/joint_actuator/joint_actuator_params.h"

namespace aquasim::joint_actuator {

struct AnalogDrive {
  double demand;           // driver sum before the clip, u + G_i·I_a(V_s) [V]
  double source_voltage;   // V_s [V]
  double applied_voltage;  // V_a [V]
  double current;          // I_a [A]
};

// Positive while the driver is inside its clip, negative while clipped,
// zero where it enters or leaves it: the smaller residual of V − h(V) at
// ±V_max, signed (V_a(±V_max) = ±clip_applied).
inline double ClipMargin(const DriverParams& driver, const MotorParams& motor, double conductance,
                         double clip_applied, double u, double motor_speed) {
  const double back_emf = motor.back_emf_constant * motor_speed;
  const double loop_gain = driver.current_gain * conductance;
  const double limit = driver.voltage_limit;
  return std::min(limit - u - loop_gain * (clip_applied - back_emf),
                  limit + u + loop_gain * (-clip_applied - back_emf));
}

// The driver's output for the loop input u [V] at motor speed ω_m [rad/s];
// `conductance` is 1/R_a, `clip_applied` = V_a(V_max). Requires G_i < R_a
// (checked by the parameters). `warm_start`, if given: in, a source voltage
// to start Newton from (used if inside the clip); out, this solution's V_s
// when Newton ran.
inline AnalogDrive SolveAnalogDriver(const DriverParams& driver, const MotorParams& motor,
                                     double conductance, double clip_applied, double u,
                                     double motor_speed, double* warm_start = nullptr) {
  const double back_emf = motor.back_emf_constant * motor_speed;
  const double loop_gain = driver.current_gain * conductance;  // G_i/R_a < 1
  const double limit = driver.voltage_limit;
  const auto result = [&](double source, double applied) {
    const double current = (applied - back_emf) * conductance;
    return AnalogDrive{u + driver.current_gain * current, source, applied, current};
  };
  // V − h(V) is increasing: the root lies beyond the clip iff the residual
  // at the clip has the other sign (V_a(±V_max) = ±clip_applied, no
  // exponential needed).
  if (limit - u - loop_gain * (clip_applied - back_emf) <= 0.0) return result(limit, clip_applied);
  if (-limit - u - loop_gain * (-clip_applied - back_emf) >= 0.0) {
    return result(-limit, -clip_applied);
  }
  if (loop_gain == 0.0) return result(u, AppliedVoltage(motor, u));
  // Newton on V − u − (G_i/R_a)(V_a(V) − K_b ω) (quadratic convergence; the
  // map is smooth except at V = 0, where its slope is continuous), started
  // from the root of the map with the brush drop at its maximum (exact for
  // |V| ≫ V_bd,half), or without it near zero.
  const double linear = (u - loop_gain * back_emf) / (1.0 - loop_gain);
  double v = linear;
  if (std::abs(linear) > 2.0 * motor.brush_drop_half_voltage) {
    v = (u - loop_gain * (std::copysign(motor.brush_drop_max, linear) + back_emf)) /
        (1.0 - loop_gain);
  }
  if (warm_start != nullptr && std::abs(*warm_start) < limit) v = *warm_start;
  v = std::clamp(v, -limit, limit);
  AppliedVoltageAndSlope va = AppliedVoltageWithSlope(motor, v);
  for (int iteration = 0; iteration < 60; ++iteration) {
    const double residual = v - u - loop_gain * (va.value - back_emf);
    const double step = residual / (1.0 - loop_gain * va.slope);
    v -= step;
    if (std::abs(step) <= 1e-8 * std::max(1.0, std::abs(v))) {
      // Converged: the next Newton error is O(step²) below 1e-16
      // relative; V_a follows to first order, V_a(v − step) ≈ V_a(v) − V_a'·step.
      va.value -= va.slope * step;
      break;
    }
    va = AppliedVoltageWithSlope(motor, v);
  }
  if (warm_start != nullptr) *warm_start = v;
  return result(v, va.value);
}

}  // namespace aquasim::joint_actuator
