// Named output signals: a model's parts declare theirs (name, unit,
// description) into one layout and keep the index each got; outputs are
// written, and metrics read, through those indices, found by name, never
// by offsets computed by hand.
#pragma once

#include <array>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "sim/hybrid_model.h"
#include "sim/metrics.h"

namespace aquasim::sim {

// A signal declared at compile time: a model whose signals are fixed lists
// them in a constexpr array and finds each one's index by name, at compile
// time (a missing name does not compile).
struct SignalSpec {
  std::string_view name, unit, description;
};

template <std::size_t N>
constexpr int SignalIndex(const std::array<SignalSpec, N>& specs, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i) {
    if (specs[i].name == name) return static_cast<int>(i);
  }
  throw std::invalid_argument("no such signal");  // at compile time: an error
}

template <std::size_t N>
std::vector<Channel> ChannelsOf(const std::array<SignalSpec, N>& specs) {
  std::vector<Channel> channels;
  for (const SignalSpec& s : specs) {
    channels.push_back({std::string(s.name), std::string(s.unit), std::string(s.description)});
  }
  return channels;
}

class SignalLayout {
 public:
  // Declares a signal; returns its index in the model's outputs.
  int Add(std::string name, std::string unit, std::string description) {
    channels_.push_back({std::move(name), std::move(unit), std::move(description)});
    return static_cast<int>(channels_.size()) - 1;
  }
  const std::vector<Channel>& channels() const { return channels_; }

 private:
  std::vector<Channel> channels_;
};

// A signal a metric or part needs and the model does not have: a bug in
// the model's declarations, reported when the experiment is loaded.
class MissingSignal : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

// The index of signal `name` in `channels`, or nullopt.
inline std::optional<int> FindSignal(const std::vector<Channel>& channels, std::string_view name) {
  for (std::size_t i = 0; i < channels.size(); ++i) {
    if (channels[i].name == name) return static_cast<int>(i);
  }
  return std::nullopt;
}

// The same, MissingSignal (naming `who` needs it) if absent.
inline int RequireSignal(const std::vector<Channel>& channels, std::string_view name,
                         std::string_view who) {
  if (const auto index = FindSignal(channels, name)) return *index;
  throw MissingSignal(std::string(who) + " needs the signal '" + std::string(name) +
                      "', which the model does not declare");
}

// A metric of `layout` reads signal `name` of `channels`: listed in the
// layout's signals, its index resolved now (MissingSignal naming `who`).
inline int ReadSignal(const std::vector<Channel>& channels, MetricsLayout& layout,
                      const std::string& name, std::string_view who) {
  layout.signals.push_back(name);
  return RequireSignal(channels, name, who);
}

// Every signal `layout` reads is one of `channels`; MissingSignal otherwise.
inline void CheckMetricSignals(const MetricsLayout& layout, const std::vector<Channel>& channels) {
  for (const std::string& name : layout.signals) RequireSignal(channels, name, "the metrics");
}

}  // namespace aquasim::sim
