// The hybrid-system contract every model implements for the simulator
// (docs/design-notes.md, "Models as parts"): continuous state and dynamics (ContinuousSystem),
// a sampled controller ticked once per control period that may change the
// mode, emit events, complete or fail the run, and named output channels
// with units.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "integrators/continuous_system.h"
#include "integrators/integrator.h"
#include "sim/model_state.h"

namespace aquasim::sim {

struct MetricsLayout;
class MetricsObserver;

// A recorded output signal. Units are SI.
struct Channel {
  std::string name;
  std::string unit;
  std::string description;
};

// What happened, for a discrete event of a run.
enum class EventKind {
  kMoveComplete,      // move: its number (0-based); value: its duration [s]
  kCommandComplete,   // value: the time [s]
  kSpeedReached,      // value: the joint speed [rad/s]
  kTouchdown,         // leg 1-6; value: world x of the pin [m]
  kRelease,           // leg 1-6; value: the vertical force that released it [N]
  kCounterOverflow,   // leg 1-6, joint 1-3; value: the count [pulses]
  kLiftOff,           // leg 1-6, released because the commander lifts it; value: its
                      // vertical force then [N]
  kTouchdownOffPlan,  // leg 1-6, a touchdown off the commander's plan; value: how late [s]
                      // (negative: early)
};
// Its name in results files ("move_complete", "touchdown", ...).
const char* EventKindName(EventKind kind);

// A discrete event of a run, with what it concerns as fields.
struct Event {
  double time = 0.0;  // [s]
  EventKind kind = EventKind::kCommandComplete;
  double value = 0.0;  // kind-specific (see EventKind)
  int move = -1;       // move number (0-based), or -1
  int leg = 0;         // leg number 1-6, or 0
  int joint = 0;       // joint number 1-3, or 0

  static Event MoveComplete(double t, int move, double duration) {
    return {t, EventKind::kMoveComplete, duration, move};
  }
  static Event CommandComplete(double t) { return {t, EventKind::kCommandComplete, t}; }
  static Event SpeedReached(double t, double speed) { return {t, EventKind::kSpeedReached, speed}; }
  static Event Touchdown(double t, int leg, double pin_x) {
    return {t, EventKind::kTouchdown, pin_x, -1, leg};
  }
  static Event Release(double t, int leg, double vertical_force) {
    return {t, EventKind::kRelease, vertical_force, -1, leg};
  }
  static Event LiftOff(double t, int leg, double vertical_force) {
    return {t, EventKind::kLiftOff, vertical_force, -1, leg};
  }
  static Event TouchdownOffPlan(double t, int leg, double lateness) {
    return {t, EventKind::kTouchdownOffPlan, lateness, -1, leg};
  }
  static Event CounterOverflow(double t, int leg, int joint, double count) {
    return {t, EventKind::kCounterOverflow, count, -1, leg, joint};
  }
  // The `index` column of the results file's events table: the move for
  // move_complete, the leg for touchdown and release, 10·leg + joint for
  // counter_overflow (e.g. 23), else -1.
  int FileIndex() const;
};

// What the controller decided at a tick: one result, read by the
// simulator and the integrator.
struct TickReport {
  bool complete = false;               // the command has completed
  std::optional<std::string> failure;  // the run must end as failed
  // Whether the tick changed the right-hand side (held inputs, mode): a
  // solver carrying history restarts here. True is always correct.
  bool rhs_changed = true;
};

// The command a model carries out, as far as the simulator needs to know:
// where it stands, for the message of a run that ends before it completes
// (its completion is reported at the tick it happens: TickReport).
class Command {
 public:
  virtual ~Command() = default;
  virtual std::string Progress() const = 0;

 protected:
  // (Copied as the object it is, never through this base.)
  Command() = default;
  Command(const Command&) = default;
  Command& operator=(const Command&) = default;
};

// Divergence guard: the total mechanical energy [J] of a state, and a bound
// far above anything the physical system can reach from its initial state;
// a run whose energy passes it has diverged numerically and is ended as
// failed at that step.
struct EnergyGuard {
  std::function<double(const Eigen::VectorXd&)> energy;  // [J]
  double bound = 0.0;                                    // [J]
};

class HybridModel : public integrators::ContinuousSystem {
 public:
  // `channels`: the signals the model records (outliving it: its layout's).
  explicit HybridModel(const std::vector<Channel>& channels) : channels_(&channels) {}
  HybridModel(std::vector<Channel>&&) = delete;  // (kept by reference: no temporary)
  // A model's parts refer to one another and to its state: it is built in
  // place, never copied or moved.
  HybridModel(const HybridModel&) = delete;
  HybridModel& operator=(const HybridModel&) = delete;

  // Initial continuous state.
  virtual Eigen::VectorXd InitialState() const = 0;
  virtual double ControlPeriod() const = 0;
  // The sampled controller at time t with the state at that time. It may
  // change the state (a jump at the tick: a touchdown's plastic impact);
  // a solver then restarts from the changed state.
  virtual TickReport ControlTick(double t, Eigen::VectorXd& x, std::vector<Event>& events) = 0;
  // Its signals, as declared when it was built.
  const std::vector<Channel>& Channels() const { return *channels_; }
  // Output values, in Channels() order, just after the tick at time t (not
  // const: computing them may warm-start a solver the model uses inside).
  virtual void Outputs(double t, const Eigen::VectorXd& x, double* y) = 0;
  // The command the model carries out, or null when it has none that
  // completes (a drop test, an open loop, a gait).
  const Command* command() const { return command_; }
  // Projects the state back onto its manifold after each control interval
  // (the hexapod's attitude back to a rotation); identity by default.
  virtual void Project(Eigen::VectorXd& x) const { (void)x; }
  // Its divergence guard for a run from `initial`, if it has one.
  virtual std::optional<EnergyGuard> DivergenceGuard(const Eigen::VectorXd& initial) const {
    (void)initial;
    return std::nullopt;
  }
  // The observer that measures this run's metrics (with the model's own
  // settings of how, given when it was built).
  virtual std::unique_ptr<MetricsObserver> MakeMetricsObserver() const = 0;
  // Everything that changes during a run but the continuous state (mode,
  // held values, the parts' states), and its restoration: a run continued
  // from a restored state is the same as one never interrupted.
  virtual std::unique_ptr<ModelState> SaveState() const = 0;
  virtual void RestoreState(const ModelState& state) = 0;

 protected:
  // Set once by a model whose command completes, in its constructor.
  void SetCommand(const Command* command) { command_ = command; }

 private:
  const std::vector<Channel>* channels_;
  const Command* command_ = nullptr;
};

}  // namespace aquasim::sim
