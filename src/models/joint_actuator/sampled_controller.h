// The thesis's sampled controller of the joint actuator (Chapter IV,
// Appendix A; docs/model.md "Joint actuator", sampled form), the default:
// at each control tick the command enters orders into the pulse counter and
// the driver sets
//   V_s = clip(G_e·count − G_v·k_fv·ω_m + G_i·I_a, ±V_max)
// with I_a the armature current at the tick (held V_s, present ω_m); V_s
// is held until the next tick, and between ticks
//   V_a = V_s − sgn(V_s)·V_bd,max·(1 − 0.5^(|V_s|/V_bd,half)),
//   I_a = (V_a − K_b·ω_m)/R_a,  τ = K_t·I_a  (eqs 4.6, 4.7, 4.12, 4.27).
// Mode: the direction of motion; its guard for a variable-step integrator
// is ω = 0 (the shaft sticks if friction holds it, |τ| ≤ Fc, else it
// reverses); a fixed-step integrator applies the stick rule (friction.h).
#pragma once

#include "models/joint_actuator/dc_motor.h"
#include "models/joint_actuator/joint_controller.h"
#include "models/joint_actuator/pulse_counter.h"

namespace aquasim::joint_actuator {

class SampledController {
 public:
  // What changes during a run.
  struct State {
    JointCommandSequencer sequencer;
    PulseCounter counter;
    double source_voltage = 0.0;   // held V_s [V]
    double applied_voltage = 0.0;  // V_a for the held V_s [V]
    bool applied_voltage_valid = false;
    double driver_demand = 0.0;  // unclipped driver sum [V]
    int direction = 0;
    bool held_inputs_changed = true;
  };

  SampledController(const JointMechanics& mechanics, const CommandPlan& plan);

  bool HeldOverIntervals() const { return true; }
  double Torque(double, const Eigen::VectorXd& x) const {
    return DrivingTorque(x[JointMechanics::kMotorSpeed]);
  }
  int direction() const { return state_.direction; }
  sim::TickReport Tick(double t, const Eigen::VectorXd& x, std::vector<sim::Event>& events);
  const std::vector<integrators::Guard*>& Guards() { return guards_.views(); }
  void AtStepEnd(double t, const Eigen::VectorXd& before, Eigen::VectorXd& after);
  DriveValues Drive(double, const Eigen::VectorXd& x) const {
    return {state_.counter.Ordered(), state_.source_voltage, state_.driver_demand,
            state_.applied_voltage, Current(x[JointMechanics::kMotorSpeed])};
  }
  const sim::Command& command() const { return state_.sequencer; }
  std::unique_ptr<sim::ModelState> SaveState() const;
  void RestoreState(const sim::ModelState& state);

  double source_voltage() const { return state_.source_voltage; }
  // Armature current [A] at motor speed ω_m with the held V_s.
  double Current(double motor_speed) const {
    return ArmatureCurrent(mechanics_.conductance(), mechanics_.params().motor,
                           state_.applied_voltage, motor_speed);
  }
  // Developed torque at the motor [N·m] at ω_m with the held V_s.
  double DrivingTorque(double motor_speed) const {
    return DevelopedTorque(mechanics_.params().motor, Current(motor_speed));
  }

 private:
  // Holds V_s (and the armature voltage it gives) until the next tick.
  void Hold(double source_voltage, double demand);
  int DirectionAt(double speed) const;

  const JointMechanics& mechanics_;
  State state_;
  integrators::GuardSet guards_;
};

}  // namespace aquasim::joint_actuator
