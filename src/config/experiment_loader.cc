// Experiment file loading and cross-key checks (see experiment_loader.h).
#include "config/experiment_loader.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <new>
#include <optional>
#include <sstream>
#include <system_error>
#include <thread>

#include "common/hash.h"
#include "config/flat_values.h"
#include "config/model_files.h"
#include "config/number_format.h"
#include "config/signal_selection.h"
#include "config/yaml_reader.h"
#include "config/yaml_writer.h"
#include "sim/signal_layout.h"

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

std::vector<std::string> ChannelNames(const sim::ModelLayout& layout) {
  std::vector<std::string> names;
  for (const auto& channel : layout.channels) names.push_back(channel.name);
  return names;
}

// Whether key path `path` names key `key` or a key inside it.
bool KeyPathWithin(const std::string& path, const std::string& key) {
  return path == key || path.rfind(key + ".", 0) == 0;
}

// A --set of `key` (or of a key inside it), which the `owner` (sweep,
// search) sets in every run at `where`, would be recorded in the merged
// document but used by no run: refused, with both places.
void RefuseSetsWithin(const std::vector<std::string>& sets, const std::string& key,
                      const SourceLocation& where, const std::string& owner,
                      const std::string& what) {
  for (const std::string& set : sets) {
    const std::string path = set.substr(0, set.find('='));
    if (!KeyPathWithin(path, key)) continue;
    throw InputError(SourceLocation{"--set " + set, 0, 0}, path,
                     "the " + owner + " sets '" + key + "' in every run (" + FormatPlace(where) +
                         "): this value would be recorded but never used; change the " + owner +
                         "'s " + what + " in the file instead");
  }
}

// A CPU time [s] in the unit that suits it: "about 2 min", "about 27.8 h".
std::string AboutCpuTime(double seconds) {
  const auto rounded = [](double v) { return FormatNumber(std::round(v * 10.0) / 10.0); };
  if (seconds < 120.0) return "about " + rounded(seconds) + " s";
  if (seconds < 7200.0) return "about " + rounded(seconds / 60.0) + " min";
  return "about " + rounded(seconds / 3600.0) + " h";
}

// A run longer than kMaxTicksWithoutAllowLong ticks, unless allowed.
void CheckTickBudget(const ExperimentConfig& config, const YamlReader& reader) {
  const long long ticks = StopTicks(config);
  if (ticks <= kMaxTicksWithoutAllowLong) return;
  throw InputError(reader.Locate("stop.time"), "stop.time",
                   "a run of " + FormatNumber(static_cast<double>(ticks)) +
                       " control ticks (stop time " + FormatNumber(config.stop.time) +
                       " s at a control period of " + FormatNumber(ControlPeriod(config)) +
                       " s), more than " + FormatNumber(kMaxTicksWithoutAllowLong) +
                       " without --allow-long: at 1 us a tick " +
                       AboutCpuTime(static_cast<double>(ticks) * 1e-6) +
                       " of CPU time a run; check the periods, or pass --allow-long");
}

// `command_in_base`: a patch reader's runs keep the base's command section.
void CheckExperiment(const ExperimentConfig& config, const YamlReader& reader,
                     bool command_in_base = false, bool allow_long = false) {
  const auto fail = [&](const std::string& path, const std::string& message) {
    throw InputError(reader.Locate(path), path, message);
  };

  // The model's own cross-parameter checks.
  try {
    // (A model whose checks follow time looks no further than the run.)
    std::visit(
        [&](const auto& model) {
          if constexpr (requires { model.Validate(config.stop.time); }) {
            model.Validate(config.stop.time);
          } else {
            model.Validate();
          }
        },
        config.model);
  } catch (const InvalidParameter& e) {
    fail("model." + e.key_path(), e.what());
  }

  // An integrator the model can be stepped with.
  if (std::holds_alternative<integrators::SemiImplicitEulerConfig>(config.integrator)) {
    const std::string problem =
        std::visit([](const auto& model) { return model.SemiImplicitProblem(); }, config.model);
    if (!problem.empty()) fail("integrator.type", "semi_implicit_euler: " + problem);
  }

  // The model says whether it needs a command (or takes none).
  const bool has_command = command_in_base || reader.Locate("command").line > 0;
  const std::string command_problem = std::visit(
      [&](const auto& model) { return model.CommandProblem(has_command); }, config.model);
  if (!command_problem.empty()) {
    if (!has_command) throw InputError(reader.Locate("model.type"), "command", command_problem);
    fail("command", command_problem);
  }
  // Stop time and sampling on the control grid.
  const double period = ControlPeriod(config);
  if (config.output.NearestTicks()) {
    // Any stop time and sample period: they round to the nearest tick.
  } else if (WholeRatio(config.stop.time, period) < 0) {
    fail("stop.time", "stop time " + FormatNumber(config.stop.time) +
                          " s is not a whole number of control periods (" + FormatNumber(period) +
                          " s)");
  }
  if (!config.output.NearestTicks() && WholeRatio(config.output.sample_period, period) < 0) {
    fail("output.sample_period", "sample period " + FormatNumber(config.output.sample_period) +
                                     " s is not a whole number of control periods (" +
                                     FormatNumber(period) + " s)");
  }
  if (!allow_long) CheckTickBudget(config, reader);
  if (config.stop.at_completion) {
    const std::string problem =
        std::visit([](const auto& model) { return model.CompletionProblem(); }, config.model);
    if (!problem.empty()) fail("stop.at_completion", problem);
  }
}

// What `config` records (its model's `layout`): the recorded signals exist,
// and the recording fits in memory.
void CheckRecording(const ExperimentConfig& config, const YamlReader& reader,
                    const sim::ModelLayout& layout) {
  const auto fail = [&](const std::string& path, const std::string& message) {
    throw InputError(reader.Locate(path), path, message);
  };
  const std::vector<std::string> names = ChannelNames(layout);
  if (const auto problem = SelectionProblemOf(config.output.signals, names)) {
    fail("output.signals[" + std::to_string(problem->entry) + "]", problem->message);
  }
  const double channels = static_cast<double>(SelectSignals(config.output.signals, names).size());
  const double samples = static_cast<double>(StopTicks(config) / TicksPerSample(config) + 1);
  if (samples * channels > kMaxRecordedValues) {
    fail("output.sample_period", "a run would record " + FormatNumber(samples * channels) +
                                     " values (more than " + FormatNumber(kMaxRecordedValues) +
                                     "); use a longer sample period or fewer signals");
  }
}

}  // namespace

double ControlPeriod(const ExperimentConfig& config) {
  return std::visit([](const auto& model) { return model.Period(); }, config.model);
}

long long StopTicks(const ExperimentConfig& config) {
  const double period = ControlPeriod(config);
  if (config.output.NearestTicks()) {
    return std::max(1LL, std::llround(config.stop.time / period));
  }
  return WholeRatio(config.stop.time, period);
}

long long TicksPerSample(const ExperimentConfig& config) {
  const double period = ControlPeriod(config);
  if (config.output.NearestTicks()) {
    return std::max(1LL, std::llround(config.output.sample_period / period));
  }
  return WholeRatio(config.output.sample_period, period);
}

std::size_t SampleCount(const ExperimentConfig& config) {
  return static_cast<std::size_t>(StopTicks(config) / TicksPerSample(config)) + 1;
}

std::size_t MaxSampleCount(const ExperimentConfig& config) {
  if (!config.output.NearestTicks()) return SampleCount(config);
  // With n = round(T/p) ticks and round(s/p) >= 1 a sample, at most
  // (T/p + 1/2) / round(s/p) <= 1.5 T/s + 1/2 sample intervals, whatever p.
  const double bound = std::floor(1.5 * config.stop.time / config.output.sample_period + 0.5) + 1.0;
  return std::max(SampleCount(config), static_cast<std::size_t>(bound));
}

Experiment::Experiment(const std::string& path, const TextSource& source,
                       const LoadOptions& options)
    : sets_(options.sets), allow_long_(options.allow_long) {
  // Read every file once, keeping its text for the runs.
  document_ = AssembleDocument(
      path,
      [&](const std::string& file, const SourceLocation& asked_from, const std::string& key) {
        std::string text = source(file, asked_from, key);
        texts_[file] = text;
        return text;
      },
      sets_);

  // The merged text reruns everything: extends resolved, --set applied.
  YAML::Emitter merged;
  merged << document_.root;
  merged_text_ = std::string(merged.c_str()) + "\n";

  if (const YAML::Node sweep = document_.root["sweep"]) ReadSweep(sweep, options);
  recorded_keys_ = sweep_.keys();
  if (const YAML::Node search = document_.root["search"]) ReadSearch(search);
  ReadBase();
  CheckEveryRun(options.check_threads, options.check_first_run_only);
  runs_checked_ = !options.check_first_run_only;
  if (search_) CheckSearch();
  name_ = first_.config.name;
}

void Experiment::ReadSweep(const YAML::Node& sweep, const LoadOptions& options) {
  sweep_ = Sweep(sweep, document_.provenance);
  if (sweep_.RunCount() > kMaxRunsWithoutAllowLarge && !options.allow_large) {
    throw InputError(sweep_.where(), "sweep",
                     "the sweep expands to " + std::to_string(sweep_.RunCount()) +
                         " runs, more than " + std::to_string(kMaxRunsWithoutAllowLarge) +
                         "; pass --allow-large to run it anyway");
  }
  // A --set of a key the sweep sets (or of a key inside one) would be
  // recorded in the merged document but used by no run: refused, with both
  // places. (A section set around a swept key is used, the sweep's key
  // then set inside it.)
  for (const SweptKey& key : sweep_.keys()) {
    RefuseSetsWithin(sets_, key.path, key.where, "sweep", "values");
  }
  // What is recorded is shared by every run of the results file.
  for (const SweptKey& key : sweep_.keys()) {
    if (key.path == "output" || key.path.rfind("output.", 0) == 0) {
      throw InputError(key.where, key.path,
                       "'" + key.path +
                           "' cannot be swept: the output settings are shared by all "
                           "runs of a results file");
    }
  }
}

void Experiment::ReadSearch(const YAML::Node& search) {
  search_ = ParseSearch(search, document_.provenance);
  for (const SearchParameter& parameter : search_->parameters) {
    for (const SweptKey& key : recorded_keys_) {
      if (KeyPathWithin(parameter.path, key.path) || KeyPathWithin(key.path, parameter.path)) {
        throw InputError(parameter.where, parameter.path,
                         "'" + parameter.path + "' is both searched and set by " + key.group +
                             " (" + FormatPlace(key.where) +
                             "): a key takes its values from one of them");
      }
    }
    if (parameter.path == "output" || parameter.path.rfind("output.", 0) == 0) {
      throw InputError(parameter.where, parameter.path,
                       "'" + parameter.path +
                           "' cannot be searched: the output settings are shared by all runs "
                           "of a results file");
    }
    RefuseSetsWithin(sets_, parameter.path, parameter.where, "search", "range");
    recorded_keys_.push_back({parameter.path, true, parameter.where, "search"});
  }
}

// The search's metrics exist; every corner of its box (a bracket's two
// ends) is a valid run of every run of the sweep, and the longest of them
// sets the file's sample count.
void Experiment::CheckSearch() {
  search_->Resolve(layout().metrics);
  const std::size_t n = search_->parameters.size();
  for (std::uint64_t index = 0; index < RunCount(); ++index) {
    for (std::uint64_t corner = 0; corner < (std::uint64_t{1} << n); ++corner) {
      std::vector<double> values;
      for (std::size_t k = 0; k < n; ++k) {
        const SearchParameter& p = search_->parameters[k];
        values.push_back((corner >> k) & 1 ? p.high : p.low);
      }
      try {
        const LoadedRun run = LoadPoint(index, values);
        max_samples_ = std::max(max_samples_, MaxSampleCount(run.config));
      } catch (const InputError& e) {
        std::string at;
        for (std::size_t k = 0; k < n; ++k) {
          at += (k ? ", " : "") + search_->parameters[k].path + " = " + FormatNumber(values[k]);
        }
        throw InputError(
            search_->parameters.front().where, search_->parameters.front().path,
            "the search's corner " + at +
                (RunCount() > 1 ? " (sweep run " + std::to_string(index) + ")" : "") +
                " is not a valid run: " + FormatLocated(e.where(), e.key_path(), e.message()));
      }
    }
  }
}

// The base alone (a sweep may supply keys it lacks: then there is none).
void Experiment::ReadBase() {
  try {
    YAML::Node root = Reassemble().root;
    root.remove("sweep");
    ExperimentConfig config;
    YamlReader reader(document_.provenance, root);
    reader.ReadRoot(config);
    ReadModelFiles(config, source_path(), reader);
    CheckExperiment(config, reader, false, allow_long_);
    CheckRecording(config, reader, *LayoutOf(config, reader));
    base_has_command_ = reader.Locate("command").line > 0;
    base_config_ = std::move(config);
  } catch (const InputError&) {
    base_config_.reset();
  }
}

// Every run is checked now, so that bad input never starts a sweep: on
// `threads` threads, reporting the lowest failing run's error (as a check
// in index order would). A results file has one set of signals and
// metrics: a sweep must not change them (e.g. by switching the hexapod's
// joint model).
void Experiment::CheckEveryRun(int threads, bool first_only) {
  first_ = LoadRun(0);
  max_samples_ = SampleCount(first_.config);
  // Every run's model files: where read -> (as named, digest).
  std::map<std::string, std::pair<std::string, std::string>> model_files;
  const auto add_files = [&model_files](const LoadedRun& run) {
    for (const ModelFile& file : run.model_files) {
      model_files[file.path] = {file.named, file.digest};
    }
  };
  add_files(first_);
  const std::uint64_t count = first_only ? 1 : RunCount();
  std::atomic<std::uint64_t> next{1};
  std::mutex mutex;
  std::uint64_t failed_at = count;  // the lowest failing run so far
  std::exception_ptr failure;
  const auto check_runs = [&] {
    // Runs are taken in increasing order: once one fails, later ones need
    // no check.
    for (std::uint64_t i = next++; i < count; i = next++) {
      try {
        {
          const std::lock_guard<std::mutex> lock(mutex);
          if (i > failed_at) return;
        }
        const LoadedRun run = LoadRun(i);
        if (run.layout != first_.layout) ThrowOtherRecording(i);
        const std::lock_guard<std::mutex> lock(mutex);
        max_samples_ = std::max<std::size_t>(max_samples_, SampleCount(run.config));
        add_files(run);
      } catch (...) {
        const std::lock_guard<std::mutex> lock(mutex);
        if (i < failed_at) {
          failed_at = i;
          failure = std::current_exception();
        }
      }
    }
  };
  const auto helpers = static_cast<std::uint64_t>(std::max(threads, 1)) - 1;
  std::vector<std::thread> pool;
  for (std::uint64_t k = 0; k < std::min(helpers, count > 2 ? count - 2 : 0); ++k) {
    pool.emplace_back(check_runs);
  }
  check_runs();
  for (std::thread& thread : pool) thread.join();
  if (failure) std::rethrow_exception(failure);
  files_ = document_.files;
  std::map<std::string, std::string> named;  // in an order that is the same from any folder
  for (const auto& [path, file] : model_files) {
    files_.push_back(path);
    named[file.first] = file.second;
  }
  for (const auto& [name, digest] : named) model_files_text_ += name + " " + digest + "\n";
}

// Run `index` records other signals than run 0: the swept key that
// changes the model is blamed.
void Experiment::ThrowOtherRecording(std::uint64_t index) const {
  SweptKey key = sweep_.keys().front();
  for (const SweptKey& k : sweep_.keys()) {
    if (k.path.rfind("model", 0) == 0) {
      key = k;
      break;
    }
  }
  throw InputError(key.where, key.path,
                   "run " + std::to_string(index) +
                       " records other signals and metrics than run 0 (a different model "
                       "or joint model); a results file holds one kind: split the sweep "
                       "into one experiment per model");
}

ExperimentDocument Experiment::Reassemble() const {
  return AssembleDocument(
      document_.files.front(),
      [this](const std::string& file, const SourceLocation& asked_from, const std::string& key) {
        const auto it = texts_.find(file);
        if (it == texts_.end()) return ReadTextFile(file, asked_from, key);
        return it->second;
      },
      sets_);
}

std::vector<Override> Experiment::OwnOverrides(std::uint64_t index) const {
  // The sweep's value nodes are shared by all threads: each run takes copies
  // (under a lock: some const reads of yaml-cpp nodes update caches).
  std::vector<Override> overrides = sweep_.Run(index);
  static std::mutex clone_mutex;
  const std::lock_guard<std::mutex> lock(clone_mutex);
  for (Override& o : overrides) o.value.reset(YAML::Clone(o.value));
  return overrides;
}

LoadedRun Experiment::Finish(ExperimentConfig config, const YamlReader& reader, bool patched,
                             bool check) const {
  LoadedRun run;
  run.config = std::move(config);
  run.model_files = ReadModelFiles(run.config, source_path(), reader);
  if (check) CheckExperiment(run.config, reader, patched && base_has_command_, allow_long_);
  run.layout = LayoutOf(run.config, reader);
  if (check) CheckRecording(run.config, reader, *run.layout);
  if (run.config.name.empty()) {
    run.config.name = std::filesystem::path(source_path()).stem().string();
  }
  run.resolved_text = YamlWriter::Write(run.config);
  run.id = HexId(Fnv1a64(run.resolved_text + ModelFilesIdText(run.model_files)));
  run.seed = Fnv1a64(run.id);
  // Swept keys' values as resolved (defaults included); a key that is a
  // whole section shows its resolved keys.
  const std::map<std::string, std::string> resolved = FlatValues::Collect(run.config);
  for (const SweptKey& key : recorded_keys_) {
    const auto it = resolved.find(key.path);
    if (it != resolved.end()) {
      run.swept_values.push_back(it->second);
      continue;
    }
    std::string text;
    const std::string prefix = key.path + ".";
    for (auto leaf = resolved.lower_bound(prefix);
         leaf != resolved.end() && leaf->first.rfind(prefix, 0) == 0; ++leaf) {
      text += (text.empty() ? "" : ", ") + leaf->first.substr(prefix.size()) + ": " + leaf->second;
    }
    run.swept_values.push_back("{" + text + "}");
  }
  return run;
}

std::shared_ptr<const sim::ModelLayout> Experiment::LayoutOf(const ExperimentConfig& config,
                                                             const YamlReader& reader) const {
  const std::string key =
      std::visit([](const auto& model) { return model.LayoutKey(); }, config.model);
  {
    const std::lock_guard<std::mutex> lock(layouts_->mutex);
    const auto known = layouts_->by_key.find(key);
    if (known != layouts_->by_key.end()) return known->second;
  }
  std::shared_ptr<const sim::ModelLayout> layout;
  try {
    layout = std::visit([](const auto& model) { return model.Layout(); }, config.model);
    sim::CheckMetricSignals(layout->metrics, layout->channels);
  } catch (const sim::MissingSignal& e) {
    throw InputError(reader.Locate("model.type"), "model.type", e.what());
  }
  const std::lock_guard<std::mutex> lock(layouts_->mutex);
  // (Another thread may have learned it meanwhile: the first one stays.)
  return layouts_->by_key.emplace(key, std::move(layout)).first->second;
}

LoadedRun Experiment::LoadRunFromDocument(std::uint64_t index) const {
  return ReadDocumentWith(OwnOverrides(index), !runs_checked_);
}

// Read from the whole document: every key keeps its location for errors.
LoadedRun Experiment::ReadDocumentWith(const std::vector<Override>& overrides, bool check) const {
  ExperimentDocument document = Reassemble();
  YAML::Node root = document.root;
  root.remove("sweep");
  root.remove("search");
  for (const Override& o : overrides) {
    SetPath(root, o.path, o.value, o.where, document.provenance);
  }
  ExperimentConfig config;
  YamlReader reader(document.provenance, root);
  reader.ReadRoot(config);
  return Finish(std::move(config), reader, /*patched=*/false, check);
}

LoadedRun Experiment::LoadWith(std::uint64_t index, std::vector<Override> extra, bool check) const {
  // A run that only sets values is the base configuration patched with them
  // (no YAML parsing); one that switches a `type` or sets a whole mapping
  // is read from its document.
  std::vector<Override> overrides = OwnOverrides(index);
  for (Override& o : extra) overrides.push_back(std::move(o));
  const bool patchable =
      base_config_ && std::none_of(overrides.begin(), overrides.end(), [](const Override& o) {
        return o.value.IsMap() || o.path == "type" || o.path.ends_with(".type") ||
               o.path.find(".type.") != std::string::npos || o.path == "extends";
      });
  if (patchable) {
    try {
      YAML::Node patch(YAML::NodeType::Map);
      Provenance provenance(source_path());
      for (const Override& o : overrides) SetPath(patch, o.path, o.value, o.where, provenance);
      ExperimentConfig config = *base_config_;
      YamlReader reader(provenance, patch, /*patch=*/true);
      reader.ReadRoot(config);
      LoadedRun run = Finish(std::move(config), reader, /*patched=*/true, check);
      run.read_as_patch = true;
      return run;
    } catch (const InputError&) {
      // Reported from the whole document, where every key has its location.
    }
  }
  return ReadDocumentWith(overrides, check);
}

LoadedRun Experiment::LoadRun(std::uint64_t index) const {
  return LoadWith(index, {}, !runs_checked_);
}

LoadedRun Experiment::LoadPoint(std::uint64_t index, const std::vector<double>& values) const {
  std::vector<Override> extra;
  for (std::size_t k = 0; k < values.size(); ++k) {
    const SearchParameter& parameter = search_->parameters[k];
    extra.push_back({parameter.path, YAML::Node(values[k]), parameter.where});
  }
  return LoadWith(index, std::move(extra), /*check=*/true);
}

namespace {

// The experiment built by `load`, with an allocation failure (a file whose
// nodes exceed the memory the process may use) as bad input at its file.
template <class Load>
Experiment LoadWithin(const std::string& path, Load load) {
  try {
    return load();
  } catch (const std::bad_alloc&) {
    throw InputError(SourceLocation{path, 0, 0}, "",
                     "out of memory while reading the experiment: its YAML (or its sweep) is "
                     "larger than this process may hold");
  }
}

}  // namespace

Experiment Experiment::Load(const std::string& path, const LoadOptions& options) {
  return LoadWithin(path, [&] { return Experiment(path, ReadTextFile, options); });
}

Experiment Experiment::LoadText(const std::string& text, const std::string& label,
                                const LoadOptions& options) {
  return LoadWithin(label, [&] {
    return Experiment(
        label,
        [&](const std::string& file, const SourceLocation& asked_from, const std::string& key) {
          return file == label ? text : ReadTextFile(file, asked_from, key);
        },
        options);
  });
}

LoadedExperiment LoadExperimentText(const std::string& text, const std::string& label) {
  const Experiment experiment = Experiment::LoadText(text, label);
  return {experiment.first(), label, text, experiment.LoadRun(0).resolved_text};
}

LoadedExperiment LoadExperiment(const std::string& path) {
  const Experiment experiment = Experiment::Load(path);
  return {experiment.first(), path, experiment.source_text(), experiment.LoadRun(0).resolved_text};
}

}  // namespace aquasim::config
