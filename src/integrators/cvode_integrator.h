// SUNDIALS CVODE behind the integrator interface: BDF (default) or Adams,
// scalar relative and absolute tolerances, a maximum step and step count,
// a dense linear solver with difference-quotient Jacobians. Every SUNDIALS
// object is owned by RAII; each integrator (one per run) has its own
// SUNContext. Every control interval starts from the state at the tick
// (CVodeReInit: the held controller outputs change there) and stops exactly
// at the next tick (CVodeSetStopTime). The system's guards are root
// functions: at a located root the system switches its mode and the solver
// restarts there. A failed call throws IntegrationFailure naming the flag.
#pragma once

#include <memory>

#include "integrators/integrator.h"

namespace aquasim::integrators {

struct CvodeConfig {
  static constexpr const char* kType = "cvode";
  static constexpr const char* kDoc =
      "SUNDIALS CVODE, variable step and order, to the given tolerances";
  enum class Method { kBdf, kAdams };
  Method method = Method::kBdf;
  double rtol = 1e-6;
  double atol = 1e-9;
  double max_step = 0.0;  // 0: no limit
  int max_steps = 100000;

  template <class A>
  void Visit(A& a) {
    a.Choice("method", method, {{Method::kBdf, "bdf"}, {Method::kAdams, "adams"}},
             {.doc = "linear multistep family: bdf (stiff problems) or adams (non-stiff)"});
    a.Number("rtol", rtol, {.doc = "relative tolerance", .min = 1e-14, .max = 1.0});
    a.Number("atol", atol,
             {.doc = "absolute tolerance, every state component (SI units of each)",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
    a.Number("max_step", max_step,
             {.doc = "largest internal step (0: no limit)", .unit = "s", .min = 0.0, .max = 1e6});
    a.Integer("max_steps", max_steps,
              {.doc = "internal steps allowed per control interval before the run fails",
               .min = 1,
               .max = 100000000});
  }
};

class CvodeIntegrator final : public Integrator {
 public:
  explicit CvodeIntegrator(const CvodeConfig& config);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  void Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
               IntegratorStats& stats) override;

 private:
  struct Solver;  // the SUNDIALS objects
  CvodeConfig config_;
  std::unique_ptr<Solver> solver_;
};

}  // namespace aquasim::integrators
