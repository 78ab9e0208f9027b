// Fixed-step explicit Euler with k substeps per control interval, the
// scheme of the listing's `run-motor` (Appendix A): x ← x + h·f(t, x), i.e.
// θ += ω·h with the old ω, then ω += ω̇·h; after each step the system's
// step-end handling (its listing's rule, or its guards' crossings).
// `integrator: {type: euler}` is each model's own fixed-step scheme: the
// semi-implicit update where the model's state has a mechanical partition
// (semi_implicit_euler.h: the hexapod with held leg forces, as its listing
// stepped), this one otherwise; `explicit_euler` and `semi_implicit_euler`
// name one of them for any model that has what it needs.
#pragma once

#include <memory>

#include "integrators/integrator.h"
#include "integrators/semi_implicit_euler.h"

namespace aquasim::integrators {

struct EulerConfig : FixedSteps {
  static constexpr const char* kType = "euler";
  static constexpr const char* kDoc =
      "the model's own fixed-step scheme, as its listing stepped (semi-implicit Euler for the "
      "hexapod with held leg forces, explicit Euler otherwise), `substeps` steps per "
      "control period";
  template <class A>
  void Visit(A& a) {
    VisitSubsteps(a,
                  "Euler steps per control period (dt = T_c/substeps); 1 is the thesis's scheme");
  }
  // The system's own fixed-step scheme with `substeps` steps a period.
  std::unique_ptr<Integrator> Build(ContinuousSystem& system) const;
};

// Explicit Euler named as such, for any model (the hexapod with held leg
// forces too: x ← x + h·f with the forces held, velocities and
// configuration from the same old state).
struct ExplicitEulerConfig : FixedSteps {
  static constexpr const char* kType = "explicit_euler";
  static constexpr const char* kDoc =
      "fixed-step explicit Euler for any model, `substeps` steps per control period";
  int substeps = 1;

  template <class A>
  void Visit(A& a) {
    a.Integer(
        "substeps", substeps,
        {.doc = "Euler steps per control period (dt = T_c/substeps)", .min = 1, .max = 1000000});
  }
  std::unique_ptr<Integrator> Build(ContinuousSystem& system) const;
};

class ExplicitEuler final : public Integrator {
 public:
  explicit ExplicitEuler(int substeps) : substeps_(substeps) {}
  using Integrator::Advance;
  void Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
               IntegratorStats& stats, bool rhs_changed, RootHandler& roots) override;

 private:
  int substeps_;
  Eigen::VectorXd xdot_;
  Eigen::VectorXd before_;
};

}  // namespace aquasim::integrators
