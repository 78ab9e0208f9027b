// What both controller forms of the thesis joint actuator share (docs/model.md,
// "Joint actuator"): the parameters, the load reflected to
// the motor (eqs 4.22-4.24), the friction with its modes, the state (θ_m,
// ω_m at the motor shaft; θ_L = θ_m/n), the direction-of-motion rule, the
// energy guard and the named output signals.
//
// Outputs (all SI): motor_position rad, motor_speed rad/s, joint_position
// rad, joint_speed rad/s, ordered_position rad, position_error rad (the
// count), source_voltage V, driver_demand V (unclipped), applied_voltage V,
// armature_current A, developed_torque N·m.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>
#include <vector>

#include "models/joint_actuator/dc_motor.h"
#include "models/joint_actuator/friction.h"
#include "models/joint_actuator/joint_actuator_params.h"
#include "models/joint_actuator/joint_command_sequencer.h"
#include "sim/signal_layout.h"

namespace aquasim::joint_actuator {

namespace detail {

// The signals in order.
constexpr std::array<sim::SignalSpec, 11> kSignals{{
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
}};

// Each signal's index, found by name at compile time.
template <std::size_t N>
struct Name {
  char text[N];
  constexpr Name(const char (&s)[N]) { std::copy(s, s + N, text); }
};
template <Name name>
constexpr int kAt = sim::SignalIndex(kSignals, std::string_view(name.text, sizeof(name.text) - 1));

}  // namespace detail

// What a controller drives the motor with, for the outputs.
struct DriveValues {
  double ordered = 0.0;          // orders entered [joint rad]
  double source_voltage = 0.0;   // V_s [V]
  double demand = 0.0;           // driver sum before the clip [V]
  double applied_voltage = 0.0;  // V_a [V]
  double current = 0.0;          // I_a [A]
};

class JointMechanics {
 public:
  enum StateIndex { kMotorPosition = 0, kMotorSpeed = 1 };

  explicit JointMechanics(const JointActuatorParams& params);

  // The output signals, declared by name (same order in every run).
  static const std::vector<sim::Channel>& Channels();

  const JointActuatorParams& params() const { return params_; }
  const ReflectedLoad& reflected() const { return reflected_; }
  const Friction& friction() const { return friction_; }
  double inverse_ratio() const { return inverse_ratio_; }
  double conductance() const { return conductance_; }

  // The shaft as the command sees it.
  ShaftState Shaft(const Eigen::VectorXd& x) const {
    return {x[kMotorPosition] * inverse_ratio_, x[kMotorSpeed] * inverse_ratio_, x[kMotorSpeed]};
  }
  // ẋ under the developed torque `torque` [N·m] in the friction mode
  // `direction` (+1, −1 moving, 0 at rest).
  void Derivatives(const Eigen::VectorXd& x, double torque, int direction,
                   Eigen::VectorXd& xdot) const {
    const double speed = x[kMotorSpeed];
    const double loss = FrictionLossInMode(friction_, speed, torque, direction);
    xdot[kMotorPosition] = speed;
    xdot[kMotorSpeed] = (torque - loss) * inverse_inertia_;
  }
  // The direction of motion a shaft at `speed` takes: its sign, or at rest
  // that of the torque at rest (`torque_at_rest()`, evaluated only then) if
  // it overcomes Coulomb friction, else 0 (it sticks).
  template <class TorqueAtRest>
  int Direction(double speed, TorqueAtRest&& torque_at_rest) const {
    if (speed > 0.0) return 1;
    if (speed < 0.0) return -1;
    const double torque = torque_at_rest();
    if (std::abs(torque) <= friction_.coulomb) return 0;
    return torque > 0.0 ? 1 : -1;
  }
  // Kinetic energy ½·J·ω_m² of rotor and reflected load [J], and the bound
  // of the divergence guard: that at ten times the no-load speed of the
  // largest source voltage, which no real motion reaches.
  double Energy(const Eigen::VectorXd& x) const {
    return 0.5 * reflected_.inertia * x[kMotorSpeed] * x[kMotorSpeed];
  }
  double EnergyBound(double largest_source_voltage) const;
  // Writes the outputs (Channels() order) from the state and the drive;
  // `open_loop`: no orders, no count.
  void WriteOutputs(const Eigen::VectorXd& x, bool open_loop, const DriveValues& drive,
                    double* y) const {
    using detail::kAt;
    const double theta = x[kMotorPosition];
    const double omega = x[kMotorSpeed];
    y[kAt<"motor_position">] = theta;
    y[kAt<"motor_speed">] = omega;
    y[kAt<"joint_position">] = theta * inverse_ratio_;
    y[kAt<"joint_speed">] = omega * inverse_ratio_;
    y[kAt<"ordered_position">] = open_loop ? 0.0 : drive.ordered;
    y[kAt<"position_error">] = open_loop ? 0.0 : drive.ordered - theta * inverse_ratio_;
    y[kAt<"source_voltage">] = drive.source_voltage;
    y[kAt<"driver_demand">] = drive.demand;
    y[kAt<"applied_voltage">] = drive.applied_voltage;
    y[kAt<"armature_current">] = drive.current;
    y[kAt<"developed_torque">] = DevelopedTorque(params_.motor, drive.current);
  }

 private:
  JointActuatorParams params_;
  ReflectedLoad reflected_;
  Friction friction_;
  // Inverted once: the hot loop multiplies.
  double inverse_ratio_;    // 1/n
  double inverse_inertia_;  // 1/J at the motor [1/(kg·m²)]
  double conductance_;      // 1/R_a [1/Ω]
};

}  // namespace aquasim::joint_actuator
