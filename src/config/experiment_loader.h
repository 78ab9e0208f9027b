// Loads an experiment: the document (extends chain merged, --set applied),
// its sweep, and each run's configuration read strictly into
// ExperimentConfig and checked across keys (model validate(), sampling on
// the control grid, known signals). Every error is an InputError with
// file:line:column and key path; nothing is run or written. Every run of the
// sweep is checked when the experiment is loaded.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "config/document.h"
#include "config/experiment_config.h"
#include "config/model_files.h"
#include "config/search_spec.h"
#include "config/sweep.h"
#include "config/yaml_reader.h"

namespace aquasim::config {

struct LoadOptions {
  std::vector<std::string> sets;  // "key.path=value" from --set
  bool allow_large = false;       // allow more than kMaxRunsWithoutAllowLarge runs
  bool allow_long = false;        // allow runs of more than kMaxTicksWithoutAllowLong ticks
  // Threads that check the sweep's runs at load (the runs' own checks, a
  // gait's reach over its cycles among them, can cost milliseconds each).
  // The outcome is the same whatever the count: the error of the lowest
  // failing run.
  int check_threads = 1;
  // Check run 0 alone (the count of a sweep is its structure's: `plan
  // --count` of a million runs answers at once); nothing may be run then.
  bool check_first_run_only = false;
};

// Control ticks a run may take without --allow-long: at 1-3 µs a tick, a
// few minutes of CPU time; beyond it a typo (a period of 1e-7 s) is likely.
inline constexpr long long kMaxTicksWithoutAllowLong = 100000000;

// One run, fully resolved.
struct LoadedRun {
  ExperimentConfig config;
  std::string resolved_text;              // every key with its value (YAML)
  std::string id;                         // 16 hex digits, a hash of resolved_text
  std::uint64_t seed = 0;                 // for any randomness inside the run, from the id
  std::vector<std::string> swept_values;  // text of each swept key's value
  bool read_as_patch = false;             // the fast path of LoadRun was taken
  std::vector<ModelFile> model_files;     // the files its model read (a height map)
  // What its model records and measures, shared by the runs of equal
  // layout keys (the experiment's: Experiment::layout).
  std::shared_ptr<const sim::ModelLayout> layout;
};

class Experiment {
 public:
  static Experiment Load(const std::string& path, const LoadOptions& options = {});
  static Experiment LoadText(const std::string& text, const std::string& label,
                             const LoadOptions& options = {});

  std::uint64_t RunCount() const { return sweep_.RunCount(); }
  // Run `index` resolved (thread-safe: the experiment is only read). Runs
  // whose overrides only set values are read as a patch over the base
  // configuration; others (and any error) go through the whole document.
  // Every run was checked at load, so the checks are not repeated.
  LoadedRun LoadRun(std::uint64_t index) const;
  // Run `index` read from its whole document (the reference LoadRun agrees with).
  LoadedRun LoadRunFromDocument(std::uint64_t index) const;
  // A search's point: run `index` of the sweep with the searched parameters
  // set to `values` (search().parameters order), checked as a run at load is.
  LoadedRun LoadPoint(std::uint64_t index, const std::vector<double>& values) const;

  // The search, if the experiment has one (RunCount() is then the number
  // of searches: one per run of the sweep).
  const std::optional<SearchSpec>& search() const { return search_; }
  // The keys whose values each run records: the sweep's, then the search's.
  const std::vector<SweptKey>& recorded_keys() const { return recorded_keys_; }

  const std::string& name() const { return name_; }
  const std::string& source_path() const { return document_.files.front(); }
  const std::string& source_text() const { return document_.main_text; }
  // The merged document with the sweep, which reruns the whole experiment.
  const std::string& merged_text() const { return merged_text_; }
  // Every file read: the experiment and its bases (the main file first),
  // then the files the runs' models read (a height map), in path order.
  // For --depfile and the outputs' input check.
  const std::vector<std::string>& files() const { return files_; }
  // The models' files of every run, by path, with their digests ("" when
  // none): what a resume or a merge must find unchanged.
  const std::string& model_files_text() const { return model_files_text_; }
  const Sweep& sweep() const { return sweep_; }
  // Run 0's configuration (the sweep's structure is the same in every run).
  const ExperimentConfig& first() const { return first_.config; }
  // What every run records and measures (run 0's: a sweep cannot change
  // it), learned once.
  const sim::ModelLayout& layout() const { return *first_.layout; }
  // Samples of the longest run.
  std::size_t max_samples() const { return max_samples_; }

 private:
  Experiment(const std::string& path, const TextSource& source, const LoadOptions& options);
  // The steps of loading after the document is assembled: the sweep and
  // its limits, the base without the sweep, every run.
  void ReadSweep(const YAML::Node& sweep, const LoadOptions& options);
  void ReadBase();
  // The search's parameters, metrics and bracket ends (every run of the sweep).
  void ReadSearch(const YAML::Node& search);
  void CheckSearch();
  // Run `index`'s overrides and `extra` ones, read and finished.
  LoadedRun LoadWith(std::uint64_t index, std::vector<Override> extra, bool check) const;
  LoadedRun ReadDocumentWith(const std::vector<Override>& overrides, bool check) const;
  void CheckEveryRun(int threads, bool first_only);
  [[noreturn]] void ThrowOtherRecording(std::uint64_t index) const;
  // The document again, parsed from the texts read at load.
  ExperimentDocument Reassemble() const;
  // The sweep's overrides of run `index`, with values this thread owns.
  std::vector<Override> OwnOverrides(std::uint64_t index) const;
  // Everything after reading: cross-key checks, name, text, id, swept values.
  LoadedRun Finish(ExperimentConfig config, const YamlReader& reader, bool patched,
                   bool check) const;
  // The layout of `config`'s model: learned once per layout key (the runs
  // share it), a declaration bug (a metric reading a signal the model does
  // not have) as bad input at model.type.
  std::shared_ptr<const sim::ModelLayout> LayoutOf(const ExperimentConfig& config,
                                                   const YamlReader& reader) const;

  std::map<std::string, std::string> texts_;  // every file read, by path
  std::vector<std::string> sets_;
  bool allow_long_ = false;
  ExperimentDocument document_;
  Sweep sweep_;
  std::optional<SearchSpec> search_;
  std::vector<SweptKey> recorded_keys_;
  // The document without its sweep, read, when it is complete on its own.
  std::optional<ExperimentConfig> base_config_;
  bool base_has_command_ = false;
  std::string name_;
  std::string merged_text_;
  std::vector<std::string> files_;
  std::string model_files_text_;
  LoadedRun first_;
  struct LayoutMemo {
    std::mutex mutex;  // (runs are checked on several threads)
    std::map<std::string, std::shared_ptr<const sim::ModelLayout>> by_key;
  };
  std::shared_ptr<LayoutMemo> layouts_ = std::make_shared<LayoutMemo>();
  std::size_t max_samples_ = 0;
  // Every run passed its checks at load: LoadRun does not repeat them.
  bool runs_checked_ = false;
};

// Single-run convenience for tests and tools: run 0 of a file or text.
struct LoadedExperiment {
  ExperimentConfig config;
  std::string source_path;
  std::string source_text;
  std::string resolved_text;
};
LoadedExperiment LoadExperiment(const std::string& path);
LoadedExperiment LoadExperimentText(const std::string& text, const std::string& label);

// Control ticks until stop.time and ticks per sample (checked by the loader).
long long StopTicks(const ExperimentConfig& config);
long long TicksPerSample(const ExperimentConfig& config);
double ControlPeriod(const ExperimentConfig& config);
// Samples a run records if it runs to its stop time.
std::size_t SampleCount(const ExperimentConfig& config);
// The most samples a run of this configuration with other values of its
// periods could record (SampleCount on the exact grid).
std::size_t MaxSampleCount(const ExperimentConfig& config);

}  // namespace aquasim::config
