// The hexapod's layout (see hexapod_layout.h).
#include "models/hexapod/hexapod_layout.h"

#include <variant>

#include "models/hexapod/gait_commander.h"
#include "models/hexapod/hexapod_parts.h"
#include "models/hexapod/hexapod_signals.h"
#include "models/hexapod/hold_stance.h"
#include "models/hexapod/joint_trajectories.h"

namespace aquasim::hexapod {
namespace {

CommanderDeclarations CommanderOf(const HexapodParams& params) {
  return std::visit([](const auto& command) { return Declarations(command); }, params.Command());
}

}  // namespace

std::shared_ptr<const HexapodLayout> MakeHexapodLayout(const HexapodParams& params) {
  auto layout = std::make_shared<HexapodLayout>();
  const std::unique_ptr<JointDrive> drive = MakeJointDrive(params);
  const CommanderDeclarations commander = CommanderOf(params);
  // The signals: the body's and legs', the drive's, the commander's.
  sim::SignalLayout signals;
  DeclareBodyAndLegSignals(signals);
  layout->drive_signals = drive->DeclareSignals(signals);
  layout->commander_signals = commander.signals(signals);
  layout->channels = signals.channels();
  // The metrics in the same order, reading those signals.
  layout->drop_test = HexapodMetrics::Declare(layout->channels, layout->metrics);
  layout->drive_metrics =
      drive->DeclareMetrics(layout->channels, layout->metrics, commander.window_label);
  layout->commander_metrics = commander.metrics(layout->channels, layout->metrics);
  return layout;
}

std::string HexapodLayoutKey(const HexapodParams& params) {
  return MakeJointDrive(params)->Kind() + " " + CommanderOf(params).kind;
}

}  // namespace aquasim::hexapod
