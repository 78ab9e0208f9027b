// Model and integrator assembly for one run (see run_experiment.h).
#include "runner/run_experiment.h"

#include <algorithm>

#include "config/experiment_loader.h"
#include "config/signal_selection.h"

namespace aquasim::runner {
namespace {

std::unique_ptr<sim::HybridModel> BuildModel(
    const config::ExperimentConfig& config, const std::shared_ptr<const sim::ModelLayout>& layout) {
  return std::visit([&](const auto& model) { return model.Build(config, layout); }, config.model);
}

// Indices into the model's channels of the recorded signals (names and
// patterns, in the model's order).
std::vector<int> ChannelSelection(const config::ExperimentConfig& config,
                                  const std::vector<sim::Channel>& all) {
  std::vector<std::string> names;
  for (const auto& channel : all) names.push_back(channel.name);
  std::vector<int> selection;
  for (const std::size_t i : config::SelectSignals(config.output.signals, names)) {
    selection.push_back(static_cast<int>(i));
  }
  return selection;
}

}  // namespace

std::vector<sim::Channel> RecordedChannels(const config::ExperimentConfig& config,
                                           const sim::ModelLayout& layout) {
  const auto& all = layout.channels;
  std::vector<sim::Channel> recorded;
  for (const int i : ChannelSelection(config, all)) {
    recorded.push_back(all[static_cast<std::size_t>(i)]);
  }
  if (config.output.NearestTicks()) {
    recorded.push_back({"time", "s",
                        "the run's own sample times (output.time_grid nearest: each run samples "
                        "on its own ticks; /time is the nominal grid)"});
  }
  return recorded;
}

sim::RunResult RunExperiment(const config::ExperimentConfig& config, sim::RunMonitor* monitor) {
  return RunExperiment(
      config, std::visit([](const auto& model) { return model.Layout(); }, config.model), monitor);
}

sim::RunResult RunExperiment(const config::ExperimentConfig& config,
                             const std::shared_ptr<const sim::ModelLayout>& layout,
                             sim::RunMonitor* monitor) {
  auto model = BuildModel(config, layout);
  auto integrator =
      std::visit([&](const auto& chosen) { return chosen.Build(*model); }, config.integrator);
  sim::SimulationSettings settings;
  settings.ticks = config::StopTicks(config);
  settings.sample_every = config::TicksPerSample(config);
  settings.stop_at_completion = config.stop.at_completion;
  settings.monitor = monitor;
  sim::RunResult result =
      sim::Simulate(*model, *integrator, settings, ChannelSelection(config, model->Channels()));
  if (config.output.NearestTicks()) {
    // Sample j is tick j·sample_every, at the time the simulation gave it.
    std::vector<double> times(result.samples);
    const double period = model->ControlPeriod();
    for (std::size_t j = 0; j < times.size(); ++j) {
      times[j] = static_cast<double>(static_cast<long long>(j) * settings.sample_every) * period;
    }
    result.columns.push_back(std::move(times));
  }
  return result;
}

}  // namespace aquasim::runner
