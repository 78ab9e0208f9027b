// Results header of an experiment (see results_header.h).
#include "runner/results_header.h"

#include "runner/run_experiment.h"

namespace aquasim::runner {

io::ResultsHeader MakeResultsHeader(const config::Experiment& experiment,
                                    const std::string& command_line) {
  const config::ExperimentConfig& first = experiment.first();
  io::ResultsHeader header;
  header.experiment_name = experiment.name();
  header.source_path = experiment.source_path();
  header.source_text = experiment.source_text();
  header.merged_text = experiment.merged_text();
  header.resolved_text = experiment.LoadRun(0).resolved_text;
  header.model_files = experiment.model_files_text();
  header.command_line = command_line;
  header.channels = RecordedChannels(first, experiment.layout());
  for (const config::SweptKey& key : experiment.recorded_keys()) {
    header.swept_keys.push_back({key.path, key.numeric});
  }
  header.metrics = experiment.layout().metrics;
  header.run_count = experiment.RunCount();
  header.total_runs = experiment.RunCount();
  header.max_samples = experiment.max_samples();
  header.sample_period = first.output.sample_period;
  header.compression = first.output.compression;
  header.float32_samples = first.output.Float32Samples();
  return header;
}

}  // namespace aquasim::runner
