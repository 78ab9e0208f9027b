// Motor driver (eq 3.4 with the listing's signs, `drive` in
// amplifier-clipper.class.cl): the three feedbacks summed and clipped,
//   V_s = clip(G_e·count − G_v·k_fv·ω_m + G_i·I_a, ±V_max).
// ω_m is the motor speed [rad/s], k_fv·ω_m the F/V converter's voltage.
#pragma once

#include <algorithm>

#include "models/joint_actuator/joint_actuator_params.h"

namespace aquasim::joint_actuator {

struct DriverOutput {
  double demand;          // unclipped sum [V]
  double source_voltage;  // clipped V_s [V]
};

inline DriverOutput DriveVoltage(const DriverParams& d, double count, double motor_speed,
                                 double current) {
  const double demand =
      d.error_gain * count - d.velocity_gain * d.fv_gain * motor_speed + d.current_gain * current;
  return {demand, std::clamp(demand, -d.voltage_limit, d.voltage_limit)};
}

}  // namespace aquasim::joint_actuator
