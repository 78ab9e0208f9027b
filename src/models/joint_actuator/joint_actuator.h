// The thesis's joint actuator (Chapter IV, Appendix A; docs/model.md "Joint
// actuator"): pulse counter → driver (clip) → brush drop → DC motor →
// reduction gear → load, with Coulomb/viscous friction and stick/slip, as a
// hybrid model composed of two parts: the shared mechanics
// (joint_mechanics.h: state, friction, outputs) and a controller form
// (joint_controller.h: the listing's sampled controller, or the analog one,
// as `model.controller` chooses: MakeJointActuator).
//
// State (motor shaft; the load is rigid behind the gear, θ_L = θ_m/n):
//   x0 = θ_m motor position [rad], x1 = ω_m motor speed [rad/s].
// Dynamics: θ̇_m = ω_m, ω̇_m = (τ − loss(ω_m, τ, mode))/J with the
// controller's developed torque τ and J, Fc, Fv reflected to the motor.
#pragma once

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "models/joint_actuator/analog_controller.h"
#include "models/joint_actuator/joint_actuator_metrics.h"
#include "models/joint_actuator/joint_controller.h"
#include "models/joint_actuator/joint_mechanics.h"
#include "models/joint_actuator/sampled_controller.h"
#include "sim/hybrid_model.h"

namespace aquasim::joint_actuator {

template <JointController Controller>
class JointActuatorWith final : public sim::HybridModel {
 public:
  // `settling_band`: of the move metrics (a fraction of a move's size).
  JointActuatorWith(const JointActuatorParams& params, const JointCommand& command,
                    double settling_band = 0.02)
      : sim::HybridModel(JointMechanics::Channels()),
        mechanics_(params),
        plan_(PlanOf(command)),
        settling_band_(settling_band),
        controller_(mechanics_, plan_) {
    // (An open-loop run never completes: it has no progress to report.)
    if (!open_loop()) SetCommand(&controller_.command());
  }

  int StateSize() const override { return 2; }
  Eigen::VectorXd InitialState() const override { return Eigen::VectorXd::Zero(2); }
  std::vector<integrators::StateComponent> StateComponents() const override {
    return {{"motor_position", integrators::StateQuantity::kAngle},
            {"motor_speed", integrators::StateQuantity::kAngularSpeed}};
  }
  double ControlPeriod() const override { return mechanics_.params().control_period; }
  bool HeldOverIntervals() const override { return controller_.HeldOverIntervals(); }
  integrators::Evaluation Derivatives(double t, const Eigen::VectorXd& x,
                                      Eigen::VectorXd& xdot) override {
    mechanics_.Derivatives(x, controller_.Torque(t, x), controller_.direction(), xdot);
    return {};
  }
  const std::vector<integrators::Guard*>& Guards() override { return controller_.Guards(); }
  // (The listing's step-end rule: no guard crossings to report.)
  void AtStepEnd(double, double t, const Eigen::VectorXd& before, Eigen::VectorXd& after,
                 integrators::RootHandler&) override {
    controller_.AtStepEnd(t, before, after);
  }
  sim::TickReport ControlTick(double t, Eigen::VectorXd& x,
                              std::vector<sim::Event>& events) override {
    return controller_.Tick(t, x, events);
  }
  void Outputs(double t, const Eigen::VectorXd& x, double* y) override {
    mechanics_.WriteOutputs(x, open_loop(), controller_.Drive(t, x), y);
  }
  std::optional<sim::EnergyGuard> DivergenceGuard(const Eigen::VectorXd&) const override {
    double largest = mechanics_.params().driver.voltage_limit;
    if (open_loop()) largest = std::max(largest, std::abs(plan_.open_loop_voltage));
    return sim::EnergyGuard{[this](const Eigen::VectorXd& x) { return mechanics_.Energy(x); },
                            mechanics_.EnergyBound(largest)};
  }
  std::unique_ptr<sim::MetricsObserver> MakeMetricsObserver() const override {
    const JointActuatorParams& p = mechanics_.params();
    return std::make_unique<JointActuatorMetrics>(JointMechanics::Channels(), plan_.moves,
                                                  open_loop(), p.driver.voltage_limit,
                                                  settling_band_, p.control_period);
  }
  std::unique_ptr<sim::ModelState> SaveState() const override { return controller_.SaveState(); }
  void RestoreState(const sim::ModelState& state) override { controller_.RestoreState(state); }

  const JointMechanics& mechanics() const { return mechanics_; }
  Controller& controller() { return controller_; }

 private:
  bool open_loop() const { return plan_.kind == CommandPlan::Kind::kOpenLoop; }

  JointMechanics mechanics_;
  CommandPlan plan_;
  double settling_band_;
  Controller controller_;
};

// The two controller forms.
using SampledJointActuator = JointActuatorWith<SampledController>;
using AnalogJointActuator = JointActuatorWith<AnalogController>;

// The joint actuator with the controller form `params.controller` selects.
std::unique_ptr<sim::HybridModel> MakeJointActuator(const JointActuatorParams& params,
                                                    const JointCommand& command,
                                                    double settling_band = 0.02);

}  // namespace aquasim::joint_actuator
