// What each model alternative of the experiment records and measures, its
// tick, and how its simulation model is built: the one place that maps the
// `model.type` of an experiment to the model code.
#include "config/experiment_config.h"
#include "models/hexapod/hexapod.h"
#include "models/hexapod/hexapod_metrics.h"
#include "models/joint_actuator/analog_joint_actuator.h"
#include "models/joint_actuator/joint_actuator.h"
#include "models/joint_actuator/joint_actuator_metrics.h"

namespace aquasim::config {

const std::vector<sim::Channel>& JointActuatorModel::Channels() {
  return joint_actuator::JointActuator::OutputChannels();
}
const sim::MetricsLayout& JointActuatorModel::Metrics() {
  return joint_actuator::JointActuatorMetrics::Layout();
}
std::unique_ptr<sim::HybridModel> JointActuatorModel::Build(
    const joint_actuator::JointCommand& command) const {
  if (controller == joint_actuator::ControllerForm::kContinuous) {
    return std::make_unique<joint_actuator::AnalogJointActuator>(*this, command);
  }
  return std::make_unique<joint_actuator::JointActuator>(*this, command);
}

const std::vector<sim::Channel>& HexapodModel::Channels() const {
  const bool servo = std::holds_alternative<hexapod::ServoJoints>(joints);
  return servo ? hexapod::Hexapod::ServoOutputChannels() : hexapod::Hexapod::OutputChannels();
}
const sim::MetricsLayout& HexapodModel::Metrics() const {
  return hexapod::HexapodMetrics::Layout(std::holds_alternative<hexapod::ServoJoints>(joints));
}
std::unique_ptr<sim::HybridModel> HexapodModel::Build(const joint_actuator::JointCommand&) const {
  return std::make_unique<hexapod::Hexapod>(*this);
}

}  // namespace aquasim::config
