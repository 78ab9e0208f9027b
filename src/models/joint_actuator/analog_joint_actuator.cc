// Joint actuator, continuous controller form (see analog_joint_actuator.h).
#include "models/joint_actuator/analog_joint_actuator.h"

#include <cmath>

#include "models/joint_actuator/brush_drop.h"
#include "models/joint_actuator/dc_motor.h"

namespace aquasim::joint_actuator {

AnalogJointActuator::AnalogJointActuator(const JointActuatorParams& params,
                                         const JointCommand& command)
    : JointActuatorBase(params, command),
      sequencer_(plan_, params.control_period),
      clip_applied_voltage_(AppliedVoltage(params.motor, params.driver.voltage_limit)) {}

double AnalogJointActuator::LoopInput(double t, const Eigen::VectorXd& x) const {
  const double count = sequencer_.Ordered(t) - x[kMotorPosition] * inverse_ratio_;
  const DriverParams& d = params_.driver;
  return d.error_gain * count - d.velocity_gain * d.fv_gain * x[kMotorSpeed];
}

AnalogDrive AnalogJointActuator::Drive(double t, const Eigen::VectorXd& x) const {
  const double speed = x[kMotorSpeed];
  if (open_loop()) {
    const double source = plan_.open_loop_voltage;
    const double applied = AppliedVoltage(params_.motor, source);
    return {source, source, applied, ArmatureCurrent(conductance_, params_.motor, applied, speed)};
  }
  return SolveAnalogDriver(params_.driver, params_.motor, conductance_, clip_applied_voltage_,
                           LoopInput(t, x), speed, &last_source_voltage_);
}

void AnalogJointActuator::Derivatives(double t, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) const {
  const double speed = x[kMotorSpeed];
  const double torque = DevelopedTorque(params_.motor, Drive(t, x).current);
  const double loss = FrictionLossInMode(friction_, speed, torque, direction_);
  xdot[kMotorPosition] = speed;
  xdot[kMotorSpeed] = (torque - loss) * inverse_inertia_;
}

double AnalogJointActuator::TorqueAtRest(double t, const Eigen::VectorXd& x) const {
  Eigen::VectorXd at_rest = x;
  at_rest[kMotorSpeed] = 0.0;
  return DevelopedTorque(params_.motor, Drive(t, at_rest).current);
}

int AnalogJointActuator::DirectionAt(double t, const Eigen::VectorXd& x) const {
  if (x[kMotorSpeed] > 0.0) return 1;
  if (x[kMotorSpeed] < 0.0) return -1;
  const double torque = TorqueAtRest(t, x);
  if (std::abs(torque) <= friction_.coulomb) return 0;
  return torque > 0.0 ? 1 : -1;
}

void AnalogJointActuator::AfterFixedStep(double t, const Eigen::VectorXd& before,
                                         Eigen::VectorXd& after) {
  after[kMotorSpeed] =
      StickRule(friction_, before[kMotorSpeed], after[kMotorSpeed], TorqueAtRest(t, after));
  direction_ = DirectionAt(t, after);
  if (!open_loop()) sequencer_.AfterStep(t, Shaft(after));
}

void AnalogJointActuator::GuardDirections(int* directions) const {
  directions[0] = -1;
  RampedOrderSequencer::GuardDirections(directions + 1);
  directions[3] = 0;
}

void AnalogJointActuator::Guards(double t, const Eigen::VectorXd& x, double* g) const {
  // Moving: the speed falling to zero in the direction of motion; at rest:
  // the friction's margin Fc − |τ| falling to zero.
  g[0] = direction_ != 0 ? direction_ * x[kMotorSpeed]
                         : friction_.coulomb - std::abs(TorqueAtRest(t, x));
  if (open_loop()) {
    g[1] = 1.0;
    g[2] = -1.0;
    g[3] = 1.0;
    return;
  }
  sequencer_.Guards(t, Shaft(x), g + 1);
  g[3] = ClipMargin(params_.driver, params_.motor, conductance_, clip_applied_voltage_,
                    LoopInput(t, x), x[kMotorSpeed]);
}

bool AnalogJointActuator::OnGuard(int guard, double t, Eigen::VectorXd& x) {
  if (guard == 0) {
    if (direction_ != 0) {
      // ω = 0 reached: stuck unless the torque overcomes friction (reversal).
      x[kMotorSpeed] = 0.0;
      direction_ = DirectionAt(t, x);
    } else {
      // Break-away: |τ| reached Fc; it moves the way the torque pushes.
      direction_ = TorqueAtRest(t, x) > 0.0 ? 1 : -1;
    }
    return true;
  }
  // The clip's kink changes no formula: the solver's step through it stays
  // valid and it goes on (a restart would climb back from order 1).
  if (guard == 3 || open_loop()) return false;
  return sequencer_.OnGuard(guard - 1, t, Shaft(x));
}

sim::TickReport AnalogJointActuator::ControlTick(double t, const Eigen::VectorXd& x,
                                                 std::vector<sim::Event>& events) {
  if (open_loop()) {
    if (t == 0.0) direction_ = DirectionAt(t, x);
    return {};
  }
  return sequencer_.Tick(t, Shaft(x), events);
}

void AnalogJointActuator::Outputs(double t, const Eigen::VectorXd& x, double* y) const {
  const AnalogDrive drive = Drive(t, x);
  WriteOutputs(x, open_loop() ? 0.0 : sequencer_.Ordered(t), drive.source_voltage, drive.demand,
               drive.applied_voltage, drive.current, y);
}

std::string AnalogJointActuator::Progress() const {
  return open_loop() ? "open loop" : sequencer_.Progress();
}

}  // namespace aquasim::joint_actuator
