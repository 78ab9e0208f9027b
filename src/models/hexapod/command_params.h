// What the legs are told to do, as parameters: one alternative per
// commander (commander.h; docs/model.md "Hexapod, commands"). The keys stay
// where the experiment file has them (a servo's `joints.trajectory` and
// `joints.gait`); each joints alternative says which command its keys give
// (`Command()`), and the parts build the commander from that alone, with
// no look at the drive: each commander's header declares
// `MakeCommander(const ItsParams&, const CommanderSetting&)`, found by
// std::visit.
#pragma once

#include <variant>

#include "models/hexapod/gait_params.h"
#include "models/hexapod/trajectory_params.h"

namespace aquasim::hexapod {

// Every leg holds the default stance angles (hold_stance.h).
struct HoldStanceParams {};

using CommandParams = std::variant<HoldStanceParams, ServoTrajectory, GaitParams>;

}  // namespace aquasim::hexapod
