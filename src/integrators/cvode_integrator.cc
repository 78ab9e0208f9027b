// CVODE integrator (see cvode_integrator.h). SUNDIALS 6 API.
#include "integrators/cvode_integrator.h"

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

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
  SUNMatrix matrix = nullptr;
  SUNLinearSolver linear = nullptr;
  void* memory = nullptr;
  ContinuousSystem* system = nullptr;
  Eigen::VectorXd x, xdot;  // copies for the system's Eigen interface
  int size = 0;
  int guards = 0;
  std::vector<int> roots;

  ~Solver() {
    if (memory != nullptr) CVodeFree(&memory);
    if (linear != nullptr) SUNLinSolFree(linear);
    if (matrix != nullptr) SUNMatDestroy(matrix);
    if (y != nullptr) N_VDestroy(y);
    if (context != nullptr) SUNContext_Free(&context);
  }

  static int Rhs(sunrealtype t, N_Vector y, N_Vector ydot, void* data) {
    auto* solver = static_cast<Solver*>(data);
    const double* in = N_VGetArrayPointer(y);
    for (int i = 0; i < solver->size; ++i) solver->x[i] = in[i];
    solver->system->Derivatives(t, solver->x, solver->xdot);
    double* out = N_VGetArrayPointer(ydot);
    for (int i = 0; i < solver->size; ++i) {
      if (!std::isfinite(solver->xdot[i])) return 1;  // recoverable: CVODE retries smaller
      out[i] = solver->xdot[i];
    }
    return 0;
  }

  static int Roots(sunrealtype t, N_Vector y, sunrealtype* g, void* data) {
    auto* solver = static_cast<Solver*>(data);
    const double* in = N_VGetArrayPointer(y);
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
    s.memory =
        CVodeCreate(config_.method == CvodeConfig::Method::kBdf ? CV_BDF : CV_ADAMS, s.context);
    if (s.y == nullptr || s.memory == nullptr) throw IntegrationFailure("CVODE: out of memory");
    std::copy(x.data(), x.data() + n, N_VGetArrayPointer(s.y));
    Check(CVodeInit(s.memory, &Solver::Rhs, t0, s.y), "CVodeInit");
    Check(CVodeSetErrHandlerFn(s.memory, &SilentErrors, nullptr), "CVodeSetErrHandlerFn");
    Check(CVodeSetUserData(s.memory, &s), "CVodeSetUserData");
    Check(CVodeSStolerances(s.memory, config_.rtol, config_.atol), "CVodeSStolerances");
    s.matrix = SUNDenseMatrix(n, n, s.context);
    s.linear = SUNLinSol_Dense(s.y, s.matrix, s.context);
    Check(CVodeSetLinearSolver(s.memory, s.linear, s.matrix), "CVodeSetLinearSolver");
    Check(CVodeSetMaxNumSteps(s.memory, config_.max_steps), "CVodeSetMaxNumSteps");
    if (config_.max_step > 0) Check(CVodeSetMaxStep(s.memory, config_.max_step), "CVodeSetMaxStep");
    if (s.guards > 0) Check(CVodeRootInit(s.memory, s.guards, &Solver::Roots), "CVodeRootInit");
  }
  Solver& s = *solver_;
  s.system = &system;

  // Each control interval starts afresh from the state at the tick.
  const auto restart = [&](double t) {
    std::copy(x.data(), x.data() + n, N_VGetArrayPointer(s.y));
    Check(CVodeReInit(s.memory, t, s.y), "CVodeReInit");
    ++stats.restarts;
  };
  const auto collect = [&] {
    long steps = 0, rhs = 0, jac = 0, err = 0, nonlinear = 0, ls_rhs = 0;
    CVodeGetNumSteps(s.memory, &steps);
    CVodeGetNumRhsEvals(s.memory, &rhs);
    CVodeGetNumLinRhsEvals(s.memory, &ls_rhs);
    CVodeGetNumJacEvals(s.memory, &jac);
    CVodeGetNumErrTestFails(s.memory, &err);
    CVodeGetNumNonlinSolvConvFails(s.memory, &nonlinear);
    stats.steps += static_cast<std::uint64_t>(steps);
    stats.rhs_evaluations += static_cast<std::uint64_t>(rhs + ls_rhs);
    stats.jacobian_evaluations += static_cast<std::uint64_t>(jac);
    stats.error_test_failures += static_cast<std::uint64_t>(err);
    stats.nonlinear_failures += static_cast<std::uint64_t>(nonlinear);
  };

  restart(t0);
  Check(CVodeSetStopTime(s.memory, t1), "CVodeSetStopTime");
  double t = t0;
  while (t < t1) {
    const int flag = CVode(s.memory, t1, s.y, &t, CV_NORMAL);
    if (flag < 0) {
      collect();
      char where[64];
      std::snprintf(where, sizeof(where), " at t = %.9g s", t);
      throw IntegrationFailure("CVODE: " + FlagName(flag) + where);
    }
    const double* y = N_VGetArrayPointer(s.y);
    std::copy(y, y + n, x.data());
    if (flag == CV_ROOT_RETURN) {
      ++stats.root_events;
      CVodeGetRootInfo(s.memory, s.roots.data());
      bool changed = false;
      for (int g = 0; g < s.guards; ++g) {
        if (s.roots[static_cast<std::size_t>(g)] != 0) changed = system.OnGuard(g, t, x) || changed;
      }
      if (changed) {
        collect();
        restart(t);
        Check(CVodeSetStopTime(s.memory, t1), "CVodeSetStopTime");
      }
    }
  }
  collect();
}

}  // namespace aquasim::integrators
