// The hexapod's layout (see hexapod_layout.h).
#include "models/hexapod/hexapod_layout.h"

#include <variant>

#include "models/hexapod/gait_commander.h"
#include "models/hexapod/hexapod_parts.h"
#include "models/hexapod/hexapod_signals.h"
#include "models/hexapod/hold_stance.h"
#include "models/hexapod/joint_trajectories.h"

namespace aquasim::hexapod {
CommanderDeclarations CommanderDeclarationsOf(const HexapodParams& params) {
  return std::visit([](const auto& command) { return Declarations(command); }, params.Command());
}

std::shared_ptr<const HexapodLayout> MakeHexapodLayout(const HexapodParams& params) {
  return MakeHexapodLayout(*MakeJointDrive(params), CommanderDeclarationsOf(params));
}

std::shared_ptr<const HexapodLayout> MakeHexapodLayout(const JointDrive& drive,
                                                       const CommanderDeclarations& commander) {
  auto layout = std::make_shared<HexapodLayout>();
  // The signals: the body's and legs', the drive's, the commander's.
  sim::SignalLayout signals;
  DeclareBodyAndLegSignals(signals);
  layout->drive_signals = drive.DeclareSignals(signals);
  layout->commander_signals = commander.signals(signals);
  layout->channels = signals.channels();
  // The metrics in the same order, reading those signals.
  layout->drop_test = HexapodMetrics::Declare(layout->channels, layout->metrics);
  layout->drive_metrics =
      drive.DeclareMetrics(layout->channels, layout->metrics, commander.window_label);
  layout->commander_metrics = commander.metrics(layout->channels, layout->metrics);
  return layout;
}

std::string HexapodLayoutKey(const HexapodParams& params) {
  return MakeJointDrive(params)->Kind() + " " + CommanderDeclarationsOf(params).kind;
}

}  // namespace aquasim::hexapod
