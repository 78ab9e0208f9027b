// The hexapod's signal layout (see hexapod_signals.h).
#include "models/hexapod/hexapod_signals.h"

#include <map>
#include <memory>
#include <mutex>

namespace aquasim::hexapod {
namespace {

std::unique_ptr<HexapodSignals> Declare(const JointDrive& drive, const Commander& commander) {
  auto signals = std::make_unique<HexapodSignals>();
  sim::SignalLayout& layout = signals->layout;
  for (const sim::SignalSpec& s : kBodySignals) {
    layout.Add(std::string(s.name), std::string(s.unit), std::string(s.description));
  }
  for (int n = 0; n < kLegs; ++n) {
    const std::string leg = "leg" + std::to_string(n + 1) + "_";
    for (const sim::SignalSpec& s : kLegSignals) {
      layout.Add(leg + std::string(s.name), std::string(s.unit), std::string(s.description));
    }
  }
  signals->drive = drive.DeclareSignals(layout);
  signals->commander = commander.DeclareSignals(layout);
  return signals;
}

}  // namespace

const HexapodSignals& SignalsFor(const JointDrive& drive, const Commander& commander) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<HexapodSignals>> layouts;
  const std::lock_guard<std::mutex> lock(mutex);
  auto& layout = layouts[drive.Kind() + " " + commander.Kind()];
  if (!layout) layout = Declare(drive, commander);
  return *layout;
}

}  // namespace aquasim::hexapod
