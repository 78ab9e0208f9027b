// Single-run cost of the thesis's Figure 6.5b run (Euler, 1 ms, 60 s): the
// whole run as `aquasim run` does it (simulation, metrics, recording every
// signal at 10 ms), the same without recording, and writing the run into a
// results file at several compression levels.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>

#include "config/experiment_loader.h"
#include "integrators/explicit_euler.h"
#include "io/results_writer.h"
#include "models/joint_actuator/joint_actuator.h"
#include "runner/run_experiment.h"

namespace {

using namespace aquasim;

const config::ExperimentConfig& Fig65b() {
  static const config::Experiment experiment = config::Experiment::Load(
      std::string(AQUASIM_SOURCE_DIR) + "/experiments/thesis/fig6_5b.yaml");
  return experiment.first();
}

void CountSteps(benchmark::State& state, std::uint64_t steps) {
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  // Simulated seconds per wall second, inverted: wall seconds per simulated second.
  state.counters["wall s per sim s"] =
      benchmark::Counter(60.0 * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// The run as the runner does it: 11 signals every 10 ms, metrics every tick.
void BM_Fig65bRun(benchmark::State& state) {
  const config::ExperimentConfig& config = Fig65b();
  std::uint64_t steps = 0;
  for (auto _ : state) {
    const sim::RunResult result = runner::RunExperiment(config);
    steps += result.stats.steps;
    benchmark::DoNotOptimize(result.columns.data());
  }
  CountSteps(state, steps);
}
BENCHMARK(BM_Fig65bRun)->Unit(benchmark::kMillisecond);

// The same run recording nothing (metrics still measured).
void BM_Fig65bRunWithoutRecording(benchmark::State& state) {
  const config::ExperimentConfig config = Fig65b();  // each thread its own copy
  const auto& params = std::get<config::JointActuatorModel>(config.model);
  sim::SimulationSettings settings;
  settings.ticks = config::StopTicks(config);
  settings.sample_every = config::TicksPerSample(config);
  std::uint64_t steps = 0;
  for (auto _ : state) {
    joint_actuator::SampledJointActuator model(params, params.command);
    integrators::ExplicitEuler euler(1);
    const sim::RunResult result = sim::Simulate(model, euler, settings, {});
    steps += result.stats.steps;
    benchmark::DoNotOptimize(result.metrics.run.data());
  }
  CountSteps(state, steps);
}
BENCHMARK(BM_Fig65bRunWithoutRecording)
    ->Unit(benchmark::kMillisecond)
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime();

// Runs `config` as `aquasim run` does, per iteration, and reports the
// solver's steps and right-hand-side evaluations per run.
void RunCountingSolverWork(benchmark::State& state, const config::ExperimentConfig& config) {
  std::uint64_t steps = 0, rhs = 0;
  for (auto _ : state) {
    const sim::RunResult result = runner::RunExperiment(config);
    steps += result.stats.steps;
    rhs += result.stats.rhs_evaluations;
    benchmark::DoNotOptimize(result.columns.data());
  }
  state.counters["steps"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kAvgIterations);
  state.counters["rhs"] =
      benchmark::Counter(static_cast<double>(rhs), benchmark::Counter::kAvgIterations);
}

// The Figure 6.5b run in the continuous controller form (docs/model.md, "Continuous controller")
// with CVODE BDF at rtol 1e-6 (atol 1e-9), as `aquasim run` does it, every
// signal every 10 ms; the control period is 10 ms (metrics and samples only:
// the controller is analog); range(0) = 0: BDF, 1: Adams, 2: Adams with
// fixed-point iteration. Target (issue 5): under 2 ms.
void BM_Fig65bContinuousCvode(benchmark::State& state) {
  config::LoadOptions options;
  options.sets = {"model.controller=continuous", "model.control_period=0.01",
                  std::string("integrator={type: cvode, rtol: 1.0e-6, atol: 1.0e-9, method: ") +
                      (state.range(0) == 0 ? "bdf" : "adams") +
                      (state.range(0) == 2 ? ", nonlinear_solver: fixed_point}" : "}")};
  const config::Experiment experiment = config::Experiment::Load(
      std::string(AQUASIM_SOURCE_DIR) + "/experiments/thesis/fig6_5b.yaml", options);
  RunCountingSolverWork(state, experiment.first());
}
BENCHMARK(BM_Fig65bContinuousCvode)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Storing one run (11 signals × 6001 samples) at compression level range(0).
void BM_WriteRun(benchmark::State& state) {
  const config::ExperimentConfig& config = Fig65b();
  const sim::RunResult result = runner::RunExperiment(config);
  const std::size_t runs = 64;
  io::ResultsHeader header;
  const auto layout = std::visit([](const auto& model) { return model.Layout(); }, config.model);
  header.channels = runner::RecordedChannels(config, *layout);
  header.metrics = layout->metrics;
  header.run_count = runs;
  header.max_samples = result.samples;
  header.sample_period = config.output.sample_period;
  header.compression = static_cast<int>(state.range(0));
  const std::string path = (std::filesystem::temp_directory_path() / "aquasim_bench.h5").string();
  std::uint64_t bytes = 0;
  for (auto _ : state) {
    state.PauseTiming();
    io::ResultsWriter writer(path, header);
    io::RunRecord record;
    record.result = result;
    state.ResumeTiming();
    for (std::size_t i = 0; i < runs; ++i) {
      record.index = i;
      writer.WriteRun(record);
    }
    writer.Commit();
    state.PauseTiming();
    bytes += std::filesystem::file_size(path);
    state.ResumeTiming();
  }
  std::remove(path.c_str());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * runs));
  state.counters["file bytes/run"] =
      static_cast<double>(bytes) / static_cast<double>(state.iterations() * runs);
  state.counters["raw bytes/run"] =
      static_cast<double>(result.samples * result.columns.size() * sizeof(double));
}
BENCHMARK(BM_WriteRun)->Arg(0)->Arg(1)->Arg(4)->Unit(benchmark::kMillisecond);

// The hexapod drop test (C++ droptest springs K 500, D 50, level, 20 s
// simulated) at an update step of range(0) µs, every signal every 50 ms.
void BM_DropTest(benchmark::State& state) {
  const double dt = static_cast<double>(state.range(0)) * 1e-6;
  config::LoadOptions options;
  options.sets = {"model.update_period=" + std::to_string(dt), "output.sample_period=0.05"};
  static const std::string path =
      std::string(AQUASIM_SOURCE_DIR) + "/experiments/studies/base/droptest.yaml";
  const config::Experiment experiment = config::Experiment::Load(path, options);
  config::ExperimentConfig config = experiment.first();
  config.stop.time = 20.0;
  std::uint64_t steps = 0;
  double simulated = 0.0;  // a run that fails stops early
  for (auto _ : state) {
    const sim::RunResult result = runner::RunExperiment(config);
    steps += result.stats.steps;
    simulated += result.end_time;
    benchmark::DoNotOptimize(result.columns.data());
  }
  state.counters["steps/s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["sim s per wall s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DropTest)->Arg(1000)->Arg(10000)->Arg(50000)->Unit(benchmark::kMillisecond);

// The C++ droptest (K 500, D 50, level, from the touching height), 10 s,
// leg forces continuous with touchdown and release located by CVODE at
// rtol 1e-6 and atol 1e-7 (0.1 µm, 0.1 µm/s: the states near zero of a
// level drop need no nanometres) (range(0) = 0: BDF, 1: Adams), every
// signal every 0.1 s; metrics and the legs' outputs every 0.1 s (range(1) =
// 0) or 10 ms (1). Target (issue 5): under 5 ms.
void BM_DropTestContinuousCvode(benchmark::State& state) {
  config::LoadOptions options;
  options.sets = {"model.leg_forces=continuous",
                  "model.update_period=" + std::string(state.range(1) == 0 ? "0.1" : "0.01"),
                  std::string("integrator={type: cvode, rtol: 1.0e-6, atol: 1.0e-7, method: ") +
                      (state.range(0) == 0 ? "bdf" : "adams") + "}"};
  const config::Experiment experiment = config::Experiment::Load(
      std::string(AQUASIM_SOURCE_DIR) + "/experiments/studies/base/droptest.yaml", options);
  RunCountingSolverWork(state, experiment.first());
}
BENCHMARK(BM_DropTestContinuousCvode)
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Unit(benchmark::kMillisecond);

// Runs `config` once per iteration, counting simulated seconds per wall second.
void RunCountingSimulatedTime(benchmark::State& state, const config::ExperimentConfig& config) {
  double simulated = 0.0;
  for (auto _ : state) {
    const sim::RunResult result = runner::RunExperiment(config);
    simulated += result.end_time;
    benchmark::DoNotOptimize(result.columns.data());
  }
  state.counters["sim s per wall s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}

// The servo robot walking (experiments/walking/tripod_flat.yaml: tripod,
// 10 cm/s, drivers and leg forces every 1 ms, joints' damping implicit),
// 20 s, every signal every 0.1 s; metrics at every update. Target
// (issue 16): at most 2 ms of wall time per simulated second.
void BM_Walk(benchmark::State& state) {
  config::LoadOptions options;
  options.sets = {"output.sample_period=0.1"};
  const config::Experiment experiment = config::Experiment::Load(
      std::string(AQUASIM_SOURCE_DIR) + "/experiments/walking/tripod_flat.yaml", options);
  RunCountingSimulatedTime(state, experiment.first());
}
BENCHMARK(BM_Walk)->Unit(benchmark::kMillisecond);

// A 10 s servo drop (0.1 m, the servo studies' stance and gains) with the
// drivers and leg forces every 1 ms, the joints' damping implicit
// (held_implicit: the inertialess servos' held forces diverge at 1 ms),
// inertialess (range(0) = 0) or with the rotors' inertia (1), every signal
// every 10 ms. Target (issue 17): the rotors at most 3x the inertialess.
void BM_ServoDrop(benchmark::State& state) {
  config::LoadOptions options;
  options.sets = {"model.update_period=0.001", "model.joints.control_period=0.001",
                  "model.leg_forces=held_implicit", "stop.time=10"};
  if (state.range(0) == 1) options.sets.push_back("model.joints.rotor_inertia={}");
  const config::Experiment experiment = config::Experiment::Load(
      std::string(AQUASIM_SOURCE_DIR) + "/experiments/studies/base/servo_droptest.yaml", options);
  RunCountingSimulatedTime(state, experiment.first());
}
BENCHMARK(BM_ServoDrop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
