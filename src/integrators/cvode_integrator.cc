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
#include <utility>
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
  std::vector<Guard*> guards;  // the system's, fixed for the run
  Eigen::VectorXd x, xdot;     // copies for the system's Eigen interface
  std::string problem;         // why the last evaluation could not be done
  int size = 0;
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
    solver->problem = std::move(solver->system->Derivatives(t, solver->x, solver->xdot).problem);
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
    for (std::size_t k = 0; k < solver->guards.size(); ++k) {
      g[k] = solver->guards[k]->Value(t, solver->x);
    }
    return 0;
  }

  // Creates the SUNDIALS objects for `system`, starting from x at t0.
  void Create(ContinuousSystem& system, const CvodeConfig& config, double t0,
              const Eigen::VectorXd& x);
  // Adds CVODE's counters since the last call to the run's statistics.
  void Collect(IntegratorStats& stats);
  // A fresh start from x at t (the right-hand side jumped there); a held
  // system stops exactly at t1.
  void Restart(double t, const Eigen::VectorXd& x, bool held, double t1, IntegratorStats& stats);
  [[noreturn]] void Fail(int flag, double t, IntegratorStats& stats);
  // The located roots' guards act at t (x there); whether anything changed.
  bool OnRoots(double t, Eigen::VectorXd& x, IntegratorStats& stats, RootHandler& handler);
  void AdvanceHeld(double t0, double t1, Eigen::VectorXd& x, IntegratorStats& stats, bool continues,
                   RootHandler& handler);
  void AdvanceContinuous(double t0, double t1, Eigen::VectorXd& x, IntegratorStats& stats,
                         bool continues, RootHandler& handler);
};

CvodeIntegrator::CvodeIntegrator(const CvodeConfig& config) : config_(config) {}

std::unique_ptr<Integrator> MakeCvodeIntegrator(const CvodeConfig& config) {
  return std::make_unique<CvodeIntegrator>(config);
}
CvodeIntegrator::~CvodeIntegrator() = default;

namespace {

void Check(int flag, const char* call) {
  if (flag < 0) {
    throw IntegrationFailure(std::string("CVODE ") + call + " failed: " + FlagName(flag));
  }
}

}  // namespace

void CvodeIntegrator::Solver::Create(ContinuousSystem& system, const CvodeConfig& config, double t0,
                                     const Eigen::VectorXd& x) {
  const int n = static_cast<int>(x.size());
  size = n;
  guards = system.Guards();
  this->x.resize(n);
  xdot.resize(n);
  roots.resize(guards.size());
  if (SUNContext_Create(nullptr, &context) != 0) {
    throw IntegrationFailure("CVODE: SUNContext_Create failed");
  }
  y = N_VNew_Serial(n, context);
  // Fused vector operations (one call instead of several for CVODE's
  // linear combinations), done by kernels for short vectors
  // (small_vector_ops.h: a 2-state run 20 % fewer instructions, 29 %
  // less time than with the serial vector's own).
  if (y != nullptr) {
    N_VEnableFusedOps_Serial(y, SUNTRUE);
    UseSmallVectorOps(y);
  }
  abstol = N_VNew_Serial(n, context);
  memory = CVodeCreate(config.method == CvodeConfig::Method::kBdf ? CV_BDF : CV_ADAMS, context);
  if (y == nullptr || abstol == nullptr || memory == nullptr) {
    throw IntegrationFailure("CVODE: out of memory");
  }
  std::copy(x.data(), x.data() + n, NV_DATA_S(y));
  Check(CVodeInit(memory, &Solver::Rhs, t0, y), "CVodeInit");
  Check(CVodeSetErrHandlerFn(memory, &SilentErrors, nullptr), "CVodeSetErrHandlerFn");
  Check(CVodeSetUserData(memory, this), "CVodeSetUserData");
  // Absolute tolerances per component, by the quantity each is.
  const std::vector<StateComponent> components = system.StateComponents();
  double* tolerances = NV_DATA_S(abstol);
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    tolerances[i] = k < components.size()
                        ? config.atol_by_quantity.For(components[k].quantity, config.atol)
                        : config.atol;
  }
  Check(CVodeSVtolerances(memory, config.rtol, abstol), "CVodeSVtolerances");
  if (config.nonlinear_solver == CvodeConfig::NonlinearSolver::kFixedPoint) {
    nonlinear = SUNNonlinSol_FixedPoint(y, 0, context);
    if (nonlinear == nullptr) throw IntegrationFailure("CVODE: out of memory");
    Check(CVodeSetNonlinearSolver(memory, nonlinear), "CVodeSetNonlinearSolver");
  } else {
    matrix = SUNDenseMatrix(n, n, context);
    linear = SUNLinSol_Dense(y, matrix, context);
    Check(CVodeSetLinearSolver(memory, linear, matrix), "CVodeSetLinearSolver");
  }
  Check(CVodeSetMaxNumSteps(memory, config.max_steps), "CVodeSetMaxNumSteps");
  if (config.max_step > 0) Check(CVodeSetMaxStep(memory, config.max_step), "CVodeSetMaxStep");
  if (!guards.empty()) {
    const int count = static_cast<int>(guards.size());
    Check(CVodeRootInit(memory, count, &Solver::Roots), "CVodeRootInit");
    std::vector<int> directions;
    for (const Guard* guard : guards) directions.push_back(static_cast<int>(guard->crossing()));
    Check(CVodeSetRootDirection(memory, directions.data()), "CVodeSetRootDirection");
  }
}

void CvodeIntegrator::Solver::Collect(IntegratorStats& stats) {
  long steps = 0, rhs = 0, jac = 0, err = 0, failures = 0, ls_rhs = 0;
  CVodeGetNumSteps(memory, &steps);
  CVodeGetNumRhsEvals(memory, &rhs);
  CVodeGetNumLinRhsEvals(memory, &ls_rhs);
  CVodeGetNumJacEvals(memory, &jac);
  CVodeGetNumErrTestFails(memory, &err);
  CVodeGetNumNonlinSolvConvFails(memory, &failures);
  const IntegratorStats now{static_cast<std::uint64_t>(steps),
                            static_cast<std::uint64_t>(rhs + ls_rhs),
                            static_cast<std::uint64_t>(jac),
                            static_cast<std::uint64_t>(err),
                            static_cast<std::uint64_t>(failures),
                            0,
                            0};
  stats.steps += now.steps - counted.steps;
  stats.rhs_evaluations += now.rhs_evaluations - counted.rhs_evaluations;
  stats.jacobian_evaluations += now.jacobian_evaluations - counted.jacobian_evaluations;
  stats.error_test_failures += now.error_test_failures - counted.error_test_failures;
  stats.nonlinear_failures += now.nonlinear_failures - counted.nonlinear_failures;
  counted = now;
}

void CvodeIntegrator::Solver::Restart(double t, const Eigen::VectorXd& state, bool held, double t1,
                                      IntegratorStats& stats) {
  Collect(stats);
  std::copy(state.data(), state.data() + size, NV_DATA_S(y));
  Check(CVodeReInit(memory, t, y), "CVodeReInit");
  counted = IntegratorStats{};
  if (held) Check(CVodeSetStopTime(memory, t1), "CVodeSetStopTime");
  ++stats.restarts;
}

void CvodeIntegrator::Solver::Fail(int flag, double t, IntegratorStats& stats) {
  Collect(stats);
  continuing = false;
  char where[64];
  std::snprintf(where, sizeof(where), " at t = %.9g s", t);
  std::string message = "CVODE: " + FlagName(flag) + where;
  if (!problem.empty()) message += " (" + problem + ")";
  throw IntegrationFailure(message);
}

bool CvodeIntegrator::Solver::OnRoots(double t, Eigen::VectorXd& state, IntegratorStats& stats,
                                      RootHandler& handler) {
  ++stats.root_events;
  CVodeGetRootInfo(memory, roots.data());
  std::vector<int> fired;
  for (std::size_t g = 0; g < guards.size(); ++g) {
    if (roots[g] != 0) fired.push_back(static_cast<int>(g));
  }
  return handler.OnRoots(*system, t, state, fired);
}

void CvodeIntegrator::Solver::AdvanceHeld(double t0, double t1, Eigen::VectorXd& state,
                                          IntegratorStats& stats, bool continues,
                                          RootHandler& handler) {
  // Afresh at a tick that changed the right-hand side, else on from the
  // last tick (in the solver's own steps); stopping exactly at the next.
  if (continues) {
    Check(CVodeSetStopTime(memory, t1), "CVodeSetStopTime");
  } else {
    Restart(t0, state, true, t1, stats);
  }
  double t = t0;
  while (t < t1) {
    const int flag = CVode(memory, t1, y, &t, CV_NORMAL);
    if (flag < 0) Fail(flag, t, stats);
    const double* values = NV_DATA_S(y);
    std::copy(values, values + size, state.data());
    if (flag == CV_ROOT_RETURN && OnRoots(t, state, stats, handler)) {
      Restart(t, state, true, t1, stats);
    }
  }
  Collect(stats);
}

void CvodeIntegrator::Solver::AdvanceContinuous(double t0, double t1, Eigen::VectorXd& state,
                                                IntegratorStats& stats, bool continues,
                                                RootHandler& handler) {
  // Step by step through the ticks, interpolating x(t1) in the step that
  // covers it (roots are located over each whole step).
  if (!continues) {
    Restart(t0, state, false, t1, stats);
    reached = t0;
    root_pending = false;
  }
  bool stepped = !continues;  // whether CVODE's counters moved in this call
  while (true) {
    if (root_pending && root_time <= t1) {
      root_pending = false;
      state = root_state;
      if (OnRoots(root_time, state, stats, handler)) {
        Restart(root_time, state, false, t1, stats);
        reached = root_time;
      }
      continue;
    }
    if (root_pending || reached >= t1) {
      if (reached != t1 || root_pending) Check(CVodeGetDky(memory, t1, 0, y), "CVodeGetDky");
      std::copy(NV_DATA_S(y), NV_DATA_S(y) + size, state.data());
      break;
    }
    double t = reached;
    stepped = true;
    const int flag = CVode(memory, t1, y, &t, CV_ONE_STEP);
    if (flag < 0) Fail(flag, t, stats);
    reached = t;
    if (flag == CV_ROOT_RETURN) {
      root_pending = true;
      root_time = t;
      root_state.resize(size);
      std::copy(NV_DATA_S(y), NV_DATA_S(y) + size, root_state.data());
      CVodeGetCurrentTime(memory, &reached);
    }
  }
  // Most ticks of a continuous system only interpolate: nothing to count.
  if (stepped) Collect(stats);
}

void CvodeIntegrator::Advance(ContinuousSystem& system, double t0, double t1, Eigen::VectorXd& x,
                              IntegratorStats& stats, bool rhs_changed, RootHandler& roots) {
  // First use: build the solver for this system.
  if (!solver_) {
    solver_ = std::make_unique<Solver>();
    solver_->Create(system, config_, t0, x);
  }
  Solver& s = *solver_;
  s.system = &system;
  const int n = static_cast<int>(x.size());
  // Whether the solver can go on from where the last call ended: the tick
  // did not change the right-hand side and the caller did not move the
  // state since (a projection).
  const bool continues = s.continuing && !rhs_changed && s.last_time == t0 &&
                         s.last_state.size() == n &&
                         std::equal(x.data(), x.data() + n, s.last_state.data());
  if (system.HeldOverIntervals()) {
    s.AdvanceHeld(t0, t1, x, stats, continues, roots);
  } else {
    s.AdvanceContinuous(t0, t1, x, stats, continues, roots);
  }
  s.continuing = true;
  s.last_time = t1;
  s.last_state = x;
}

}  // namespace aquasim::integrators
