// Explicit Euler over one control interval (see explicit_euler.h).
#include "integrators/explicit_euler.h"

namespace aquasim::integrators {

void ExplicitEuler::Advance(const ContinuousSystem& system, double t0, double t1,
                            Eigen::VectorXd& x, IntegratorStats& stats) {
  const double h = (t1 - t0) / substeps_;
  xdot_.resize(x.size());
  for (int i = 0; i < substeps_; ++i) {
    // Substep times from the interval start, not by accumulation.
    const double t = t0 + i * h;
    system.Derivatives(t, x, xdot_);
    before_ = x;
    x += h * xdot_;
    system.AfterFixedStep(before_, x);
  }
  stats.steps += static_cast<std::uint64_t>(substeps_);
  stats.rhs_evaluations += static_cast<std::uint64_t>(substeps_);
}

}  // namespace aquasim::integrators
