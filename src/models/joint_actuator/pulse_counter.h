// Pulse counter of the bench model (eq 4.26, `diff-counter` class):
//   count = count + order − feedback,
// kept, as in the thesis's bench model, in radians of the joint shaft: the
// sum of all orders minus the joint's travel, i.e. θ_ordered − θ_L. The bench
// model has no D/A converter; the driver reads the count directly.
#pragma once

namespace aquasim::joint_actuator {

class PulseCounter {
 public:
  // Adds an order (joint rad).
  void Enter(double order) { ordered_ += order; }
  // The count for the joint at `joint_position` [rad].
  double Count(double joint_position) const { return ordered_ - joint_position; }
  // Sum of all orders entered [joint rad].
  double Ordered() const { return ordered_; }

 private:
  double ordered_ = 0.0;
};

}  // namespace aquasim::joint_actuator
