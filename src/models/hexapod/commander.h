// What the legs are told to do, a part behind this interface (docs/model.md
// "Hexapod, commands"): ordered joint angles per leg over time, their rates,
// and whether the leg is meant to be on the ground. A free leg holds its
// ordered angles (the servos drive it there; spring-damper joints hold the
// default angles); a pinned leg's servos are driven toward them. A contact
// intent kLift releases a pinned foot at the next update and keeps it from
// touching down while it lasts (a gait lifts a transfer leg); kAny leaves
// contact to the physics (touchdown when the foot reaches the ground,
// release when the leg pulls on it).
// A commander may also plan its touchdowns (a gait): then a touchdown off
// the plan is recorded, and a plan the legs cannot follow ends the run.
// Implementations: hold_stance.h, joint_trajectories.h, gait_commander.h,
// each built from its own parameters (command_params.h) by the
// `MakeCommander(const ItsParams&, const CommanderSetting&)` its header
// declares.
#pragma once

#include <Eigen/Core>
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "models/hexapod/hexapod_state.h"
#include "models/hexapod/leg_kinematics.h"
#include "models/hexapod/part_metrics.h"
#include "sim/metrics.h"
#include "sim/part_state.h"
#include "sim/signal_layout.h"

namespace aquasim::hexapod {

enum class ContactIntent { kAny, kLift };

class Ground;

// What a commander may need of the rest of the robot when it is built.
struct CommanderSetting {
  std::array<LegGeometry, kLegs> legs;
  Eigen::Vector3d default_angles;  // the legs' stance angles [rad]
  const Ground* ground = nullptr;  // outlives the commander
  Eigen::Vector3d start;           // the body's position at t = 0, world [m]
  double start_yaw = 0.0;          // [rad]
  double mass = 0.0;               // the body's [kg] (a walk's cost of transport)
  double gravity = 0.0;            // [m/s²]
};

// What the commanders of a kind record and measure, declared from their
// parameters alone (learning an experiment's layout builds no commander and
// no gait plan). Each commander's header overloads
//   CommanderDeclarations Declarations(const ItsParams&)
// for its parameters (command_params.h).
struct CommanderDeclarations {
  std::string kind;                         // its signals and metrics are the kind's
  std::string window_label = "in the run";  // MetricsWindow::label
  // Its signals after the drive's, and its metric columns after the
  // drive's (the signals they read resolved in `channels`); what each got
  // is handed back to WriteSignals and MakeMetrics.
  std::function<sim::PartState(sim::SignalLayout&)> signals = [](sim::SignalLayout&) {
    return sim::PartState();
  };
  std::function<sim::PartState(const std::vector<sim::Channel>&, sim::MetricsLayout&)> metrics =
      [](const std::vector<sim::Channel>&, sim::MetricsLayout&) { return sim::PartState(); };
};

class Commander {
 public:
  virtual ~Commander() = default;
  // Ordered joint angles [rad] of leg n (0-5) at time t, and their rates,
  // for the leg as it is (`now`: its contact and where its foot is pinned;
  // a gait puts a support leg's foot where it stands).
  virtual Eigen::Vector3d Orders(int leg, double t, const LegState& now) const = 0;
  virtual Eigen::Vector3d OrderRates(int leg, double t, const LegState& now) const = 0;
  virtual ContactIntent Intent(int, double) const { return ContactIntent::kAny; }
  // Where the orders put leg n's foot in the body frame, if the commander
  // has it (orders from the inverse kinematics of a planned foot): a free
  // foot is there, without the forward kinematics of the orders.
  virtual std::optional<Eigen::Vector3d> OrderedFoot(int, double, const LegState&) const {
    return std::nullopt;
  }
  // Whether the orders change with time (not a stance held).
  virtual bool OrdersDependOnTime() const { return true; }
  // For a foot of leg n that touches down at t: how late it is against the
  // plan [s] (negative: early), if the commander plans touchdowns and this
  // one is further off the plan than the commander's tolerance.
  virtual std::optional<double> TouchdownLateness(int, double) const { return std::nullopt; }
  // Why the orders at t cannot be followed with the body at state x and
  // the legs as they are (a planned foot out of reach, the support lost),
  // or nothing.
  virtual std::optional<std::string> Problem(double, const Eigen::VectorXd&,
                                             const std::array<LegState, kLegs>&) const {
    return std::nullopt;
  }
  // Its signals at an output, from the state x and the hexapod's state,
  // through what its kind's declaration got (CommanderDeclarations).
  virtual void WriteSignals(double, const Eigen::VectorXd&, const HexapodState&,
                            const sim::PartState& signals, double*) const {
    (void)signals;
  }
  // Over which time the parts measure their totals (the whole run; a gait:
  // its walk).
  virtual MetricsWindow Window() const { return {}; }
  // Its part of a run's metrics, from what its kind's declaration got.
  virtual std::unique_ptr<PartMetrics> MakeMetrics(const sim::PartState& declared) const {
    (void)declared;
    return std::make_unique<PartMetrics>();
  }
};

}  // namespace aquasim::hexapod
