// The servo hexapod's joint actuator (see servo_actuator.h).
#include "models/hexapod/servo_actuator.h"

#include <algorithm>
#include <cmath>

#include "models/joint_actuator/brush_drop.h"

namespace aquasim::hexapod {

ServoActuator::ServoActuator(const ServoDriveParams& servo, int joint)
    : joint_(servo.Joint(joint)),
      pulses_per_rad_(joint_.TotalRatio() * servo.pulses_per_rev / (2.0 * units::kPi)),
      counter_limit_(servo.counter_limit),
      da_gain_(servo.da_full_scale / servo.counter_limit),
      da_limit_(servo.da_full_scale),
      // Volts per joint rad/s: motor RPM = n·θ̇·60/(2π).
      fv_gain_(servo.fv_volts_per_krpm / 1000.0 * joint_.TotalRatio() / units::kRadPerSecPerRpm),
      fv_limit_(servo.fv_limit),
      voltage_limit_(servo.voltage_limit),
      smoothing_(servo.friction_smoothing),
      torque_constant_(joint_.motor.torque_constant),
      back_emf_(joint_.motor.BackEmf()),
      conductance_(1.0 / joint_.motor.armature_resistance),
      coulomb_(joint_.motor.CoulombFriction()),
      viscous_(joint_.motor.ViscousFriction()) {
  brush_.brush_drop_max = joint_.motor.brush_drop_max;
  brush_.brush_drop_half_voltage = joint_.motor.brush_drop_half_voltage;
}

bool ServoActuator::Tick(ServoState& s, double ordered, double theta, double rate) const {
  s.raw_count = (ordered - theta) * pulses_per_rad_;
  const bool overflow = std::abs(s.raw_count) > counter_limit_;
  s.count = std::clamp(s.raw_count, -counter_limit_, counter_limit_);
  const double da = std::clamp(s.count * da_gain_, -da_limit_, da_limit_);
  const double fv = std::clamp(fv_gain_ * rate, -fv_limit_, fv_limit_);
  const double demand =
      joint_.error_gain * da - joint_.velocity_gain * fv + joint_.current_gain * s.saved_current;
  s.clipped = std::abs(demand) > voltage_limit_;
  s.source_voltage = std::clamp(demand, -voltage_limit_, voltage_limit_);
  s.applied_voltage = joint_actuator::AppliedVoltage(brush_, s.source_voltage);
  s.saved_current = Current(s, rate);
  return overflow;
}

Eigen::Vector3d ServoActuator::FollowLeg(const std::array<ServoActuator, 3>& types,
                                         const std::array<ServoState*, 3>& states,
                                         const Eigen::Vector3d& rates, const Eigen::Vector3d& lag) {
  std::array<const joint_actuator::MotorParams*, 3> motors{};
  std::array<double, 3> applied{};
  for (std::size_t j = 0; j < 3; ++j) {
    motors[j] = &types[j].brush_;
    applied[j] = types[j].FollowingArmatureVoltage(rates[static_cast<Eigen::Index>(j)]);
  }
  const std::array<double, 3> source = joint_actuator::SourceVoltagesFor(motors, applied);
  Eigen::Vector3d turned = rates;
  for (std::size_t j = 0; j < 3; ++j) {
    const auto k = static_cast<Eigen::Index>(j);
    const ServoActuator& type = types[j];
    if (std::abs(source[j]) > type.voltage_limit_) {
      // Beyond the clip: as fast as the motor can turn it unloaded.
      type.Saturate(*states[j], source[j], lag[k]);
      turned[k] = type.TopRate(source[j]);
    } else {
      type.FollowFrom(*states[j], rates[k], source[j]);
    }
  }
  return turned;
}

double ServoActuator::TopRate(double direction) const {
  const double b = joint_.bevel_ratio;
  const double applied =
      joint_actuator::AppliedVoltage(brush_, std::copysign(voltage_limit_, direction));
  // K_t·(V_a − K_b·ω)/R_a = Fv·ω + Fc·sat(ω/ω_ε), for ω_h: on the branch
  // beyond ω_ε, and below it where the Coulomb term is linear.
  const double drive = torque_constant_ * applied * conductance_;
  const double damping = torque_constant_ * back_emf_ * conductance_ + viscous_;
  double speed = (drive - std::copysign(coulomb_, direction)) / damping;
  if (!(std::abs(speed) >= smoothing_) || std::signbit(speed) != std::signbit(direction)) {
    speed = drive / (damping + coulomb_ / smoothing_);
  }
  return speed / b;
}

void ServoActuator::Saturate(ServoState& s, double direction, double lag) const {
  // The state of a joint following at its top rate, the count beyond by the lag.
  FollowFrom(s, TopRate(direction), std::copysign(voltage_limit_, direction));
  s.clipped = true;
  s.raw_count += lag * pulses_per_rad_;
  s.count = std::clamp(s.raw_count, -counter_limit_, counter_limit_);
}

double ServoActuator::FollowingArmatureVoltage(double rate) const {
  const double speed = joint_.bevel_ratio * rate;
  const double friction = viscous_ * speed + coulomb_ * std::clamp(speed / smoothing_, -1.0, 1.0);
  const double current = friction / torque_constant_;
  return current * joint_.motor.armature_resistance + back_emf_ * speed;
}

void ServoActuator::FollowFrom(ServoState& s, double rate, double source) const {
  s.clipped = std::abs(source) > voltage_limit_;
  s.source_voltage = std::clamp(source, -voltage_limit_, voltage_limit_);
  s.applied_voltage = joint_actuator::AppliedVoltage(brush_, s.source_voltage);
  s.saved_current = Current(s, rate);
  // The count whose D/A voltage, with the F/V and current terms, gives V_s.
  const double fv = std::clamp(fv_gain_ * rate, -fv_limit_, fv_limit_);
  const double da =
      joint_.error_gain > 0.0
          ? (s.source_voltage + joint_.velocity_gain * fv - joint_.current_gain * s.saved_current) /
                joint_.error_gain
          : 0.0;
  s.raw_count = da / da_gain_;
  s.count = std::clamp(s.raw_count, -counter_limit_, counter_limit_);
}

double ServoActuator::Current(const ServoState& s, double rate) const {
  return (s.applied_voltage - back_emf_ * joint_.bevel_ratio * rate) * conductance_;
}

double ServoActuator::JointTorque(const ServoState& s, double rate) const {
  const double speed = joint_.bevel_ratio * rate;  // harmonic output [rad/s]
  const double friction = viscous_ * speed + coulomb_ * std::clamp(speed / smoothing_, -1.0, 1.0);
  return joint_.bevel_ratio * (torque_constant_ * Current(s, rate) - friction);
}

double ServoActuator::TorqueRateSlope(double rate) const {
  const double b = joint_.bevel_ratio;
  const double speed = b * rate;
  const double coulomb = std::abs(speed) < smoothing_ ? coulomb_ / smoothing_ : 0.0;
  return -b * b * (torque_constant_ * back_emf_ * conductance_ + viscous_ + coulomb);
}

}  // namespace aquasim::hexapod
