// Joint actuator hybrid model (see joint_actuator.h).
#include "models/joint_actuator/joint_actuator.h"

#include <algorithm>
#include <cmath>

#include "models/joint_actuator/brush_drop.h"
#include "models/joint_actuator/dc_motor.h"
#include "models/joint_actuator/joint_actuator_metrics.h"
#include "models/joint_actuator/motor_driver.h"

namespace aquasim::joint_actuator {

const std::vector<sim::Channel>& JointActuator::OutputChannels() {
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

JointActuator::JointActuator(const JointActuatorParams& params, const JointCommand& command)
    : params_(params),
      reflected_(ReflectToMotor(params.motor, params.gear, params.load)),
      friction_{reflected_.coulomb_friction, reflected_.viscous_friction},
      sequencer_(command, params.control_period),
      inverse_ratio_(1.0 / params.gear.ratio),
      inverse_inertia_(1.0 / reflected_.inertia),
      conductance_(1.0 / params.motor.armature_resistance),
      largest_source_voltage_(params.driver.voltage_limit) {
  if (const auto* open_loop = std::get_if<OpenLoopCommand>(&command)) {
    largest_source_voltage_ =
        std::max(largest_source_voltage_, std::abs(open_loop->source_voltage));
  }
}

double JointActuator::Energy(const Eigen::VectorXd& x) const {
  return 0.5 * reflected_.inertia * x[kMotorSpeed] * x[kMotorSpeed];
}

std::optional<double> JointActuator::EnergyBound(const Eigen::VectorXd&) const {
  const double no_load_speed = largest_source_voltage_ / params_.motor.back_emf_constant;
  return 0.5 * reflected_.inertia * (10.0 * no_load_speed) * (10.0 * no_load_speed);
}

Eigen::VectorXd JointActuator::InitialState() const { return Eigen::VectorXd::Zero(2); }

std::vector<std::string> JointActuator::StateNames() const {
  return {"motor_position", "motor_speed"};
}

double JointActuator::Current(double motor_speed) const {
  return ArmatureCurrent(conductance_, params_.motor, applied_voltage_, motor_speed);
}

double JointActuator::DrivingTorque(double motor_speed) const {
  return DevelopedTorque(params_.motor, Current(motor_speed));
}

void JointActuator::Derivatives(double, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const {
  const double speed = x[kMotorSpeed];
  const double torque = DrivingTorque(speed);
  const double loss = FrictionLossInMode(friction_, speed, torque, direction_);
  xdot[kMotorPosition] = speed;
  xdot[kMotorSpeed] = (torque - loss) * inverse_inertia_;
}

int JointActuator::DirectionAt(double speed) const {
  if (speed > 0.0) return 1;
  if (speed < 0.0) return -1;
  // At rest: it breaks away only if the torque overcomes Coulomb friction.
  const double torque = DrivingTorque(0.0);
  if (std::abs(torque) <= friction_.coulomb) return 0;
  return torque > 0.0 ? 1 : -1;
}

void JointActuator::AfterFixedStep(const Eigen::VectorXd& before, Eigen::VectorXd& after) {
  after[kMotorSpeed] = StickRule(friction_, before[kMotorSpeed], after[kMotorSpeed],
                                 DrivingTorque(before[kMotorSpeed]));
  direction_ = DirectionAt(after[kMotorSpeed]);
}

void JointActuator::Hold(double source_voltage, double demand) {
  driver_demand_ = demand;
  // V_a depends on V_s only, and V_s is held until the next tick (and is
  // often the same at the clip).
  if (source_voltage != source_voltage_ || !applied_voltage_valid_) {
    source_voltage_ = source_voltage;
    applied_voltage_ = AppliedVoltage(params_.motor, source_voltage);
    applied_voltage_valid_ = true;
  }
}

void JointActuator::Guards(double, const Eigen::VectorXd& x, double* g) const {
  // Moving: the speed's sign change; at rest there is nothing to cross (a
  // break-away can only follow a new V_s, at a tick).
  g[0] = direction_ != 0 ? x[kMotorSpeed] : 1.0;
}

bool JointActuator::OnGuard(int, double, Eigen::VectorXd& x) {
  // The shaft reached ω = 0: at rest from now on (the mode's Coulomb term
  // would push it back), moving again only if the torque overcomes friction
  // (a reversal).
  x[kMotorSpeed] = 0.0;
  direction_ = DirectionAt(0.0);
  return true;
}

sim::TickReport JointActuator::ControlTick(double t, const Eigen::VectorXd& x,
                                           std::vector<sim::Event>& events) {
  const ShaftState shaft{x[kMotorPosition] * inverse_ratio_, x[kMotorSpeed] * inverse_ratio_,
                         x[kMotorSpeed]};
  const sim::TickReport report = sequencer_.Tick(t, shaft, counter_, events);
  if (sequencer_.open_loop()) {
    Hold(sequencer_.open_loop_voltage(), sequencer_.open_loop_voltage());
    direction_ = DirectionAt(x[kMotorSpeed]);
    return report;
  }
  const DriverOutput drive = DriveVoltage(params_.driver, counter_.Count(shaft.joint_position),
                                          shaft.motor_speed, Current(shaft.motor_speed));
  Hold(drive.source_voltage, drive.demand);
  direction_ = DirectionAt(shaft.motor_speed);
  return report;
}

std::unique_ptr<sim::MetricsObserver> JointActuator::MakeMetricsObserver(
    const sim::MetricsSettings& settings) const {
  return std::make_unique<JointActuatorMetrics>(sequencer_.moves(), sequencer_.open_loop(),
                                                params_.driver.voltage_limit,
                                                settings.settling_band, params_.control_period);
}

void JointActuator::Outputs(double, const Eigen::VectorXd& x, double* y) const {
  const double theta = x[kMotorPosition];
  const double omega = x[kMotorSpeed];
  const double current = Current(omega);
  y[0] = theta;
  y[1] = omega;
  y[2] = theta * inverse_ratio_;
  y[3] = omega * inverse_ratio_;
  y[4] = sequencer_.open_loop() ? 0.0 : counter_.Ordered();
  y[5] = sequencer_.open_loop() ? 0.0 : counter_.Count(theta * inverse_ratio_);
  y[6] = source_voltage_;
  y[7] = driver_demand_;
  y[8] = applied_voltage_;
  y[9] = current;
  y[10] = DevelopedTorque(params_.motor, current);
}

}  // namespace aquasim::joint_actuator
