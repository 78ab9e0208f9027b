// A part's own run state behind one copyable value (Drake's AbstractValue,
// in small): the model's state struct holds a PartState for each part that
// has state of its own, so the struct names no part's state type (the
// servo drive's 18 controllers live in the servo drive's header, not in
// the hexapod's state). The part makes its initial state
// (`PartState::Of(its state)`) and is the only one to read it back, as the
// type it made (`As<T>()`); copying a PartState copies the value (the
// model's state is saved, restored and tried whole).
#pragma once

#include <cassert>
#include <memory>
#include <utility>

namespace aquasim::sim {

class PartState {
 public:
  PartState() = default;
  template <class T>
  static PartState Of(T value) {
    PartState state;
    state.held_ = std::make_unique<Holder<T>>(std::move(value));
    return state;
  }
  PartState(const PartState& other) : held_(other.held_ ? other.held_->Clone() : nullptr) {}
  PartState& operator=(const PartState& other) {
    if (this != &other) held_ = other.held_ ? other.held_->Clone() : nullptr;
    return *this;
  }
  PartState(PartState&&) noexcept = default;
  PartState& operator=(PartState&&) noexcept = default;

  bool empty() const { return held_ == nullptr; }
  // The value as the part made it: T is the type given to Of (the part
  // that made it is the one that reads it).
  template <class T>
  T& As() {
    assert(dynamic_cast<Holder<T>*>(held_.get()) != nullptr);
    return static_cast<Holder<T>&>(*held_).value;
  }
  template <class T>
  const T& As() const {
    assert(dynamic_cast<const Holder<T>*>(held_.get()) != nullptr);
    return static_cast<const Holder<T>&>(*held_).value;
  }

 private:
  struct Base {
    virtual ~Base() = default;
    virtual std::unique_ptr<Base> Clone() const = 0;
  };
  template <class T>
  struct Holder final : Base {
    explicit Holder(T v) : value(std::move(v)) {}
    std::unique_ptr<Base> Clone() const override { return std::make_unique<Holder>(value); }
    T value;
  };
  std::unique_ptr<Base> held_;
};

}  // namespace aquasim::sim
