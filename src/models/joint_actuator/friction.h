// Coulomb + viscous friction with stick/slip (eqs 4.9-4.12, listing
// `omega-dot` in motor.class.cl):
//   moving (ω ≠ 0):  loss = Fv·ω + Fc·sgn(ω)
//   at rest:         loss = τ if |τ| ≤ Fc (stays at rest), else Fc·sgn(τ)
// and the fixed-step stick rule (docs/model.md, "Sampled controller"): a step that would reverse
// the sign of ω while |τ| ≤ Fc ends at ω = 0 instead of chattering through it.
#pragma once

#include <cmath>

namespace aquasim::joint_actuator {

struct Friction {
  double coulomb;  // Fc [N·m]
  double viscous;  // Fv [N·m·s/rad]
};

// Friction torque [N·m] opposing motion at speed `speed` [rad/s] under the
// driving torque `torque` [N·m].
inline double FrictionLoss(const Friction& f, double speed, double torque) {
  if (speed != 0.0) return f.viscous * speed + std::copysign(f.coulomb, speed);
  if (std::abs(torque) <= f.coulomb) return torque;
  return std::copysign(f.coulomb, torque);
}

// The same with the direction of motion given by the mode instead of by
// sgn(speed): +1 or −1 moving (the Coulomb term keeps its sign until the
// mode changes, so a variable-step integrator sees a smooth right-hand side
// up to the ω = 0 guard), 0 at rest. Equal to FrictionLoss whenever the mode
// is sgn(speed).
inline double FrictionLossInMode(const Friction& f, double speed, double torque, int direction) {
  if (direction != 0) return f.viscous * speed + f.coulomb * direction;
  return FrictionLoss(f, 0.0, torque);
}

// Speed after a fixed step from `speed_before` to `speed_after` under the
// driving torque `torque` held over the step: zero if the step crossed or
// reached zero and friction can hold the shaft (stick).
inline double StickRule(const Friction& f, double speed_before, double speed_after, double torque) {
  const bool reversed =
      (speed_before > 0.0 && speed_after < 0.0) || (speed_before < 0.0 && speed_after > 0.0);
  if (reversed && std::abs(torque) <= f.coulomb) return 0.0;
  return speed_after;
}

}  // namespace aquasim::joint_actuator
