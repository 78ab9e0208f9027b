// The choice of the joint actuator's controller form (see joint_actuator.h).
#include "models/joint_actuator/joint_actuator.h"

namespace aquasim::joint_actuator {

std::unique_ptr<sim::HybridModel> MakeJointActuator(const JointActuatorParams& params,
                                                    const JointCommand& command,
                                                    double settling_band) {
  if (params.controller == ControllerForm::kContinuous) {
    return std::make_unique<AnalogJointActuator>(params, command, settling_band);
  }
  return std::make_unique<SampledJointActuator>(params, command, settling_band);
}

}  // namespace aquasim::joint_actuator
