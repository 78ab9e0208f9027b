// The controller form of the joint actuator, a part (docs/model.md "Joint
// actuator"): the sampled digital controller of the listing
// (sampled_controller.h) or the continuous analog one
// (analog_controller.h). A controller drives the shared mechanics
// (joint_mechanics.h): it gives the developed torque at any time and state,
// runs the command at the control ticks, owns the friction mode (direction
// of motion) and its guards, and keeps its own copyable state. The model is
// a template over its controller (joint_actuator.h) so that the hot path
// (one call per step into the controller) is not two virtual calls deep;
// this concept is the interface every controller form implements.
#pragma once

#include <Eigen/Core>
#include <concepts>
#include <memory>
#include <string>
#include <vector>

#include "integrators/guard.h"
#include "models/joint_actuator/joint_mechanics.h"
#include "sim/hybrid_model.h"
#include "sim/model_state.h"

namespace aquasim::joint_actuator {

template <class C>
concept JointController = requires(C c, const C cc, double t, const Eigen::VectorXd& x,
                                   Eigen::VectorXd& y, std::vector<sim::Event>& events,
                                   const sim::ModelState& saved) {
  // Held between ticks (sampled) or continuous in time and state (analog).
  { cc.HeldOverIntervals() } -> std::same_as<bool>;
  // The developed torque [N·m] at time t and state x, and the friction
  // mode (+1, −1 moving, 0 at rest).
  { c.Torque(t, x) } -> std::same_as<double>;
  { cc.direction() } -> std::same_as<int>;
  // The command at a control tick (orders, completion, time-outs; a
  // sampled driver's update).
  { c.Tick(t, x, events) } -> std::same_as<sim::TickReport>;
  // The guards a variable-step integrator locates.
  { c.Guards() } -> std::same_as<const std::vector<integrators::Guard*>&>;
  // The end of a fixed explicit step (the stick rule; the analog form's
  // step-end tests).
  {c.AtStepEnd(t, x, y)};
  // The drive's values for the outputs, where the command stands, state.
  { c.Drive(t, x) } -> std::same_as<DriveValues>;
  { cc.command() } -> std::same_as<const sim::Command&>;
  { cc.SaveState() } -> std::same_as<std::unique_ptr<sim::ModelState>>;
  {c.RestoreState(saved)};
};

}  // namespace aquasim::joint_actuator
