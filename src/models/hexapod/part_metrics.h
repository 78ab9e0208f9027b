// A part's share of the hexapod's metrics (hexapod_metrics.h): what a
// joint drive or a commander adds, measured from the outputs at every
// update — the energy the joints store (springs), the drivers' currents,
// voltages, clip and tracking (servos), the walk's distance, speed,
// stability margin and cost (a gait). Each part declares its run-metric
// columns and the signals they read once (DeclareMetrics: the slots it got
// and the signals' indices, kept in the model's layout) and makes one of
// these per run from them (MakeMetrics); the drop-test metrics know no
// part. Rows start as NaN; a part writes its own slots.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "sim/hybrid_model.h"

namespace aquasim::hexapod {

// The time over which the parts' totals (energies, peaks of a walk) are
// measured, the commander's to say (Commander::Window): updates after
// `start` [s], each for the interval before it; `label` says so in the
// columns' descriptions ("in the run", "in the walk").
struct MetricsWindow {
  double start = -std::numeric_limits<double>::infinity();
  std::string label = "in the run";
};

class PartMetrics {
 public:
  virtual ~PartMetrics() = default;
  // At an update: the outputs and the events the update emitted.
  virtual void OnTick(double t, const double* y, const sim::Event* events,
                      std::size_t event_count) {
    (void)t;
    (void)y;
    (void)events;
    (void)event_count;
  }
  // `energy` plus the energy the joints store at outputs y [J].
  virtual double AddStoredEnergy(double energy, const double* y) const {
    (void)y;
    return energy;
  }
  // Writes the part's run metrics into their slots of `run`.
  virtual void WriteRunMetrics(std::vector<double>& run) const { (void)run; }
  // Appends what the run did that its numbers should be read with (a
  // warning each, with its reason).
  virtual void AppendWarnings(std::vector<std::string>& warnings) const { (void)warnings; }
  // Writes its per-leg metrics into their slots of leg n's row (0-5).
  virtual void WriteLegMetrics(int leg, std::vector<double>& row) const {
    (void)leg;
    (void)row;
  }
};

}  // namespace aquasim::hexapod
