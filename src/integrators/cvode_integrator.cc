// CVODE integrator (see cvode_integrator.h). SUNDIALS 6 API.
#include "integrators/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "integrators/small_vector_ops.h"

namespace aquasim::integrators {
namespace {

// The solver's own name for a return flag ("CV_TOO_MUCH_WORK").
std::string FlagName(int flag) {
  char* name = CVodeGetReturnFlagName(flag);
  std::string text = name != nullptr ? name : std::to_string(flag);
  std::free(name);  // CVODE allocates it
  return text;
}

// CVODE's diagnostics become the run's status, not stderr noise.
void SilentErrors(int, const char*, const char*, char*, void*) {}

}  // namespace

struct CvodeIntegrator::Solver {
  SUNContext context = nullptr;
  N_Vector y = nullptr;
  N_Vector abstol = nullptr;
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear = nullptr;
  SUNNonlinearSolver nonlinear = nullptr;
  void* memory = nullptr;
  ContinuousSystem* system = nullptr;
  Eigen::VectorXd x, xdot;  // copies for the system's Eigen interface
  int size = 0;
  int guards = 0;
  std::vector<int> roots;
  // Continuous systems: where the last call ended, to continue from there;
  // how far the solver's steps reach (its dense output covers the last
  // step); a root located beyond the last call's end, not yet handled.
  bool continuing = false;
  double last_time = 0.0;
  Eigen::VectorXd last_state;
  double reached = 0.0;
  bool root_pending = false;
  double root_time = 0.0;
  Eigen::VectorXd root_state;
  // Counters already added to the run's statistics since the last restart
  // (CVodeReInit zeroes CVODE's own).
  IntegratorStats counted;

  ~Solver() {
    if (memory != nullptr) CVodeFree(&memory);
    if (linear != nullptr) SUNLinSolFree(linear);
    if (nonlinear != nullptr) SUNNonlinSolFree(nonlinear);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (abstol != nullptr) N_VDestroy(abstol);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }

  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* solver = static_cast<Solver*>(data);
    const double* in = NV_DATA_S(y);
    for (int i = 0; i < solver->size; ++i) solver->x[i] = in[i];
    solver->system->Derivatives(t, solver->x, solver->xdot);
    double* out = NV_DATA_S(ydot);
    for (int i = 0; i < solver->size; ++i) {
      if (!std::isfinite(solver->xdot[i])) return 1;  // recoverable: CVODE retries smaller
      out[i] = solver->xdot[i];
    }
    return 0;
  }

  static int Roots(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
    auto* solver = static_cast<Solver*>(data);
    const double* in = NV_DATA_S(y);
    for (int i = 0; i < solver->size; ++i) solver->x[i] = in[i];
    solver->system->Guards(t, solver->x, g);
    return 0;
  }
};

CvodeIntegrator::CvodeIntegrator(const CvodeConfig& config) : config_(config) {}
CvodeIntegrator::~CvodeIntegrator() = default;

namespace {

void Check(int flag, const char* call) {
  if (flag < 0) {
    throw IntegrationFailure(std::string("CVODE ") + call + " failed: " + FlagName(flag));
  }
}

}  // namespace

void CvodeIntegrator::Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
                              IntegratorStats& stats) {
  const int n = static_cast<int>(x.size());
  // First use: build the solver for this system.
  if (!solver_) {
    solver_ = std::make_unique<Solver>();
    Solver& s = *solver_;
    s.size = n;
    s.guards = system.GuardCount();
    s.x.resize(n);
    s.xdot.resize(n);
    s.roots.resize(static_cast<std::size_t>(s.guards));
    if (SUNContext_Create(nullptr, &s.context) != 0) {
      throw IntegrationFailure("CVODE: SUNContext_Create failed");
    }
    s.y = N_VNew_Serial(n, s.context);
    // Fused vector operations (one call instead of several for CVODE's
    // linear combinations), done by kernels for short vectors
    // (small_vector_ops.h: a 2-state run 20 % fewer instructions, 29 %
    // less time than with the serial vector's own).
    if (s.y != nullptr) {
      N_VEnableFusedOps_Serial(s.y, SUNTRUE);
      UseSmallVectorOps(s.y);
    }
    s.abstol = N_VNew_Serial(n, s.context);
    s.memory =
        CVodeCreate(config_.method == CvodeConfig::Method::kBdf ? CV_BDF : CV_ADAMS, s.context);
    if (s.y == nullptr || s.abstol == nullptr || s.memory == nullptr) {
      throw IntegrationFailure("CVODE: out of memory");
    }
    std::copy(x.data(), x.data() + n, NV_DATA_S(s.y));
    Check(CVodeInit(s.memory, &Solver::Rhs, t0, s.y), "CVodeInit");
    Check(CVodeSetErrHandlerFn(s.memory, &SilentErrors, nullptr), "CVodeSetErrHandlerFn");
    Check(CVodeSetUserData(s.memory, &s), "CVodeSetUserData");
    // Absolute tolerances per component, by the quantity each is.
    const std::vector<StateQuantity> quantities = system.StateQuantities();
    double* abstol = NV_DATA_S(s.abstol);
    for (int i = 0; i < n; ++i) {
      const auto k = static_cast<std::size_t>(i);
      abstol[i] = k < quantities.size() ? config_.atol_by_quantity.For(quantities[k], config_.atol)
                                        : config_.atol;
    }
    Check(CVodeSVtolerances(s.memory, config_.rtol, s.abstol), "CVodeSVtolerances");
    if (config_.nonlinear_solver == CvodeConfig::NonlinearSolver::kFixedPoint) {
      s.nonlinear = SUNNonlinSol_FixedPoint(s.y, 0, s.context);
      if (s.nonlinear == nullptr) throw IntegrationFailure("CVODE: out of memory");
      Check(CVodeSetNonlinearSolver(s.memory, s.nonlinear), "CVodeSetNonlinearSolver");
    } else {
      s.matrix = SUNDenseMatrix(n, n, s.context);
      s.linear = SUNLinSol_Dense(s.y, s.matrix, s.context);
      Check(CVodeSetLinearSolver(s.memory, s.linear, s.matrix), "CVodeSetLinearSolver");
    }
    Check(CVodeSetMaxNumSteps(s.memory, config_.max_steps), "CVodeSetMaxNumSteps");
    if (config_.max_step > 0) Check(CVodeSetMaxStep(s.memory, config_.max_step), "CVodeSetMaxStep");
    if (s.guards > 0) {
      Check(CVodeRootInit(s.memory, s.guards, &Solver::Roots), "CVodeRootInit");
      std::vector<int> directions(static_cast<std::size_t>(s.guards), 0);
      system.GuardDirections(directions.data());
      Check(CVodeSetRootDirection(s.memory, directions.data()), "CVodeSetRootDirection");
    }
  }
  Solver& s = *solver_;
  s.system = &system;
  const bool held = system.HeldOverIntervals();

  // Adds CVODE's counters since the last call to the run's statistics.
  const auto collect = [&] {
    long steps = 0, rhs = 0, jac = 0, err = 0, nonlinear = 0, ls_rhs = 0;
    CVodeGetNumSteps(s.memory, &steps);
    CVodeGetNumRhsEvals(s.memory, &rhs);
    CVodeGetNumLinRhsEvals(s.memory, &ls_rhs);
    CVodeGetNumJacEvals(s.memory, &jac);
    CVodeGetNumErrTestFails(s.memory, &err);
    CVodeGetNumNonlinSolvConvFails(s.memory, &nonlinear);
    const IntegratorStats now{static_cast<std::uint64_t>(steps),
                              static_cast<std::uint64_t>(rhs + ls_rhs),
                              static_cast<std::uint64_t>(jac),
                              static_cast<std::uint64_t>(err),
                              static_cast<std::uint64_t>(nonlinear),
                              0,
                              0};
    stats.steps += now.steps - s.counted.steps;
    stats.rhs_evaluations += now.rhs_evaluations - s.counted.rhs_evaluations;
    stats.jacobian_evaluations += now.jacobian_evaluations - s.counted.jacobian_evaluations;
    stats.error_test_failures += now.error_test_failures - s.counted.error_test_failures;
    stats.nonlinear_failures += now.nonlinear_failures - s.counted.nonlinear_failures;
    s.counted = now;
  };
  // A fresh start from x at t: the right-hand side jumped there.
  const auto restart = [&](double t) {
    collect();
    std::copy(x.data(), x.data() + n, NV_DATA_S(s.y));
    Check(CVodeReInit(s.memory, t, s.y), "CVodeReInit");
    s.counted = IntegratorStats{};
    if (held) Check(CVodeSetStopTime(s.memory, t1), "CVodeSetStopTime");
    ++stats.restarts;
  };

  const auto fail = [&](int flag, double t) {
    collect();
    s.continuing = false;
    char where[64];
    std::snprintf(where, sizeof(where), " at t = %.9g s", t);
    std::string message = "CVODE: " + FlagName(flag) + where;
    const std::string problem = system.EvaluationProblem();
    if (!problem.empty()) message += " (" + problem + ")";
    throw IntegrationFailure(message);
  };
  // The located roots' guards switch the system's mode at t (x there).
  const auto on_roots = [&](double t) {
    ++stats.root_events;
    CVodeGetRootInfo(s.memory, s.roots.data());
    bool changed = false;
    for (int g = 0; g < s.guards; ++g) {
      if (s.roots[static_cast<std::size_t>(g)] != 0) changed = system.OnGuard(g, t, x) || changed;
    }
    return changed;
  };

  // Whether the solver can go on from where the last call ended: the
  // caller did not move the state since (a projection) and the system says
  // its right-hand side is the same function.
  const bool same_system = held ? !system.HeldInputsChanged() : !system.TakeRestartRequest();
  const bool continues = s.continuing && same_system && s.last_time == t0 &&
                         s.last_state.size() == n &&
                         std::equal(x.data(), x.data() + n, s.last_state.data());
  const auto remember = [&] {
    s.continuing = true;
    s.last_time = t1;
    s.last_state = x;
  };

  if (held) {
    // Afresh at a tick whose held inputs changed, else on from the last
    // tick (in the solver's own steps); stopping exactly at the next.
    if (continues) {
      Check(CVodeSetStopTime(s.memory, t1), "CVodeSetStopTime");
    } else {
      restart(t0);
    }
    double t = t0;
    while (t < t1) {
      const int flag = CVode(s.memory, t1, s.y, &t, CV_NORMAL);
      if (flag < 0) fail(flag, t);
      const double* y = NV_DATA_S(s.y);
      std::copy(y, y + n, x.data());
      if (flag == CV_ROOT_RETURN && on_roots(t)) restart(t);
    }
    collect();
    remember();
    return;
  }

  // Continuous: step by step through the ticks, interpolating x(t1) in the
  // step that covers it (roots are located over each whole step).
  if (!continues) {
    restart(t0);
    s.reached = t0;
    s.root_pending = false;
  }
  bool stepped = !continues;  // whether CVODE's counters moved in this call
  while (true) {
    if (s.root_pending && s.root_time <= t1) {
      s.root_pending = false;
      x = s.root_state;
      if (on_roots(s.root_time)) {
        restart(s.root_time);
        s.reached = s.root_time;
      }
      continue;
    }
    if (s.root_pending || s.reached >= t1) {
      if (s.reached == t1 && !s.root_pending) {
        std::copy(NV_DATA_S(s.y), NV_DATA_S(s.y) + n, x.data());
      } else {
        Check(CVodeGetDky(s.memory, t1, 0, s.y), "CVodeGetDky");
        std::copy(NV_DATA_S(s.y), NV_DATA_S(s.y) + n, x.data());
      }
      break;
    }
    double t = s.reached;
    stepped = true;
    const int flag = CVode(s.memory, t1, s.y, &t, CV_ONE_STEP);
    if (flag < 0) fail(flag, t);
    if (flag == CV_ROOT_RETURN) {
      s.root_pending = true;
      s.root_time = t;
      s.root_state.resize(n);
      std::copy(NV_DATA_S(s.y), NV_DATA_S(s.y) + n, s.root_state.data());
      double current = t;
      CVodeGetCurrentTime(s.memory, &current);
      s.reached = current;
    } else {
      s.reached = t;
    }
  }
  // Most ticks of a continuous system only interpolate: nothing to count.
  if (stepped) collect();
  remember();
}

}  // namespace aquasim::integrators
