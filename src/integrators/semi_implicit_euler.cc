// Semi-implicit Euler, the listing's update order (see semi_implicit_euler.h).
#include "integrators/semi_implicit_euler.h"

namespace aquasim::integrators {

std::unique_ptr<Integrator> SemiImplicitEulerConfig::Build(ContinuousSystem& system) const {
  MechanicalSystem* mechanical = system.Mechanical();
  if (mechanical == nullptr) {
    throw std::logic_error("semi_implicit_euler on a system without a mechanical partition");
  }
  return std::make_unique<SemiImplicitEuler>(*mechanical, substeps);
}

SemiImplicitEuler::SemiImplicitEuler(MechanicalSystem& system, int substeps)
    : mechanical_(system), substeps_(substeps), rates_(system.VelocityCount()) {}

void SemiImplicitEuler::Advance(ContinuousSystem&, double t0, double t1, Eigen::VectorXd& x,
                                IntegratorStats& stats, bool, RootHandler&) {
  const double h = (t1 - t0) / substeps_;
  const int first = mechanical_.VelocityOffset();
  const int count = mechanical_.VelocityCount();
  for (int i = 0; i < substeps_; ++i) {
    // Substep times from the interval start, not by accumulation.
    mechanical_.VelocityRates(t0 + i * h, x, rates_.data());
    for (int k = 0; k < count; ++k) x[first + k] += h * rates_[k];
    mechanical_.MoveConfiguration(h, x);
  }
  stats.steps += static_cast<std::uint64_t>(substeps_);
  stats.rhs_evaluations += static_cast<std::uint64_t>(substeps_);
}

}  // namespace aquasim::integrators
