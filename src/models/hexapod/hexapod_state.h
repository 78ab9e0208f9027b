// Everything of the hexapod that changes during a run, apart from the
// body's continuous state (rigid_body.h), in one copyable struct: the legs'
// contact modes and their outputs at the last update, the held ground force
// and moment (held leg forces), the joint drive's controllers (of the
// drive's own type: sim::PartState), and the events located between ticks. The parts (hexapod.h)
// are const and work on this state; the model saves and restores it whole.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "sim/hybrid_model.h"
#include "sim/part_state.h"

namespace aquasim::hexapod {

inline constexpr int kLegs = 6;
inline constexpr int kJoints = 3 * kLegs;

// One leg: free, or its foot pinned at a world point on the ground; and
// what it had at the last update (or evaluation).
struct LegState {
  bool pinned = false;
  bool landed = false;                                    // pinned at least once
  Eigen::Vector3d pin = Eigen::Vector3d::Zero();          // world, on the ground [m]; the
                                                          // last one once released
  Eigen::Vector3d foot = Eigen::Vector3d::Zero();         // world [m]
  Eigen::Vector3d theta = Eigen::Vector3d::Zero();        // joint angles [rad]
  Eigen::Vector3d rates = Eigen::Vector3d::Zero();        // joint rates [rad/s]: a pinned
                                                          // leg's from the body, a free
                                                          // one's its orders' (servos)
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();       // joint torques [N·m]
  Eigen::Vector3d force_world = Eigen::Vector3d::Zero();  // ground force on the body [N]
  // A free leg's joints (without rotor inertia) follow their orders, but
  // where the drive cannot turn them as fast: such a joint lags, turning at
  // `rates` from `lag_theta` at time `lag_from`; caught up (the rate that
  // reaches the order by the next update), it follows again from then.
  enum class Follow : unsigned char { kOrders, kLagging, kCatchingUp };
  std::array<Follow, 3> follow{Follow::kOrders, Follow::kOrders, Follow::kOrders};
  Eigen::Vector3d lag_theta = Eigen::Vector3d::Zero();  // [rad] at lag_from
  double lag_from = 0.0;                                // [s]
  // Touches down at `at` (world, on the ground): pinned there, its joints
  // the pin's from now.
  void PinAt(const Eigen::Vector3d& at) {
    pinned = true;
    landed = true;
    lifted_off = false;
    pin = at;
    follow.fill(Follow::kOrders);
  }
  bool lifted_off = false;  // lifted by the commander since it last touched down
  bool Lagging() const {
    return follow[0] != Follow::kOrders || follow[1] != Follow::kOrders ||
           follow[2] != Follow::kOrders;
  }
};

// The joint drive's per-run state: its controllers, of its own type (made
// by JointDrive::InitialState, read only by the drive), and what every
// drive may say.
struct DriveState {
  sim::PartState controllers;
  std::optional<std::string> failure;  // the drive ends the run
  bool sampling = true;                // the controllers update at this tick
};

// The state of legs with inertia at their joints (inertial_legs.h; unused
// by massless legs): each
// joint's acceleration at the last update or evaluation, and the kinetic
// energy the touchdowns' plastic impacts absorbed so far.
struct RotorState {
  RotorState() { acceleration.fill(Eigen::Vector3d::Zero()); }
  std::array<Eigen::Vector3d, kLegs> acceleration;  // θ̈ [rad/s²]
  double impact_energy = 0.0;                       // [J]
};

struct HexapodState {
  std::array<LegState, kLegs> legs;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // held F, body frame [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // held M, body frame [N·m]
  DriveState drive;
  RotorState rotors;
  std::vector<sim::Event> pending_events;  // located since the last tick
};

}  // namespace aquasim::hexapod
