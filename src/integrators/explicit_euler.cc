// Explicit Euler over one control interval (see explicit_euler.h).
#include "integrators/explicit_euler.h"

namespace aquasim::integrators {

std::unique_ptr<Integrator> EulerConfig::Build(ContinuousSystem& system) const {
  if (MechanicalSystem* mechanical = system.Mechanical()) {
    return std::make_unique<SemiImplicitEuler>(*mechanical, substeps);
  }
  return std::make_unique<ExplicitEuler>(substeps);
}

std::unique_ptr<Integrator> ExplicitEulerConfig::Build(ContinuousSystem&) const {
  return std::make_unique<ExplicitEuler>(substeps);
}

void ExplicitEuler::Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
                            IntegratorStats& stats, bool, RootHandler& roots) {
  const double h = (t1 - t0) / substeps_;
  const Eigen::Index n = x.size();
  if (xdot_.size() != n) {
    xdot_.resize(n);
    before_.resize(n);
  }
  // Distinct buffers (restrict): no aliasing checks in the hot loop.
  double* __restrict state = x.data();
  const double* __restrict rate = xdot_.data();
  double* __restrict before = before_.data();
  for (int i = 0; i < substeps_; ++i) {
    // Substep times from the interval start, not by accumulation.
    const double t = t0 + i * h;
    system.Derivatives(t, x, xdot_);
    // x ← x + h·ẋ on raw storage: the states are few, the loop is hot.
    for (Eigen::Index j = 0; j < n; ++j) {
      before[j] = state[j];
      state[j] += h * rate[j];
    }
    system.AtStepEnd(t, t + h, before_, x, roots);
  }
  stats.steps += static_cast<std::uint64_t>(substeps_);
  stats.rhs_evaluations += static_cast<std::uint64_t>(substeps_);
}

}  // namespace aquasim::integrators
