// What a model records and measures, learned once per experiment from its
// parameters (the loader does it for the experiment's first run and hands
// it to every run): its signals, its metrics' columns, and what the model's
// parts got when they declared them — their signals' indices and their
// metrics' slots and the signals those read, resolved once here, each part's
// of its own type (sim::PartState). A run's model is built with it and
// writes its outputs and metrics through those handles; nothing is looked
// up by name during a run, and no layout is cached behind a lock.
#pragma once

#include <string>
#include <vector>

#include "sim/hybrid_model.h"
#include "sim/metrics.h"

namespace aquasim::sim {

struct ModelLayout {
  virtual ~ModelLayout() = default;
  std::vector<Channel> channels;
  MetricsLayout metrics;
};

}  // namespace aquasim::sim
