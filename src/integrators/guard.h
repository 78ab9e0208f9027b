// A guard of a hybrid system (after Drake's witness functions): a named
// function of time and state whose crossing through zero, in its direction,
// is a mode change, and the action that makes the change there. A
// variable-step integrator locates the crossing as a root of the function;
// a fixed-step one sees it at the end of the step that crossed.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace aquasim::integrators {

// Which crossings of zero count.
enum class Crossing : int { kEither = 0, kRising = 1, kFalling = -1 };

// Whether a value that went from `before` to `after` crossed zero the way
// `crossing` counts (from <= 0 to > 0 rising, from >= 0 to < 0 falling).
inline bool Crossed(Crossing crossing, double before, double after) {
  const bool rising = before <= 0.0 && after > 0.0;
  const bool falling = before >= 0.0 && after < 0.0;
  switch (crossing) {
    case Crossing::kRising:
      return rising;
    case Crossing::kFalling:
      return falling;
    case Crossing::kEither:
      return rising || falling;
  }
  return false;
}

class Guard {
 public:
  // `depends_on_time`: its value changes with time at a fixed state (a
  // free foot's contact, following orders that change with time).
  Guard(std::string name, Crossing crossing, bool depends_on_time = false)
      : name_(std::move(name)), crossing_(crossing), depends_on_time_(depends_on_time) {}
  virtual ~Guard() = default;

  const std::string& name() const { return name_; }
  Crossing crossing() const { return crossing_; }
  bool depends_on_time() const { return depends_on_time_; }
  // The guard function at time t and state x (evaluating it may update the
  // system's solver memory, e.g. a warm start).
  virtual double Value(double t, const Eigen::VectorXd& x) = 0;
  // The crossing found at t (x there; the action may change it): switches
  // the mode. Returns whether the right-hand side changed, so that a
  // variable-step integrator restarts there.
  virtual bool Act(double t, Eigen::VectorXd& x) = 0;

 private:
  std::string name_;
  Crossing crossing_;
  bool depends_on_time_;
};

// A guard made of two functions (a part's guards are usually lambdas on
// the part).
class FunctionGuard final : public Guard {
 public:
  using ValueFunction = std::function<double(double, const Eigen::VectorXd&)>;
  using ActFunction = std::function<bool(double, Eigen::VectorXd&)>;
  FunctionGuard(std::string name, Crossing crossing, ValueFunction value, ActFunction act,
                bool depends_on_time = false)
      : Guard(std::move(name), crossing, depends_on_time),
        value_(std::move(value)),
        act_(std::move(act)) {}
  double Value(double t, const Eigen::VectorXd& x) override { return value_(t, x); }
  bool Act(double t, Eigen::VectorXd& x) override { return act_(t, x); }

 private:
  ValueFunction value_;
  ActFunction act_;
};

// The guards of a system, in order, owned.
class GuardSet {
 public:
  GuardSet() = default;
  GuardSet(const GuardSet&) = delete;
  GuardSet& operator=(const GuardSet&) = delete;
  void Add(std::unique_ptr<Guard> guard) {
    views_.push_back(guard.get());
    owned_.push_back(std::move(guard));
  }
  void Add(std::string name, Crossing crossing, FunctionGuard::ValueFunction value,
           FunctionGuard::ActFunction act, bool depends_on_time = false) {
    Add(std::make_unique<FunctionGuard>(std::move(name), crossing, std::move(value), std::move(act),
                                        depends_on_time));
  }
  const std::vector<Guard*>& views() const { return views_; }

 private:
  std::vector<std::unique_ptr<Guard>> owned_;
  std::vector<Guard*> views_;
};

}  // namespace aquasim::integrators
