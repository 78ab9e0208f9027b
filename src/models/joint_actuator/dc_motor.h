// DC motor electrics with negligible armature inductance (eqs 4.5-4.7):
//   I_a = (V_a − K_b·ω_m)/R_a,   τ_d = K_t·I_a.
#pragma once

#include "models/joint_actuator/joint_actuator_params.h"

namespace aquasim::joint_actuator {

// Armature current [A] for armature voltage [V] and motor speed [rad/s].
inline double ArmatureCurrent(const MotorParams& motor, double applied_voltage,
                              double motor_speed) {
  return (applied_voltage - motor.back_emf_constant * motor_speed) / motor.armature_resistance;
}

// The same with the armature conductance 1/R_a given (the hot loop's form:
// a multiplication instead of a division per evaluation).
inline double ArmatureCurrent(double conductance, const MotorParams& motor, double applied_voltage,
                              double motor_speed) {
  return (applied_voltage - motor.back_emf_constant * motor_speed) * conductance;
}

// Developed torque [N·m] for armature current [A].
inline double DevelopedTorque(const MotorParams& motor, double current) {
  return motor.torque_constant * current;
}

}  // namespace aquasim::joint_actuator
