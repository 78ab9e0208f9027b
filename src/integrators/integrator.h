// The integrator interface: advance a continuous system over one control
// interval [t0, t1]. The stepping schemes: explicit Euler (explicit_euler.h),
// the listing's semi-implicit update (semi_implicit_euler.h) and SUNDIALS
// CVODE (cvode_integrator.h).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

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

// Where an integrator reports the guards that crossed: it finds them (a
// located root, a step's end), the one who drives the run acts on them
// (sim::Simulate). `fired`: indices into the system's Guards(), ascending,
// of those that crossed at t, the state there x; the handler takes their
// actions (they may change x and the mode) and returns whether the
// right-hand side changed, so that the integrator restarts from there.
class RootHandler {
 public:
  virtual ~RootHandler() = default;
  virtual bool OnRoots(ContinuousSystem& system, double t, Eigen::VectorXd& x,
                       const std::vector<int>& fired) = 0;
};

// The handler that takes the fired guards' own actions, in order.
class GuardActions final : public RootHandler {
 public:
  bool OnRoots(ContinuousSystem& system, double t, Eigen::VectorXd& x,
               const std::vector<int>& fired) override {
    const std::vector<Guard*>& guards = system.Guards();
    bool changed = false;
    for (const int g : fired) changed = guards[static_cast<std::size_t>(g)]->Act(t, x) || changed;
    return changed;
  }
};

// The steps per control period of a fixed-step scheme (`substeps`), the
// key all three share.
struct FixedSteps {
  int substeps = 1;

  template <class A>
  void VisitSubsteps(A& a, const char* doc) {
    a.Integer("substeps", substeps, {.doc = doc, .min = 1, .max = 1000000});
  }
};

class Integrator {
 public:
  virtual ~Integrator() = default;
  // From x(t0) to x(t1). `rhs_changed`: the control tick at t0 changed the
  // right-hand side (its held inputs or the mode), so a solver that carries
  // history from the last interval must start afresh. Guards that cross on
  // the way are reported to `roots`, which acts on them.
  virtual void Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
                       IntegratorStats& stats, bool rhs_changed, RootHandler& roots) = 0;
  // The same, the guards taking their own actions (GuardActions).
  void Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
               IntegratorStats& stats, bool rhs_changed) {
    GuardActions actions;
    Advance(system, t0, t1, x, stats, rhs_changed, actions);
  }
};

}  // namespace aquasim::integrators
