// Joint actuator hybrid model (see joint_actuator.h).
#include "models/joint_actuator/joint_actuator.h"

#include <algorithm>
#include <cmath>

#include "models/joint_actuator/brush_drop.h"
#include "models/joint_actuator/dc_motor.h"
#include "models/joint_actuator/motor_driver.h"

namespace aquasim::joint_actuator {

JointActuator::JointActuator(const JointActuatorParams& params, const JointCommand& command)
    : JointActuatorBase(params, command), sequencer_(plan_, params.control_period) {}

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

void JointActuator::AfterFixedStep(double, const Eigen::VectorXd& before, Eigen::VectorXd& after) {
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
  const ShaftState shaft = Shaft(x);
  const sim::TickReport report = sequencer_.Tick(t, shaft, counter_, events);
  const double held_before = source_voltage_;
  const int direction_before = direction_;
  const bool first = !applied_voltage_valid_;
  if (sequencer_.open_loop()) {
    Hold(sequencer_.open_loop_voltage(), sequencer_.open_loop_voltage());
  } else {
    const DriverOutput drive = DriveVoltage(params_.driver, counter_.Count(shaft.joint_position),
                                            shaft.motor_speed, Current(shaft.motor_speed));
    Hold(drive.source_voltage, drive.demand);
  }
  direction_ = DirectionAt(shaft.motor_speed);
  // The right-hand side is a function of the held V_s and the mode only.
  held_inputs_changed_ = first || source_voltage_ != held_before || direction_ != direction_before;
  return report;
}

void JointActuator::Outputs(double, const Eigen::VectorXd& x, double* y) const {
  const double current = Current(x[kMotorSpeed]);
  WriteOutputs(x, counter_.Ordered(), source_voltage_, driver_demand_, applied_voltage_, current,
               y);
}

}  // namespace aquasim::joint_actuator
