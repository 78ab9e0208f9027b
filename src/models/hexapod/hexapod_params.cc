// Cross-field checks of the hexapod parameters (the joints' own in their
// parameter structs: servo_joints.cc).
#include "models/hexapod/hexapod_params.h"

#include <cmath>
#include <string>
#include <variant>

#include "common/errors.h"
#include "models/hexapod/hexapod_parts.h"

namespace aquasim::hexapod {

void HexapodParams::Validate(double run_time) const {
  const double lowest_reach = std::abs(legs.l2 - legs.l3);
  if (lowest_reach < 1e-9) {
    throw InvalidParameter("legs.l3", "l2 and l3 must differ (the knee would be singular)");
  }
  std::visit([&](const auto& drive) { drive.Validate(update_period); }, joints);
  CheckCommand(*this, run_time);
}

}  // namespace aquasim::hexapod
