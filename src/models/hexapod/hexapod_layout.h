// What a hexapod records and measures (sim/model_layout.h), learned from its
// parameters without building a robot: the body's and legs' signals, then
// the joint drive's and the commander's (hexapod_signals.h); the drop test's
// metrics, then the drive's and the commander's (hexapod_metrics.h,
// part_metrics.h); and what each part got when it declared them. The loader
// makes it once per experiment and every run's Hexapod is built with it.
#pragma once

#include <memory>
#include <string>

#include "models/hexapod/commander.h"
#include "models/hexapod/hexapod_metrics.h"
#include "models/hexapod/hexapod_params.h"
#include "models/hexapod/joint_drive.h"
#include "sim/model_layout.h"
#include "sim/part_state.h"

namespace aquasim::hexapod {

struct HexapodLayout final : sim::ModelLayout {
  sim::PartState drive_signals, commander_signals;  // JointDrive / Commander::WriteSignals
  HexapodMetrics::Declared drop_test;
  sim::PartState drive_metrics, commander_metrics;  // their MakeMetrics
};

std::shared_ptr<const HexapodLayout> MakeHexapodLayout(const HexapodParams& params);
// The same for a drive of any kind (one a test defines) and the commander
// of `commander`'s declarations.
std::shared_ptr<const HexapodLayout> MakeHexapodLayout(const JointDrive& drive,
                                                       const CommanderDeclarations& commander);
// What the commander of `params` declares (HexapodParams::Command).
CommanderDeclarations CommanderDeclarationsOf(const HexapodParams& params);

// What decides the layout: the kinds of its drive and its commander. Runs
// whose keys are equal record and measure the same.
std::string HexapodLayoutKey(const HexapodParams& params);

}  // namespace aquasim::hexapod
