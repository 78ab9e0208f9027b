// The default step-end handling of guards (see continuous_system.h).
#include "integrators/continuous_system.h"

#include "integrators/integrator.h"

namespace aquasim::integrators {

void ContinuousSystem::AtStepEnd(double t_start, double t, const Eigen::VectorXd& before,
                                 Eigen::VectorXd& after, RootHandler& roots) {
  const std::vector<Guard*>& guards = Guards();
  if (guards.empty()) return;
  // Every guard on both states first: an action changes the mode, which
  // the other guards' values at these states must not see.
  constexpr std::size_t kFew = 32;
  double few_start[kFew], few_end[kFew];
  std::vector<double> many_start, many_end;
  if (guards.size() > kFew) {
    many_start.resize(guards.size());
    many_end.resize(guards.size());
  }
  double* at_start = guards.size() > kFew ? many_start.data() : few_start;
  double* at_end = guards.size() > kFew ? many_end.data() : few_end;
  for (std::size_t i = 0; i < guards.size(); ++i) {
    at_start[i] = guards[i]->Value(guards[i]->depends_on_time() ? t_start : t, before);
  }
  for (std::size_t i = 0; i < guards.size(); ++i) at_end[i] = guards[i]->Value(t, after);
  std::vector<int> fired;  // (allocated only when a guard crossed)
  for (std::size_t i = 0; i < guards.size(); ++i) {
    if (Crossed(guards[i]->crossing(), at_start[i], at_end[i])) {
      fired.push_back(static_cast<int>(i));
    }
  }
  if (!fired.empty()) roots.OnRoots(*this, t, after, fired);
}

}  // namespace aquasim::integrators
