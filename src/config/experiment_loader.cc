// Experiment file loading and cross-key checks (see experiment_loader.h).
#include "config/experiment_loader.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>

#include "config/number_format.h"
#include "config/yaml_reader.h"
#include "config/yaml_writer.h"
#include "models/joint_actuator/joint_actuator.h"

namespace aquasim::config {
namespace {

// Largest number of recorded values one run may hold in memory.
constexpr double kMaxRecordedValues = 2e8;

// `ratio` as a whole number if it is one (to 1e-9 relative), else -1.
long long WholeRatio(double numerator, double denominator) {
  const double ratio = numerator / denominator;
  const double nearest = std::round(ratio);
  if (nearest < 1.0 || std::abs(ratio - nearest) > 1e-9 * nearest) return -1;
  return static_cast<long long>(nearest);
}

std::vector<std::string> ChannelNames(const ExperimentConfig&) {
  std::vector<std::string> names;
  for (const auto& channel : joint_actuator::JointActuator::OutputChannels()) {
    names.push_back(channel.name);
  }
  return names;
}

void CheckExperiment(const ExperimentConfig& config, const YamlReader& reader) {
  const auto fail = [&](const std::string& path, const std::string& message) {
    throw InputError(reader.Locate(path), path, message);
  };

  // The model's own cross-parameter checks.
  try {
    std::visit([](const auto& model) { model.Validate(); }, config.model);
  } catch (const InvalidParameter& e) {
    fail("model." + e.key_path(), e.what());
  }

  // Stop time and sampling on the control grid.
  const double period = ControlPeriod(config);
  if (WholeRatio(config.stop.time, period) < 0) {
    fail("stop.time", "stop time " + FormatNumber(config.stop.time) +
                          " s is not a whole number of control periods (" + FormatNumber(period) +
                          " s)");
  }
  if (WholeRatio(config.output.sample_period, period) < 0) {
    fail("output.sample_period", "sample period " + FormatNumber(config.output.sample_period) +
                                     " s is not a whole number of control periods (" +
                                     FormatNumber(period) + " s)");
  }
  if (config.stop.at_completion &&
      std::holds_alternative<joint_actuator::OpenLoopCommand>(config.command)) {
    fail("stop.at_completion", "an open_loop command never completes; remove at_completion");
  }

  // Recorded signals exist, and the recording fits in memory.
  const std::vector<std::string> names = ChannelNames(config);
  for (std::size_t i = 0; i < config.output.signals.size(); ++i) {
    const std::string& signal = config.output.signals[i];
    if (std::find(names.begin(), names.end(), signal) == names.end()) {
      const std::string guess = ClosestMatch(signal, names);
      std::string list;
      for (const auto& name : names) list += (list.empty() ? "" : ", ") + name;
      fail("output.signals[" + std::to_string(i) + "]",
           "unknown signal '" + signal + "'" +
               (guess.empty() ? "" : "; did you mean '" + guess + "'?") +
               " This model records: " + list);
    }
  }
  const double channels = config.output.signals.empty()
                              ? static_cast<double>(names.size())
                              : static_cast<double>(config.output.signals.size());
  const double samples = static_cast<double>(StopTicks(config) / TicksPerSample(config) + 1);
  if (samples * channels > kMaxRecordedValues) {
    fail("output.sample_period", "a run would record " + FormatNumber(samples * channels) +
                                     " values (more than " + FormatNumber(kMaxRecordedValues) +
                                     "); use a longer sample period or fewer signals");
  }
}

}  // namespace

double ControlPeriod(const ExperimentConfig& config) {
  return std::visit([](const auto& model) { return model.control_period; }, config.model);
}

long long StopTicks(const ExperimentConfig& config) {
  return WholeRatio(config.stop.time, ControlPeriod(config));
}

long long TicksPerSample(const ExperimentConfig& config) {
  return WholeRatio(config.output.sample_period, ControlPeriod(config));
}

LoadedExperiment LoadExperimentText(const std::string& text, const std::string& label) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw InputError(SourceLocation{label, e.mark.line + 1, e.mark.column + 1}, "",
                     "YAML syntax error: " + e.msg);
  }
  LoadedExperiment loaded;
  loaded.source_path = label;
  loaded.source_text = text;
  YamlReader reader(label, root);
  reader.ReadRoot(loaded.config);
  CheckExperiment(loaded.config, reader);
  if (loaded.config.name.empty()) {
    loaded.config.name = std::filesystem::path(label).stem().string();
  }
  loaded.resolved_text = YamlWriter::Write(loaded.config);
  return loaded;
}

LoadedExperiment LoadExperiment(const std::string& path) {
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    throw InputError(SourceLocation{path, 0, 0}, "", "is a directory, not an experiment file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(SourceLocation{path, 0, 0}, "",
                     "cannot read the experiment file: " + std::generic_category().message(errno));
  }
  std::ostringstream text;
  text << in.rdbuf();
  return LoadExperimentText(text.str(), path);
}

}  // namespace aquasim::config
