// What an integrator sees of a model: the continuous dynamics under the
// model's current (held) discrete mode and controller outputs.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace aquasim::integrators {

// The physical quantity a state component is, so that a variable-step
// integrator can give each its own absolute tolerance (SI units of each).
enum class StateQuantity { kAngle, kAngularSpeed, kLength, kSpeed, kAttitude, kOther };

class ContinuousSystem {
 public:
  virtual ~ContinuousSystem() = default;
  virtual int StateSize() const = 0;
  // ẋ = f(t, x) with the mode and the controller's outputs held.
  virtual void Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) const = 0;
  // What each state component is (empty: kOther for all).
  virtual std::vector<StateQuantity> StateQuantities() const { return {}; }
  // Whether the right-hand side changes only at control ticks (a sampled
  // controller holding its outputs over each interval, true) or is a
  // continuous function of time and state through the ticks (an analog
  // controller, continuous contact forces, false). A variable-step
  // integrator stops at every tick in the first case (restarting where the
  // held values changed: HeldInputsChanged) and steps through the ticks,
  // interpolating there, in the second.
  virtual bool HeldOverIntervals() const { return true; }
  // For a continuous system: whether the mode changed outside a located
  // guard since the last call (at a control tick), so that a continuing
  // variable-step integrator must restart. Clears the request.
  virtual bool TakeRestartRequest() { return false; }
  // For a system held over intervals: whether what it holds (or its mode)
  // changed at the last control tick, so that a variable-step integrator
  // must restart there; if not, the right-hand side is the same function
  // and the solver may continue. Always true by default (a restart at
  // every tick is always correct).
  virtual bool HeldInputsChanged() const { return true; }
  // Why the last evaluation could not be done, if it could not (e.g. a
  // pinned foot out of reach); empty otherwise. Derivatives then returns
  // non-finite rates and a variable-step integrator retries a smaller step.
  virtual std::string EvaluationProblem() const { return {}; }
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
  // Crossing direction of each guard that counts: +1 increasing through 0,
  // −1 decreasing, 0 either (the default).
  virtual void GuardDirections(int* directions) const {
    for (int i = 0; i < GuardCount(); ++i) directions[i] = 0;
  }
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
  // Guard handling after one fixed explicit step from `before` to `after`
  // ending at time `t`, the way the thesis listings apply it (e.g. the stick
  // rule), and for guards a fixed-step integrator sees at step ends only.
  virtual void AfterFixedStep(double t, const Eigen::VectorXd& before, Eigen::VectorXd& after) {
    (void)t;
    (void)before;
    (void)after;
  }
};

}  // namespace aquasim::integrators
