// What an integrator sees of a model: the continuous dynamics under the
// model's current (held) discrete mode and controller outputs.
#pragma once

#include <Eigen/Core>

namespace aquasim::integrators {

class ContinuousSystem {
 public:
  virtual ~ContinuousSystem() = default;
  virtual int StateSize() const = 0;
  // ẋ = f(t, x) with the mode and the controller's outputs held.
  virtual void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const = 0;
  // A model whose listing defines its own fixed-step update order (the
  // hexapod's semi-implicit update_aquarobot) does one step of length h here
  // and returns true; others return false and get x ← x + h·f(t, x).
  virtual bool FixedStep(double t, double h, Eigen::VectorXd& x) const {
    (void)t;
    (void)h;
    (void)x;
    return false;
  }
  // Guards for variable-step integrators: functions whose sign change is an
  // event (the joint actuator's ω = 0 for stick/slip). At a located root,
  // OnGuard switches the mode (it may change x) and returns whether anything
  // changed, so the integrator restarts there.
  virtual int GuardCount() const { return 0; }
  virtual void Guards(double t, const Eigen::VectorXd& x, double* g) const {
    (void)t;
    (void)x;
    (void)g;
  }
  virtual bool OnGuard(int guard, double t, Eigen::VectorXd& x) {
    (void)guard;
    (void)t;
    (void)x;
    return false;
  }
  // Guard handling after one fixed explicit step from `before` to `after`,
  // the way the thesis listings apply it (e.g. the stick rule).
  virtual void AfterFixedStep(const Eigen::VectorXd& before, Eigen::VectorXd& after) {
    (void)before;
    (void)after;
  }
};

}  // namespace aquasim::integrators
