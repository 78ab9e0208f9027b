// The sampled controller of the joint actuator (see sampled_controller.h).
#include "models/joint_actuator/sampled_controller.h"

#include "models/joint_actuator/brush_drop.h"
#include "models/joint_actuator/dc_motor.h"
#include "models/joint_actuator/motor_driver.h"

namespace aquasim::joint_actuator {

SampledController::SampledController(const JointMechanics& mechanics, const CommandPlan& plan)
    : mechanics_(mechanics),
      state_{JointCommandSequencer(plan, mechanics.params().control_period), PulseCounter{}} {
  constexpr int kSpeed = JointMechanics::kMotorSpeed;
  // Moving: the speed's sign change; at rest there is nothing to cross (a
  // break-away can only follow a new V_s, at a tick).
  guards_.Add(
      "stick", integrators::Crossing::kEither,
      [this](double, const Eigen::VectorXd& x) { return state_.direction != 0 ? x[kSpeed] : 1.0; },
      [this](double, Eigen::VectorXd& x) {
        // ω = 0 reached: at rest from now on (the mode's Coulomb term would
        // push it back), moving again only if the torque overcomes
        // friction (a reversal).
        x[kSpeed] = 0.0;
        state_.direction = DirectionAt(0.0);
        return true;
      });
}

int SampledController::DirectionAt(double speed) const {
  return mechanics_.Direction(speed, [&] { return DrivingTorque(0.0); });
}

void SampledController::AtStepEnd(double, const Eigen::VectorXd& before, Eigen::VectorXd& after) {
  constexpr int kSpeed = JointMechanics::kMotorSpeed;
  after[kSpeed] = StickRule(mechanics_.friction(), before[kSpeed], after[kSpeed],
                            DrivingTorque(before[kSpeed]));
  state_.direction = DirectionAt(after[kSpeed]);
}

void SampledController::Hold(double source_voltage, double demand) {
  state_.driver_demand = demand;
  // V_a depends on V_s only, and V_s is held until the next tick (and is
  // often the same at the clip).
  if (source_voltage != state_.source_voltage || !state_.applied_voltage_valid) {
    state_.source_voltage = source_voltage;
    state_.applied_voltage = AppliedVoltage(mechanics_.params().motor, source_voltage);
    state_.applied_voltage_valid = true;
  }
}

sim::TickReport SampledController::Tick(double t, const Eigen::VectorXd& x,
                                        std::vector<sim::Event>& events) {
  const ShaftState shaft = mechanics_.Shaft(x);
  sim::TickReport report = state_.sequencer.Tick(t, shaft, state_.counter, events);
  const double held_before = state_.source_voltage;
  const int direction_before = state_.direction;
  const bool first = !state_.applied_voltage_valid;
  if (state_.sequencer.open_loop()) {
    Hold(state_.sequencer.open_loop_voltage(), state_.sequencer.open_loop_voltage());
  } else {
    const DriverOutput drive =
        DriveVoltage(mechanics_.params().driver, state_.counter.Count(shaft.joint_position),
                     shaft.motor_speed, Current(shaft.motor_speed));
    Hold(drive.source_voltage, drive.demand);
  }
  state_.direction = DirectionAt(shaft.motor_speed);
  // The right-hand side is a function of the held V_s and the mode only (on
  // the clip and at rest they often stay: a variable-step solver goes on).
  report.rhs_changed =
      first || state_.source_voltage != held_before || state_.direction != direction_before;
  return report;
}

std::unique_ptr<sim::ModelState> SampledController::SaveState() const {
  return std::make_unique<sim::StateCopy<State>>(state_);
}

void SampledController::RestoreState(const sim::ModelState& state) {
  state_ = sim::StateOf<State>(state);
}

}  // namespace aquasim::joint_actuator
