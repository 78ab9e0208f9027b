// SUNDIALS CVODE behind the integrator interface: BDF (default) or Adams,
// a relative tolerance and absolute tolerances per state quantity (angle,
// speed, ...; one value for all by default), a maximum step and step count,
// a dense linear solver with difference-quotient Jacobians. Every SUNDIALS
// object is owned by RAII; each integrator (one per run) has its own
// SUNContext.
// Systems held over intervals (a sampled controller): a control interval
// starts afresh from the state at the tick (CVodeReInit) where the tick
// changed the right-hand side (sim::TickReport::rhs_changed), goes on from
// the last interval where it did not, and stops exactly at the next tick
// (CVodeSetStopTime). Continuous systems: the solver steps through the
// ticks and interpolates the state there (dense output); it restarts only
// at a located guard, where a tick changed the right-hand side, or when
// the caller changed the state between calls. The system's guards are
// root functions with their crossing directions: at a located root the
// guard acts and the solver restarts there if the right-hand side changed.
// A failed call throws IntegrationFailure naming the flag.
#pragma once

#include <memory>

#include "integrators/integrator.h"

namespace aquasim::integrators {

// Absolute tolerances by state quantity (0: the common `atol`).
struct AbsoluteTolerances {
  double angle = 0.0;          // [rad]
  double angular_speed = 0.0;  // [rad/s]
  double length = 0.0;         // [m]
  double speed = 0.0;          // [m/s]
  double attitude = 0.0;       // rotation matrix entries [1]

  template <class A>
  void Visit(A& a) {
    a.Number("angle", angle,
             {.doc = "angles: motor and joint positions (0: atol)",
              .unit = "rad",
              .min = 0.0,
              .max = 1e6});
    a.Number("angular_speed", angular_speed,
             {.doc = "angular speeds: motor speed, body rates (0: atol)",
              .unit = "rad/s",
              .min = 0.0,
              .max = 1e6});
    a.Number("length", length,
             {.doc = "positions: the body centre (0: atol)", .unit = "m", .min = 0.0, .max = 1e6});
    a.Number(
        "speed", speed,
        {.doc = "linear speeds: body velocity (0: atol)", .unit = "m/s", .min = 0.0, .max = 1e6});
    a.Number("attitude", attitude,
             {.doc = "entries of the attitude's rotation matrix (0: atol)",
              .unit = "1",
              .min = 0.0,
              .max = 1e6});
  }
  // The tolerance for `quantity`, `fallback` where none is set.
  double For(StateQuantity quantity, double fallback) const {
    double value = 0.0;
    switch (quantity) {
      case StateQuantity::kAngle:
        value = angle;
        break;
      case StateQuantity::kAngularSpeed:
        value = angular_speed;
        break;
      case StateQuantity::kLength:
        value = length;
        break;
      case StateQuantity::kSpeed:
        value = speed;
        break;
      case StateQuantity::kAttitude:
        value = attitude;
        break;
      case StateQuantity::kOther:
        break;
    }
    return value > 0.0 ? value : fallback;
  }
};

struct CvodeConfig;
std::unique_ptr<Integrator> MakeCvodeIntegrator(const CvodeConfig& config);

struct CvodeConfig {
  static constexpr const char* kType = "cvode";
  static constexpr const char* kDoc =
      "SUNDIALS CVODE, variable step and order, to the given tolerances";
  enum class Method { kBdf, kAdams };
  Method method = Method::kBdf;
  enum class NonlinearSolver { kNewton, kFixedPoint };
  NonlinearSolver nonlinear_solver = NonlinearSolver::kNewton;
  double rtol = 1e-6;
  double atol = 1e-9;
  AbsoluteTolerances atol_by_quantity;
  double max_step = 0.0;  // 0: no limit
  int max_steps = 100000;

  template <class A>
  void Visit(A& a) {
    a.Choice("method", method, {{Method::kBdf, "bdf"}, {Method::kAdams, "adams"}},
             {.doc = "linear multistep family: bdf (stiff problems) or adams (non-stiff)"});
    a.Choice("nonlinear_solver", nonlinear_solver,
             {{NonlinearSolver::kNewton, "newton"}, {NonlinearSolver::kFixedPoint, "fixed_point"}},
             {.doc = "newton: Newton iteration with the dense linear solver (any problem); "
                     "fixed_point: functional iteration, no Jacobian or linear solves "
                     "(non-stiff problems, usually with adams)"});
    a.Number("rtol", rtol, {.doc = "relative tolerance", .min = 1e-14, .max = 1.0});
    a.Number("atol", atol,
             {.doc = "absolute tolerance, every state component (SI units of each)",
              .min = 0.0,
              .max = 1e6,
              .min_exclusive = true});
    a.Section("atol_by_quantity", atol_by_quantity,
              {.doc = "absolute tolerances per kind of state component, where their scales "
                      "differ (each defaults to atol)"});
    a.Number("max_step", max_step,
             {.doc = "largest internal step (0: no limit)", .unit = "s", .min = 0.0, .max = 1e6});
    a.Integer("max_steps", max_steps,
              {.doc = "internal steps allowed per control interval before the run fails",
               .min = 1,
               .max = 100000000});
  }
  std::unique_ptr<Integrator> Build(ContinuousSystem&) const { return MakeCvodeIntegrator(*this); }
};

class CvodeIntegrator final : public Integrator {
 public:
  explicit CvodeIntegrator(const CvodeConfig& config);
  ~CvodeIntegrator() override;
  CvodeIntegrator(const CvodeIntegrator&) = delete;
  CvodeIntegrator& operator=(const CvodeIntegrator&) = delete;

  using Integrator::Advance;
  void Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
               IntegratorStats& stats, bool rhs_changed, RootHandler& roots) override;

 private:
  struct Solver;  // the SUNDIALS objects
  CvodeConfig config_;
  std::unique_ptr<Solver> solver_;
};

}  // namespace aquasim::integrators
