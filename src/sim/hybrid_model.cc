// Event names and file indices (see hybrid_model.h).
#include "sim/hybrid_model.h"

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
    case EventKind::kLiftOff:
      return "lift_off";
    case EventKind::kTouchdownOffPlan:
      return "touchdown_off_plan";
  }
  return "unknown";
}

int Event::FileIndex() const {
  switch (kind) {
    case EventKind::kMoveComplete:
      return move;
    case EventKind::kTouchdown:
    case EventKind::kRelease:
    case EventKind::kLiftOff:
    case EventKind::kTouchdownOffPlan:
      return leg;
    case EventKind::kCounterOverflow:
      return 10 * leg + joint;
    case EventKind::kCommandComplete:
    case EventKind::kSpeedReached:
      return -1;
  }
  return -1;
}

}  // namespace aquasim::sim
