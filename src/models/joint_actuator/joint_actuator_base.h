// What both controller forms of the thesis joint actuator share (MODEL.md
// §1): the parameters, the load reflected to the motor (eqs 4.22-4.24), the
// friction, the state (θ_m, ω_m at the motor shaft; θ_L = θ_m/n), the output
// channels, the energy guard and the metrics. The sampled form is
// JointActuator, the continuous (analog) form AnalogJointActuator.
//
// Outputs (all SI): motor_position rad, motor_speed rad/s, joint_position
// rad, joint_speed rad/s, ordered_position rad, position_error rad (the
// count), source_voltage V, driver_demand V (unclipped), applied_voltage V,
// armature_current A, developed_torque N·m.
#pragma once

#include <vector>

#include "models/joint_actuator/friction.h"
#include "models/joint_actuator/joint_actuator_params.h"
#include "models/joint_actuator/joint_command_sequencer.h"
#include "sim/hybrid_model.h"

namespace aquasim::joint_actuator {

class JointActuatorBase : public sim::HybridModel {
 public:
  enum StateIndex { kMotorPosition = 0, kMotorSpeed = 1 };

  // The output channels of the joint actuator, in order.
  static const std::vector<sim::Channel>& OutputChannels();

  int StateSize() const override { return 2; }
  Eigen::VectorXd InitialState() const override;
  std::vector<std::string> StateNames() const override;
  std::vector<integrators::StateQuantity> StateQuantities() const override;
  double ControlPeriod() const override { return params_.control_period; }
  bool HasCompletion() const override { return plan_.kind != CommandPlan::Kind::kOpenLoop; }
  const std::vector<sim::Channel>& Channels() const override { return OutputChannels(); }
  // Kinetic energy ½·J·ω_m² of rotor and reflected load; the bound is that
  // at ten times the no-load speed of the largest source voltage (driver
  // clip, or the open-loop voltage), which no real motion reaches.
  double Energy(const Eigen::VectorXd& x) const override;
  std::optional<double> EnergyBound(const Eigen::VectorXd& initial) const override;
  std::unique_ptr<sim::MetricsObserver> MakeMetricsObserver(
      const sim::MetricsSettings& settings) const override;

  const ReflectedLoad& reflected() const { return reflected_; }

 protected:
  JointActuatorBase(const JointActuatorParams& params, const JointCommand& command);
  bool open_loop() const { return plan_.kind == CommandPlan::Kind::kOpenLoop; }
  // The shaft as the command sees it.
  ShaftState Shaft(const Eigen::VectorXd& x) const {
    return {x[kMotorPosition] * inverse_ratio_, x[kMotorSpeed] * inverse_ratio_, x[kMotorSpeed]};
  }
  // Writes the outputs from the state and the driver's values.
  void WriteOutputs(const Eigen::VectorXd& x, double ordered, double source_voltage, double demand,
                    double applied_voltage, double current, double* y) const;

  JointActuatorParams params_;
  CommandPlan plan_;
  ReflectedLoad reflected_;
  Friction friction_;
  // Inverted once: the hot loop multiplies.
  double inverse_ratio_;    // 1/n
  double inverse_inertia_;  // 1/J at the motor [1/(kg·m²)]
  double conductance_;      // 1/R_a [1/Ω]

 private:
  double largest_source_voltage_;  // [V]
};

}  // namespace aquasim::joint_actuator
