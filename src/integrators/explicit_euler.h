// Fixed-step explicit Euler with k substeps per control interval, the
// scheme of the listing's `run-motor` (Appendix A): x ← x + h·f(t, x), i.e.
// θ += ω·h with the old ω, then ω += ω̇·h; after each step the system's
// step-end handling (its listing's rule, or its guards' crossings).
// `integrator: {type: euler}` is each model's own fixed-step scheme: this
// one, or the semi-implicit update of a model that asks for it
// (semi_implicit_euler.h: the hexapod with held leg forces).
#pragma once

#include <memory>

#include "integrators/integrator.h"

namespace aquasim::integrators {

struct EulerConfig {
  static constexpr const char* kType = "euler";
  static constexpr const char* kDoc =
      "fixed-step explicit Euler (the listings' scheme), `substeps` steps "
      "per control period";
  int substeps = 1;

  template <class A>
  void Visit(A& a) {
    a.Integer("substeps", substeps,
              {.doc = "Euler steps per control period (dt = T_c/substeps); "
                      "1 is the thesis's scheme",
               .min = 1,
               .max = 1000000});
  }
  // The system's own fixed-step scheme with `substeps` steps a period.
  std::unique_ptr<Integrator> Build(ContinuousSystem& system) const {
    return system.MakeFixedStepIntegrator(substeps);
  }
};

class ExplicitEuler final : public Integrator {
 public:
  explicit ExplicitEuler(int substeps) : substeps_(substeps) {}
  void Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
               IntegratorStats& stats, bool rhs_changed) override;

 private:
  int substeps_;
  Eigen::VectorXd xdot_;
  Eigen::VectorXd before_;
};

}  // namespace aquasim::integrators
