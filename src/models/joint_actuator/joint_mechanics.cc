// The joint actuator's shared mechanics (see joint_mechanics.h).
#include "models/joint_actuator/joint_mechanics.h"

#include <algorithm>
#include <array>

#include "models/joint_actuator/dc_motor.h"

namespace aquasim::joint_actuator {
const std::vector<sim::Channel>& JointMechanics::Channels() {
  static const std::vector<sim::Channel> channels = sim::ChannelsOf(detail::kSignals);
  return channels;
}

JointMechanics::JointMechanics(const JointActuatorParams& params)
    : params_(params),
      reflected_(ReflectToMotor(params.motor, params.gear, params.load)),
      friction_{reflected_.coulomb_friction, reflected_.viscous_friction},
      inverse_ratio_(1.0 / params.gear.ratio),
      inverse_inertia_(1.0 / reflected_.inertia),
      conductance_(1.0 / params.motor.armature_resistance) {}

double JointMechanics::EnergyBound(double largest_source_voltage) const {
  const double no_load_speed = largest_source_voltage / params_.motor.back_emf_constant;
  return 0.5 * reflected_.inertia * (10.0 * no_load_speed) * (10.0 * no_load_speed);
}

}  // namespace aquasim::joint_actuator
