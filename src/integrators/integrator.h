// The integrator interface: advance a continuous system over one control
// interval [t0, t1] with its mode held. Euler now; CVODE plugs in here.
#pragma once

#include <cstdint>
#include <string>

#include "integrators/continuous_system.h"

namespace aquasim::integrators {

// Per-run solver statistics, stored in the results file's run table.
struct IntegratorStats {
  std::uint64_t steps = 0;
  std::uint64_t rhs_evaluations = 0;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  virtual void Advance(const ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
                       IntegratorStats& stats) = 0;
};

}  // namespace aquasim::integrators
