// `aquasim plan`: list the runs a sweep expands to, without simulating.
#include <cstdio>
#include <iostream>

#include "cli/commands.h"
#include "cli/load_flags.h"
#include "common/errors.h"
#include "config/experiment_loader.h"
#include "runner/run_experiment.h"
#include "search/search_plan.h"

namespace aquasim::cli {
namespace {

struct PlanOptions {
  std::string experiment;
  LoadFlags load;
  bool count_only = false;
};

// A search: what each search does, and its worst case.
int PlanSearch(const config::Experiment& experiment, const PlanOptions& options) {
  const config::SearchSpec& spec = *experiment.search();
  const int threads = Threads(0);
  const int per_round = search::PointsPerRound(spec, threads);
  const search::SearchCost cost = search::WorstCase(spec, per_round);
  const std::uint64_t searches = experiment.RunCount();
  if (!options.count_only) {
    std::printf("%s", search::DescribeSearch(spec, experiment.layout().metrics, per_round).c_str());
    if (spec.kind == config::SearchSpec::Kind::kBisect && spec.points_per_round == 0) {
      std::printf("  (points_per_round 0: %d, the threads of this machine; -j decides)\n", threads);
    }
  }
  std::printf("%s: %llu search%s (one per run of the sweep above), at most %llu runs\n",
              experiment.name().c_str(), static_cast<unsigned long long>(searches),
              searches == 1 ? "" : "es", static_cast<unsigned long long>(cost.runs * searches));
  return kExitOk;
}

int Plan(const PlanOptions& options) {
  config::LoadOptions load = options.load.ToLoadOptions(Threads(0));
  load.check_first_run_only = options.count_only;
  const config::Experiment experiment = config::Experiment::Load(options.experiment, load);
  const auto& keys = experiment.sweep().keys();
  if (!options.count_only) {
    std::printf("%8s  %-16s", "index", "id");
    for (const auto& key : keys) std::printf("  %s", key.path.c_str());
    std::printf("\n");
    for (std::uint64_t i = 0; i < experiment.RunCount(); ++i) {
      const config::LoadedRun run = experiment.LoadRun(i);
      std::printf("%8llu  %-16s", static_cast<unsigned long long>(i), run.id.c_str());
      // (A search's keys follow the sweep's: their values are the search's to choose.)
      for (std::size_t k = 0; k < keys.size(); ++k)
        std::printf("  %s", run.swept_values[k].c_str());
      std::printf("\n");
    }
  }
  if (experiment.search()) return PlanSearch(experiment, options);
  std::printf("%s: %llu run%s\n", experiment.name().c_str(),
              static_cast<unsigned long long>(experiment.RunCount()),
              experiment.RunCount() == 1 ? "" : "s");
  return kExitOk;
}

}  // namespace

void AddPlanCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<PlanOptions>();
  CLI::App* plan = app.add_subcommand(
      "plan",
      "List the runs an experiment's sweep expands to (index, run id, the swept\n"
      "values) and their count, without simulating. Every run is checked as\n"
      "`aquasim run` would check it. For a search: what it does (bracket, grid,\n"
      "criterion; or method, box, budget) and the most runs it can take.\n\n"
      "  aquasim plan experiments/thesis/fig6_3.yaml\n"
      "  aquasim plan --count study.yaml --set sweep.random.count=500\n\n"
      "Exit codes: 0 ok, 2 bad input.");
  plan->add_option("experiment", options->experiment, "experiment file (YAML)")->required();
  AddLoadFlags(*plan, options->load);
  plan->add_flag("--count", options->count_only,
                 "print only the number of runs (the sweep's structure; only run 0 is checked)");
  plan->callback([options, &exit_code] { exit_code = Plan(*options); });
}

}  // namespace aquasim::cli
