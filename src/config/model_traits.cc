// What each model alternative of the experiment records and measures, its
// tick, and how its simulation model is built: the one place that maps the
// `model.type` of an experiment to the model code.
#include "config/experiment_config.h"
#include "models/hexapod/hexapod.h"
#include "models/hexapod/hexapod_layout.h"
#include "models/joint_actuator/joint_actuator.h"
#include "models/joint_actuator/joint_actuator_metrics.h"

namespace aquasim::config {

std::shared_ptr<const sim::ModelLayout> JointActuatorModel::Layout() const {
  auto layout = std::make_shared<sim::ModelLayout>();
  layout->channels = joint_actuator::JointMechanics::Channels();
  layout->metrics = joint_actuator::JointActuatorMetrics::Layout().layout;
  return layout;
}
std::unique_ptr<sim::HybridModel> JointActuatorModel::Build(
    const ExperimentConfig& experiment, const std::shared_ptr<const sim::ModelLayout>&) const {
  return joint_actuator::MakeJointActuator(*this, command, experiment.metrics.settling_band);
}

std::shared_ptr<const sim::ModelLayout> HexapodModel::Layout() const {
  return hexapod::MakeHexapodLayout(*this);
}
std::string HexapodModel::LayoutKey() const {
  return std::string(kType) + " " + hexapod::HexapodLayoutKey(*this);
}
std::unique_ptr<sim::HybridModel> HexapodModel::Build(
    const ExperimentConfig& experiment,
    const std::shared_ptr<const sim::ModelLayout>& layout) const {
  return std::make_unique<hexapod::Hexapod>(
      *this, experiment.metrics.height_tolerance,
      std::static_pointer_cast<const hexapod::HexapodLayout>(layout));
}

}  // namespace aquasim::config
