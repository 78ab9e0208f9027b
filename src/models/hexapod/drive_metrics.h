// A joint drive's part of the drop-test metrics (hexapod_metrics.h): what
// the drive adds, measured from the outputs at every update — the energy
// its joints store (springs), the drivers' currents, voltages, clip and
// tracking (servos). Each drive declares its run-metric columns and the
// signals they read (JointDrive::DeclareMetrics) and makes one of these
// per run (JointDrive::MakeMetrics); the drop-test metrics know no drive.
#pragma once

#include <cstddef>
#include <vector>

#include "sim/hybrid_model.h"

namespace aquasim::hexapod {

class DriveMetrics {
 public:
  virtual ~DriveMetrics() = default;
  // At an update: the outputs and the events the update emitted.
  virtual void OnTick(const double* y, const sim::Event* events, std::size_t event_count) {
    (void)y;
    (void)events;
    (void)event_count;
  }
  // `energy` plus the energy the joints store at outputs y [J].
  virtual double AddStoredEnergy(double energy, const double* y) const {
    (void)y;
    return energy;
  }
  // Appends the drive's run metrics, in its declared columns' order.
  virtual void AppendRunMetrics(std::vector<double>& run) const { (void)run; }
};

}  // namespace aquasim::hexapod
