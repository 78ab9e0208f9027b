// The joint actuator's shared parts (see joint_actuator_base.h).
#include "models/joint_actuator/joint_actuator_base.h"

#include <algorithm>
#include <cmath>

#include "models/joint_actuator/dc_motor.h"
#include "models/joint_actuator/joint_actuator_metrics.h"

namespace aquasim::joint_actuator {

const std::vector<sim::Channel>& JointActuatorBase::OutputChannels() {
  static const std::vector<sim::Channel> channels{
      {"motor_position", "rad", "motor shaft angle theta_m"},
      {"motor_speed", "rad/s", "motor shaft speed omega_m"},
      {"joint_position", "rad", "joint (load) shaft angle theta_L = theta_m/n"},
      {"joint_speed", "rad/s", "joint (load) shaft speed omega_L = omega_m/n"},
      {"ordered_position", "rad", "sum of the orders entered into the pulse counter"},
      {"position_error", "rad", "pulse counter count = ordered - joint position"},
      {"source_voltage", "V", "driver output V_s (held over the control period)"},
      {"driver_demand", "V", "driver sum before the clip"},
      {"applied_voltage", "V", "armature voltage V_a after the brush drop"},
      {"armature_current", "A", "armature current I_a"},
      {"developed_torque", "N*m", "motor developed torque K_t*I_a"},
  };
  return channels;
}

JointActuatorBase::JointActuatorBase(const JointActuatorParams& params, const JointCommand& command)
    : params_(params),
      plan_(PlanOf(command)),
      reflected_(ReflectToMotor(params.motor, params.gear, params.load)),
      friction_{reflected_.coulomb_friction, reflected_.viscous_friction},
      inverse_ratio_(1.0 / params.gear.ratio),
      inverse_inertia_(1.0 / reflected_.inertia),
      conductance_(1.0 / params.motor.armature_resistance),
      largest_source_voltage_(params.driver.voltage_limit) {
  if (open_loop()) {
    largest_source_voltage_ = std::max(largest_source_voltage_, std::abs(plan_.open_loop_voltage));
  }
}

Eigen::VectorXd JointActuatorBase::InitialState() const { return Eigen::VectorXd::Zero(2); }

std::vector<std::string> JointActuatorBase::StateNames() const {
  return {"motor_position", "motor_speed"};
}

std::vector<integrators::StateQuantity> JointActuatorBase::StateQuantities() const {
  return {integrators::StateQuantity::kAngle, integrators::StateQuantity::kAngularSpeed};
}

double JointActuatorBase::Energy(const Eigen::VectorXd& x) const {
  return 0.5 * reflected_.inertia * x[kMotorSpeed] * x[kMotorSpeed];
}

std::optional<double> JointActuatorBase::EnergyBound(const Eigen::VectorXd&) const {
  const double no_load_speed = largest_source_voltage_ / params_.motor.back_emf_constant;
  return 0.5 * reflected_.inertia * (10.0 * no_load_speed) * (10.0 * no_load_speed);
}

std::unique_ptr<sim::MetricsObserver> JointActuatorBase::MakeMetricsObserver(
    const sim::MetricsSettings& settings) const {
  return std::make_unique<JointActuatorMetrics>(plan_.moves, open_loop(),
                                                params_.driver.voltage_limit,
                                                settings.settling_band, params_.control_period);
}

void JointActuatorBase::WriteOutputs(const Eigen::VectorXd& x, double ordered,
                                     double source_voltage, double demand, double applied_voltage,
                                     double current, double* y) const {
  const double theta = x[kMotorPosition];
  const double omega = x[kMotorSpeed];
  y[0] = theta;
  y[1] = omega;
  y[2] = theta * inverse_ratio_;
  y[3] = omega * inverse_ratio_;
  y[4] = open_loop() ? 0.0 : ordered;
  y[5] = open_loop() ? 0.0 : ordered - theta * inverse_ratio_;
  y[6] = source_voltage;
  y[7] = demand;
  y[8] = applied_voltage;
  y[9] = current;
  y[10] = DevelopedTorque(params_.motor, current);
}

}  // namespace aquasim::joint_actuator
