// The hybrid-system contract every model implements for the simulator
// (DESIGN.md, "Models"): continuous state and dynamics (ContinuousSystem),
// a sampled controller ticked once per control period that may change the
// mode, emit events, complete or fail the run, and named output channels
// with units.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "integrators/continuous_system.h"

namespace aquasim::sim {

struct MetricsLayout;
class MetricsObserver;

// How metrics are measured (from the experiment's `metrics` section).
struct MetricsSettings {
  double settling_band = 0.02;        // fraction of a move's size
  double settling_tolerance = 0.001;  // [m] hexapod height band
};

// A recorded output signal. Units are SI.
struct Channel {
  std::string name;
  std::string unit;
  std::string description;
};

// A discrete event of a run (move completed, touchdown, ...).
struct Event {
  double time;       // [s]
  std::string kind;  // e.g. "move_complete"
  int index;         // move number, leg number, ... (-1 when none)
  double value;      // kind-specific value (documented per kind)
};

// What the controller decided at a tick.
struct TickReport {
  bool complete = false;               // the command has completed
  std::optional<std::string> failure;  // the run must end as failed
};

class HybridModel : public integrators::ContinuousSystem {
 public:
  // Initial continuous state.
  virtual Eigen::VectorXd InitialState() const = 0;
  // Names of the state components, for messages.
  virtual std::vector<std::string> StateNames() const = 0;
  virtual double ControlPeriod() const = 0;
  // Whether the command can complete (an open-loop run cannot).
  virtual bool HasCompletion() const = 0;
  // The sampled controller at time t with the state at that time.
  virtual TickReport ControlTick(double t, const Eigen::VectorXd& x,
                                 std::vector<Event>& events) = 0;
  virtual const std::vector<Channel>& Channels() const = 0;
  // Output values, in Channels() order, just after the tick at time t.
  virtual void Outputs(double t, const Eigen::VectorXd& x, double* y) const = 0;
  // Where the command stands, for an incomplete run's message.
  virtual std::string Progress() const = 0;
  // Projects the state back onto its manifold after each control interval
  // (the hexapod's attitude back to a rotation); identity by default.
  virtual void Project(Eigen::VectorXd& x) const { (void)x; }
  // Divergence guard: the total mechanical energy [J] of state `x`, and a
  // bound (from the initial state) far above anything the physical system
  // can reach; a run whose energy passes it has diverged numerically and is
  // ended as failed at that step. No bound (nullopt): no guard.
  virtual std::optional<double> EnergyBound(const Eigen::VectorXd& initial) const {
    (void)initial;
    return std::nullopt;
  }
  virtual double Energy(const Eigen::VectorXd& x) const {
    (void)x;
    return 0.0;
  }
  // The observer that measures this run's metrics.
  virtual std::unique_ptr<MetricsObserver> MakeMetricsObserver(
      const MetricsSettings& settings) const = 0;
};

}  // namespace aquasim::sim
