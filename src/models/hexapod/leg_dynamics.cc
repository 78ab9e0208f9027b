// The legs a drive implies (see leg_dynamics.h).
#include "models/hexapod/leg_dynamics.h"

#include "models/hexapod/inertial_legs.h"
#include "models/hexapod/joint_drive.h"
#include "models/hexapod/massless_legs.h"

namespace aquasim::hexapod {

std::unique_ptr<const LegDynamics> MakeLegDynamics(const JointDrive& drive, const RigidBody& body) {
  if (const auto inertia = drive.RotorInertias()) {
    return std::make_unique<InertialLegs>(RotorInertia(*inertia, body));
  }
  return std::make_unique<MasslessLegs>();
}

}  // namespace aquasim::hexapod
