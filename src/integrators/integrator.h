// The integrator interface: advance a continuous system over one control
// interval [t0, t1]. The stepping schemes: explicit Euler (explicit_euler.h),
// the listing's semi-implicit update (semi_implicit_euler.h) and SUNDIALS
// CVODE (cvode_integrator.h).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

#include "integrators/continuous_system.h"

namespace aquasim::integrators {

// Per-run solver statistics, stored in the results file's run table.
struct IntegratorStats {
  std::uint64_t steps = 0;
  std::uint64_t rhs_evaluations = 0;
  std::uint64_t jacobian_evaluations = 0;
  std::uint64_t error_test_failures = 0;
  std::uint64_t nonlinear_failures = 0;
  std::uint64_t root_events = 0;
  std::uint64_t restarts = 0;
};

// The integrator could not continue; the message names the solver's flag.
class IntegrationFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // From x(t0) to x(t1). `rhs_changed`: the control tick at t0 changed the
  // right-hand side (its held inputs or the mode), so a solver that carries
  // history from the last interval must start afresh.
  virtual void Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
                       IntegratorStats& stats, bool rhs_changed) = 0;
};

}  // namespace aquasim::integrators
