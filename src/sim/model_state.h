// A copy of everything that changes in a model during a run (its discrete
// mode, held controller outputs, its parts' states), apart from the
// continuous state the integrator owns: a model can be saved mid-run and
// restored to continue exactly from there (tested for each model).
#pragma once

#include <memory>
#include <utility>

namespace aquasim::sim {

class ModelState {
 public:
  virtual ~ModelState() = default;
  virtual std::unique_ptr<ModelState> Clone() const = 0;
};

// A model's state struct T held as a ModelState.
template <class T>
class StateCopy final : public ModelState {
 public:
  explicit StateCopy(T value) : value(std::move(value)) {}
  std::unique_ptr<ModelState> Clone() const override {
    return std::make_unique<StateCopy<T>>(value);
  }
  T value;
};

// The T inside a ModelState made by StateCopy<T> (a model restores only
// its own kind of state).
template <class T>
const T& StateOf(const ModelState& state) {
  return dynamic_cast<const StateCopy<T>&>(state).value;
}

}  // namespace aquasim::sim
