// What an integrator sees of a model: the continuous dynamics under the
// model's current discrete mode and controller outputs, and its guards.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "integrators/guard.h"

namespace aquasim::integrators {

class Integrator;
class MechanicalSystem;
class RootHandler;

// The physical quantity a state component is, so that a variable-step
// integrator can give each its own absolute tolerance (SI units of each).
enum class StateQuantity { kAngle, kAngularSpeed, kLength, kSpeed, kAttitude, kOther };

// One component of the state: its name (for messages) and the quantity it
// is.
struct StateComponent {
  std::string name;
  StateQuantity quantity = StateQuantity::kOther;
};

// What one evaluation of the right-hand side gave: done, or why it could
// not be (e.g. a pinned foot out of reach), when the rates it wrote are
// non-finite and a variable-step integrator retries a smaller step.
struct Evaluation {
  std::string problem;  // empty: done
  bool done() const { return problem.empty(); }
};

class ContinuousSystem {
 public:
  virtual ~ContinuousSystem() = default;
  virtual int StateSize() const = 0;
  // ẋ = f(t, x) with the mode and the controller's outputs held, and
  // whether it could be evaluated. Not const: an evaluation may warm-start
  // a solver the model uses inside.
  virtual Evaluation Derivatives(double t, const Eigen::VectorXd& x, Eigen::VectorXd& xdot) = 0;
  // The state's components in order (empty: unnamed, kOther for all).
  virtual std::vector<StateComponent> StateComponents() const { return {}; }
  // Whether the right-hand side changes only at control ticks (a sampled
  // controller holding its outputs over each interval, true) or is a
  // continuous function of time and state through the ticks (an analog
  // controller, continuous contact forces, false). A variable-step
  // integrator stops at every tick in the first case and steps through the
  // ticks, interpolating there, in the second; in both it restarts at a
  // tick only where the tick changed the right-hand side
  // (sim::TickReport::rhs_changed).
  virtual bool HeldOverIntervals() const { return true; }
  // The system's guards, for root finding (owned by the system, the same
  // objects for the whole run).
  virtual const std::vector<Guard*>& Guards() {
    static const std::vector<Guard*> none;
    return none;
  }
  // What an explicit fixed step from `before` at t_start to `after` at t
  // does at its end: by default the guards that crossed are reported to
  // `roots` (which acts on them), in order, as a root finder would find
  // them — evaluated at t on both states, or, for guards that depend on
  // time themselves (Guard::depends_on_time), `before` at t_start. A model
  // whose listing has its own step-end rule (the joint actuator's stick
  // rule) applies it instead.
  virtual void AtStepEnd(double t_start, double t, const Eigen::VectorXd& before,
                         Eigen::VectorXd& after, RootHandler& roots);
  // The system's state partition, when it has one: its velocities apart
  // from its configuration, which moves with them (MechanicalSystem), what
  // the semi-implicit step needs (the hexapod with held leg forces); null:
  // a state of one kind.
  virtual MechanicalSystem* Mechanical() { return nullptr; }
};

}  // namespace aquasim::integrators
