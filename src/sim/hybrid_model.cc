// Event names and file indices, and the default fixed-step scheme (see
// hybrid_model.h).
#include "sim/hybrid_model.h"

#include "integrators/explicit_euler.h"

namespace aquasim::sim {

const char* EventKindName(EventKind kind) {
  switch (kind) {
    case EventKind::kMoveComplete:
      return "move_complete";
    case EventKind::kCommandComplete:
      return "command_complete";
    case EventKind::kSpeedReached:
      return "speed_reached";
    case EventKind::kTouchdown:
      return "touchdown";
    case EventKind::kRelease:
      return "release";
    case EventKind::kCounterOverflow:
      return "counter_overflow";
  }
  return "unknown";
}

int Event::FileIndex() const {
  switch (kind) {
    case EventKind::kMoveComplete:
      return move;
    case EventKind::kTouchdown:
    case EventKind::kRelease:
      return leg;
    case EventKind::kCounterOverflow:
      return 10 * leg + joint;
    case EventKind::kCommandComplete:
    case EventKind::kSpeedReached:
      return -1;
  }
  return -1;
}

std::unique_ptr<integrators::Integrator> HybridModel::MakeFixedStepIntegrator(int substeps) {
  return std::make_unique<integrators::ExplicitEuler>(substeps);
}

}  // namespace aquasim::sim
