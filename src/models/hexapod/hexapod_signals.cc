// The hexapod's body and leg signals (see hexapod_signals.h).
#include "models/hexapod/hexapod_signals.h"

namespace aquasim::hexapod {

void DeclareBodyAndLegSignals(sim::SignalLayout& layout) {
  for (const sim::SignalSpec& s : kBodySignals) {
    layout.Add(std::string(s.name), std::string(s.unit), std::string(s.description));
  }
  for (int n = 0; n < kLegs; ++n) {
    const std::string leg = "leg" + std::to_string(n + 1) + "_";
    for (const sim::SignalSpec& s : kLegSignals) {
      layout.Add(leg + std::string(s.name), std::string(s.unit), std::string(s.description));
    }
  }
}

}  // namespace aquasim::hexapod
