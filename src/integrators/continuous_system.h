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
  // Guard handling after one fixed explicit step from `before` to `after`,
  // the way the thesis listings apply it (e.g. the stick rule).
  virtual void AfterFixedStep(const Eigen::VectorXd& before, Eigen::VectorXd& after) const {
    (void)before;
    (void)after;
  }
};

}  // namespace aquasim::integrators
