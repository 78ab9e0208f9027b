// The reference of every model's recorded signals and metrics
// (docs/signals.md, `aquasim schema --format signals`), generated from the
// declarations the models record with: the joint actuator, and the hexapod
// with spring-damper joints, then what servo joints, their rotors' inertia
// and a gait add. Per-leg and per-joint names are folded (legN_…J).
#pragma once

#include <string>

namespace aquasim::config {

std::string SignalReferenceText();

}  // namespace aquasim::config
