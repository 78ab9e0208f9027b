// What each model alternative of the experiment records and measures, its
// tick, and how its simulation model is built: the one place that maps the
// `model.type` of an experiment to the model code.
#include "config/experiment_config.h"
#include "models/hexapod/hexapod.h"
#include "models/joint_actuator/joint_actuator.h"
#include "models/joint_actuator/joint_actuator_metrics.h"

namespace aquasim::config {

const std::vector<sim::Channel>& JointActuatorModel::Channels() {
  return joint_actuator::JointMechanics::Channels();
}
const sim::MetricsLayout& JointActuatorModel::Metrics() {
  return joint_actuator::JointActuatorMetrics::Layout();
}
std::unique_ptr<sim::HybridModel> JointActuatorModel::Build(
    const ExperimentConfig& experiment) const {
  return joint_actuator::MakeJointActuator(*this, command, experiment.metrics.settling_band);
}

const std::vector<sim::Channel>& HexapodModel::Channels() const {
  return hexapod::Hexapod::ChannelsFor(*this);
}
const sim::MetricsLayout& HexapodModel::Metrics() const {
  return hexapod::Hexapod::MetricsFor(*this);
}
std::unique_ptr<sim::HybridModel> HexapodModel::Build(const ExperimentConfig& experiment) const {
  return std::make_unique<hexapod::Hexapod>(*this, experiment.metrics.height_tolerance);
}

}  // namespace aquasim::config
