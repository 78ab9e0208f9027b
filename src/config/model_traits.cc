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

std::vector<DocumentedLayout> JointActuatorModel::DocumentedLayouts() {
  return {{"Joint actuator (`model.type: joint_actuator`)",
           "The thesis's DC-servo joint actuator on its bench (Chapter IV): moves, no-load "
           "runs and open-loop voltages. The per-item table has one row per move.",
           JointActuatorModel{}.Layout()}};
}

std::vector<DocumentedLayout> HexapodModel::DocumentedLayouts() {
  HexapodModel servo;
  servo.joints = hexapod::ServoJoints{};
  HexapodModel rotors = servo;
  std::get<hexapod::ServoJoints>(rotors.joints).rotor_inertia.emplace();
  HexapodModel walker = servo;
  hexapod::GaitParams gait;
  gait.stride_length = 0.2;  // any walkable gait: the signals are the same for all
  std::get<hexapod::ServoJoints>(walker.joints).gait = gait;
  return {
      {"Hexapod, spring-damper joints (`model.type: hexapod`, the default joints)",
       "The drop test of Chapter V: the body, each leg's contact, foot, ground force, joint "
       "angles and torques. The per-item table has one row per leg.",
       HexapodModel{}.Layout()},
      {"Hexapod, servo joints (`joints: {type: servo}`)",
       "The joint actuator in all 18 joints (Chapter VII.B): what it records and "
       "measures besides the spring-damper robot's signals and metrics.",
       servo.Layout(), 0},
      {"Hexapod, servo joints with rotor inertia (`joints.rotor_inertia`)",
       "The rotors' reflected inertia (the added mass): besides the servo robot's.",
       rotors.Layout(), 1},
      {"Hexapod walking a gait (`joints.gait`)",
       "The gait commander's signals and the walking metrics: besides the servo "
       "robot's (docs/walking.md).",
       walker.Layout(), 1},
  };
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
