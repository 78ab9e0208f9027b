// How the legs' ground forces enter the body's equations, a part behind
// this interface (docs/model.md "Hexapod, force schemes"): held over each
// update as in the listing (held_leg_forces.h), or continuous in the state
// with touchdown and release located in time (continuous_leg_forces.h). A
// scheme runs the updates (contact, the drive's controllers, the legs'
// outputs), gives the right-hand side, its guards, the fixed-step scheme
// `integrator: euler` means, and how tightly the attitude is projected.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "integrators/guard.h"
#include "integrators/integrator.h"
#include "sim/hybrid_model.h"

namespace aquasim::hexapod {

class ForceScheme {
 public:
  virtual ~ForceScheme() = default;
  virtual bool HeldOverIntervals() const = 0;
  // The update at time t (the model's control tick); it may change x (a
  // touchdown's impact with rotor inertia).
  virtual sim::TickReport Update(double t, Eigen::VectorXd& x, std::vector<sim::Event>& events) = 0;
  virtual integrators::Evaluation Derivatives(double t, const Eigen::VectorXd& x,
                                              Eigen::VectorXd& xdot) = 0;
  virtual const std::vector<integrators::Guard*>& Guards() = 0;
  // Its state partition for the semi-implicit step, if it has one.
  virtual integrators::MechanicalSystem* Mechanical() { return nullptr; }
  // The attitude's drift from a rotation beyond which it is projected back
  // after an interval (0: always; a projection restarts a variable-step
  // solver that steps through the ticks).
  virtual double ProjectionTolerance() const = 0;
  // The run's state was restored (HybridModel::RestoreState): anything the
  // scheme keeps from evaluations at the old state is stale.
  virtual void StateRestored() {}
};

}  // namespace aquasim::hexapod
