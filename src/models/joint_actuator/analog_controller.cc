// The continuous controller of the joint actuator (see analog_controller.h).
#include "models/joint_actuator/analog_controller.h"

#include <cmath>

#include "models/joint_actuator/brush_drop.h"
#include "models/joint_actuator/dc_motor.h"

namespace aquasim::joint_actuator {
namespace {
constexpr int kSpeed = JointMechanics::kMotorSpeed;
}  // namespace

AnalogController::AnalogController(const JointMechanics& mechanics, const CommandPlan& plan)
    : mechanics_(mechanics),
      plan_(plan),
      clip_applied_voltage_(
          AppliedVoltage(mechanics.params().motor, mechanics.params().driver.voltage_limit)),
      state_{RampedOrderSequencer(plan, mechanics.params().control_period)} {
  AddGuards();
}

void AnalogController::AddGuards() {
  using integrators::Crossing;
  // Moving: the speed falling to zero in the direction of motion; at rest:
  // the friction's margin Fc − |τ| falling to zero.
  guards_.Add(
      "stick", Crossing::kFalling,
      [this](double t, const Eigen::VectorXd& x) {
        return state_.direction != 0 ? state_.direction * x[kSpeed]
                                     : mechanics_.friction().coulomb - std::abs(TorqueAtRest(t, x));
      },
      [this](double t, Eigen::VectorXd& x) {
        if (state_.direction != 0) {
          // ω = 0 reached: stuck unless the torque overcomes friction (reversal).
          x[kSpeed] = 0.0;
          state_.direction = DirectionAt(t, x);
        } else {
          // Break-away: |τ| reached Fc; it moves the way the torque pushes.
          state_.direction = TorqueAtRest(t, x) > 0.0 ? 1 : -1;
        }
        return true;
      });
  const auto sequencer_guard = [this](int k, const char* name) {
    guards_.Add(
        name, RampedOrderSequencer::GuardCrossing(k),
        [this, k](double t, const Eigen::VectorXd& x) {
          if (open_loop()) return k == 0 ? 1.0 : -1.0;
          return state_.sequencer.GuardValue(k, t, mechanics_.Shaft(x));
        },
        [this, k](double t, Eigen::VectorXd& x) {
          return !open_loop() && state_.sequencer.OnGuard(k, t, mechanics_.Shaft(x));
        });
  };
  sequencer_guard(0, "entry_end");
  sequencer_guard(1, "completion");
  // The clip's kink changes no formula: the solver's step through it stays
  // valid and it goes on (a restart would climb back from order 1).
  guards_.Add(
      "clip", Crossing::kEither,
      [this](double t, const Eigen::VectorXd& x) {
        if (open_loop()) return 1.0;
        const JointActuatorParams& p = mechanics_.params();
        return ClipMargin(p.driver, p.motor, mechanics_.conductance(), clip_applied_voltage_,
                          LoopInput(t, x), x[kSpeed]);
      },
      [](double, Eigen::VectorXd&) { return false; });
}

double AnalogController::LoopInput(double t, const Eigen::VectorXd& x) const {
  const double count =
      state_.sequencer.Ordered(t) - x[JointMechanics::kMotorPosition] * mechanics_.inverse_ratio();
  const DriverParams& d = mechanics_.params().driver;
  return d.error_gain * count - d.velocity_gain * d.fv_gain * x[kSpeed];
}

AnalogDrive AnalogController::Solve(double t, const Eigen::VectorXd& x) {
  const double speed = x[kSpeed];
  const JointActuatorParams& p = mechanics_.params();
  if (open_loop()) {
    const double source = plan_.open_loop_voltage;
    const double applied = AppliedVoltage(p.motor, source);
    return {source, source, applied,
            ArmatureCurrent(mechanics_.conductance(), p.motor, applied, speed)};
  }
  return SolveAnalogDriver(p.driver, p.motor, mechanics_.conductance(), clip_applied_voltage_,
                           LoopInput(t, x), speed, &state_.last_source_voltage);
}

double AnalogController::Torque(double t, const Eigen::VectorXd& x) {
  return DevelopedTorque(mechanics_.params().motor, Solve(t, x).current);
}

double AnalogController::TorqueAtRest(double t, const Eigen::VectorXd& x) {
  Eigen::VectorXd at_rest = x;
  at_rest[kSpeed] = 0.0;
  return DevelopedTorque(mechanics_.params().motor, Solve(t, at_rest).current);
}

int AnalogController::DirectionAt(double t, const Eigen::VectorXd& x) {
  return mechanics_.Direction(x[kSpeed], [&] { return TorqueAtRest(t, x); });
}

void AnalogController::AtStepEnd(double t, const Eigen::VectorXd& before, Eigen::VectorXd& after) {
  after[kSpeed] =
      StickRule(mechanics_.friction(), before[kSpeed], after[kSpeed], TorqueAtRest(t, after));
  state_.direction = DirectionAt(t, after);
  if (!open_loop()) state_.sequencer.AfterStep(t, mechanics_.Shaft(after));
}

sim::TickReport AnalogController::Tick(double t, const Eigen::VectorXd& x,
                                       std::vector<sim::Event>& events) {
  sim::TickReport report;
  if (open_loop()) {
    if (t == 0.0) state_.direction = DirectionAt(t, x);
  } else {
    report = state_.sequencer.Tick(t, mechanics_.Shaft(x), events);
  }
  // Only located guards change the mode between ticks; the tick does not.
  report.rhs_changed = false;
  return report;
}

DriveValues AnalogController::Drive(double t, const Eigen::VectorXd& x) {
  const AnalogDrive drive = Solve(t, x);
  return {open_loop() ? 0.0 : state_.sequencer.Ordered(t), drive.source_voltage, drive.demand,
          drive.applied_voltage, drive.current};
}

std::unique_ptr<sim::ModelState> AnalogController::SaveState() const {
  return std::make_unique<sim::StateCopy<State>>(state_);
}

void AnalogController::RestoreState(const sim::ModelState& state) {
  state_ = sim::StateOf<State>(state);
}

}  // namespace aquasim::joint_actuator
