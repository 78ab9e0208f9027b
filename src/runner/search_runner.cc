// Rounds of searches on the worker pool (see search_runner.h).
#include "runner/search_runner.h"

#include <cstdlib>
#include <map>
#include <memory>

#include "common/errors.h"
#include "common/run_ranges.h"
#include "config/number_format.h"
#include "io/results_merge.h"
#include "io/results_reader.h"
#include "runner/run_experiment.h"
#include "runner/sweep_runner.h"
#include "search/search_plan.h"

namespace aquasim::runner {
namespace {

// A run kept in the journal: its id and what the search learns from it.
struct KeptRun {
  std::string id;
  search::Evaluation evaluation;
};

sim::RunStatus StatusFromName(const std::string& name) {
  if (name == "ok") return sim::RunStatus::kOk;
  if (name == "failed") return sim::RunStatus::kFailed;
  return sim::RunStatus::kIncomplete;
}

// Every run the journal's batches hold, with its metrics.
std::map<std::uint64_t, KeptRun> ReadKeptRuns(const RunJournal& journal,
                                              const sim::MetricsLayout& layout) {
  std::map<std::uint64_t, KeptRun> kept;
  for (const io::ResultsPart& part : journal.parts()) {
    const io::ResultsSummary summary = io::ReadResultsSummary(part.path);
    std::map<std::uint64_t, std::size_t> row_of;
    for (std::size_t r = 0; r < summary.runs.size(); ++r) {
      const io::RunSummary& run = summary.runs[r];
      KeptRun& entry = kept[run.index];
      entry.id = run.id;
      entry.evaluation.status = StatusFromName(run.status);
      entry.evaluation.message = run.message;
      for (const auto& column : layout.run) {
        const io::TableColumn* values = summary.metrics.Find(column.name);
        entry.evaluation.run.push_back(values != nullptr ? values->numbers.at(r) : search::kNaN);
      }
    }
    const io::TableColumn* item_run = summary.item_metrics.Find("run");
    for (std::size_t row = 0; item_run != nullptr && row < summary.item_metrics.rows; ++row) {
      std::vector<double> item;
      for (const auto& column : layout.item) {
        const io::TableColumn* values = summary.item_metrics.Find(column.name);
        item.push_back(values != nullptr ? values->numbers[row] : search::kNaN);
      }
      kept[static_cast<std::uint64_t>(item_run->numbers[row])].evaluation.items.push_back(item);
    }
  }
  return kept;
}

search::Evaluation EvaluationOf(const io::RunRecord& record) {
  return {record.result.status, record.result.message, record.result.metrics.run,
          record.result.metrics.items};
}

// A point of the round being run: whose it is, where.
struct PlannedRun {
  std::size_t search = 0;
  search::Point values;
};

class SearchRounds {
 public:
  SearchRounds(const config::Experiment& experiment, io::ResultsHeader header,
               const std::string& output, const SearchRunSettings& settings, std::ostream& notes);
  SearchRunOutcome Run();

 private:
  // The next round's points, in search order; false when every search ended.
  bool Plan();
  // Runs the round's points the journal lacks; false if stopped.
  bool RunRound(std::uint64_t first, std::vector<search::Evaluation>& evaluations);
  void Report(std::uint64_t first, const std::vector<search::Evaluation>& evaluations);
  io::SearchTables Tables() const;
  void BuildOutput(std::uint64_t total, const io::SearchTables& tables);
  void Count(sim::RunStatus status);

  const config::Experiment& experiment_;
  const config::SearchSpec& spec_;
  const sim::MetricsLayout& layout_;
  io::ResultsHeader header_;
  std::string output_;
  const SearchRunSettings& settings_;
  int points_per_round_;
  RunJournal journal_;
  std::map<std::uint64_t, KeptRun> kept_;
  std::vector<std::unique_ptr<search::Search>> searches_;
  std::vector<std::vector<std::uint64_t>> runs_of_;  // each search's runs, in order
  std::vector<PlannedRun> round_;
  std::vector<io::SearchEvaluationRow> rows_;
  SearchRunOutcome outcome_;
  int round_number_ = 0;
};

constexpr const char* kPointsLine = "search points a round: ";

std::string ManifestOf(const config::Experiment& experiment, int points_per_round) {
  return JournalManifest(experiment.merged_text(), experiment.model_files_text(), "search", 0, 0) +
         kPointsLine + std::to_string(points_per_round) + "\n";
}

// Points a round: the spec's; with points_per_round 0 the threads', unless
// a resume finds checkpoints made with another count — then theirs, so
// that the resumed search is the one that was started (-j then decides
// only how many run at once).
int PointsPerRoundOf(const config::SearchSpec& spec, const std::string& output,
                     const SearchRunSettings& settings, std::ostream& notes) {
  const int threads = search::PointsPerRound(spec, settings.jobs);
  if (spec.points_per_round > 0 || settings.resume == ResumeMode::kRefuse) return threads;
  const std::string manifest = ExistingManifest(output);
  const std::size_t at = manifest.find(kPointsLine);
  if (at == std::string::npos) return threads;
  const int kept = std::atoi(manifest.c_str() + at + std::string(kPointsLine).size());
  if (kept < 1 || kept == threads) return threads;
  notes << "aquasim: note: resuming the search with " << kept
        << " points a round, as its checkpoints were made (points_per_round 0 took the -j of "
           "the first run; this -j "
        << settings.jobs << " sets only how many run at once)\n";
  return kept;
}

SearchRounds::SearchRounds(const config::Experiment& experiment, io::ResultsHeader header,
                           const std::string& output, const SearchRunSettings& settings,
                           std::ostream& notes)
    : experiment_(experiment),
      spec_(*experiment.search()),
      layout_(experiment.layout().metrics),
      header_(std::move(header)),
      output_(output),
      settings_(settings),
      points_per_round_(PointsPerRoundOf(spec_, output, settings, notes)),
      journal_(output, ManifestOf(experiment, points_per_round_), settings.resume, notes) {
  kept_ = ReadKeptRuns(journal_, layout_);
  for (std::uint64_t s = 0; s < experiment.RunCount(); ++s) {
    searches_.push_back(search::MakeSearch(spec_, layout_, points_per_round_));
  }
  runs_of_.resize(searches_.size());
  // Every batch claims the worst case as its sweep's size (the same in all).
  header_.total_runs = search::WorstCase(spec_, points_per_round_).runs * experiment.RunCount();
}

bool SearchRounds::Plan() {
  round_.clear();
  for (std::size_t s = 0; s < searches_.size(); ++s) {
    for (search::Point& point : searches_[s]->NextRound()) round_.push_back({s, std::move(point)});
  }
  return !round_.empty();
}

void SearchRounds::Count(sim::RunStatus status) {
  if (status == sim::RunStatus::kOk) ++outcome_.ok;
  if (status == sim::RunStatus::kFailed) ++outcome_.failed;
  if (status == sim::RunStatus::kIncomplete) ++outcome_.incomplete;
}

bool SearchRounds::RunRound(std::uint64_t first, std::vector<search::Evaluation>& evaluations) {
  evaluations.assign(round_.size(), {});
  RunRanges missing;
  for (std::size_t i = 0; i < round_.size(); ++i) {
    const auto found = kept_.find(first + i);
    if (found == kept_.end()) {
      missing.Append(first + i);
      continue;
    }
    // A kept run must be the point the replayed search asks for.
    const config::LoadedRun run = experiment_.LoadPoint(round_[i].search, round_[i].values);
    if (run.id != found->second.id) {
      throw InputError(SourceLocation{journal_.directory(), 0, 0}, "--resume",
                       "the kept run " + std::to_string(first + i) + " (" + found->second.id +
                           ") is not the point the search asks for now (" + run.id + "); remove " +
                           journal_.directory() + " to start again");
    }
    evaluations[i] = found->second.evaluation;
    Count(evaluations[i].status);
    ++outcome_.reused;
  }
  if (missing.empty()) return true;
  io::ResultsHeader header = header_;
  header.run_count = missing.size();
  const std::string path = journal_.BatchPath(missing.ranges().front().first);
  io::ResultsWriter batch(path, header);
  SweepCallbacks callbacks;
  callbacks.write = [&](io::RunRecord&& record) {
    evaluations[record.index - first] = EvaluationOf(record);
    Count(record.result.status);
    if (settings_.on_run) settings_.on_run(record);
    batch.WriteRun(record);
  };
  callbacks.prepare = settings_.prepare;
  callbacks.stop = settings_.stop;
  const RunLoader load = [&](std::uint64_t index) {
    const PlannedRun& planned = round_[index - first];
    return experiment_.LoadPoint(planned.search, planned.values);
  };
  const SweepCounts counts = RunSweep(load, missing, settings_.jobs, callbacks);
  if (batch.rows_written() > 0) {
    batch.Commit();
    journal_.Add(path);
  }
  return !counts.stopped;
}

void SearchRounds::Report(std::uint64_t first, const std::vector<search::Evaluation>& evaluations) {
  // Each search gets its points' evaluations, in its order.
  for (std::size_t s = 0; s < searches_.size(); ++s) {
    std::vector<search::Evaluation> own;
    std::vector<std::uint64_t> indices;
    for (std::size_t i = 0; i < round_.size(); ++i) {
      if (round_[i].search != s) continue;
      own.push_back(evaluations[i]);
      indices.push_back(first + i);
    }
    if (own.empty()) continue;
    for (const std::uint64_t index : indices) runs_of_[s].push_back(index);
    for (const search::SearchRow& row : searches_[s]->Report(own)) {
      io::SearchEvaluationRow out;
      out.search = s;
      out.run = runs_of_[s][static_cast<std::size_t>(row.evaluation)];
      out.round = row.round;
      out.point = row.point;
      out.start = row.start;
      out.values = row.values;
      out.value = row.value;
      out.accepted = row.accepted;
      out.violation = row.violation;
      out.bracket_low = row.low;
      out.bracket_high = row.high;
      out.best = row.best;
      rows_.push_back(out);
    }
  }
}

io::SearchTables SearchRounds::Tables() const {
  io::SearchTables tables;
  for (const auto& p : spec_.parameters) tables.parameters.push_back(p.path);
  std::string parameters;
  for (const auto& p : tables.parameters) parameters += (parameters.empty() ? "" : ",") + p;
  tables.attributes = {{"kind", spec_.KindName()},
                       {"parameters", parameters},
                       {"criterion", search::DescribeCriteria(spec_, layout_)},
                       {"plan", search::DescribeSearch(spec_, layout_, points_per_round_)}};
  tables.evaluations = rows_;
  for (std::size_t s = 0; s < searches_.size(); ++s) {
    const search::SearchAnswer answer = searches_[s]->Answer();
    io::SearchAnswerRow row;
    row.search = s;
    row.found = answer.found;
    row.outcome = answer.outcome;
    row.run =
        answer.evaluation >= 0
            ? static_cast<std::int64_t>(runs_of_[s][static_cast<std::size_t>(answer.evaluation)])
            : -1;
    row.values =
        answer.found ? answer.values : std::vector<double>(spec_.parameters.size(), search::kNaN);
    row.value = answer.value;
    row.bracket_low = answer.low;
    row.bracket_high = answer.high;
    row.evaluations = answer.evaluations;
    row.rounds = answer.rounds;
    tables.answers.push_back(row);
  }
  return tables;
}

void SearchRounds::BuildOutput(std::uint64_t total, const io::SearchTables& tables) {
  io::ResultsHeader header = header_;
  header.run_count = total;
  header.total_runs = total;
  io::ResultsWriter writer(output_, header);
  for (const io::ResultsPart& part : io::PlanMerge(journal_.parts(), 0, total)) {
    io::CopyRuns(part, writer);
  }
  writer.WriteSearch(tables);
  writer.Commit();
}

SearchRunOutcome SearchRounds::Run() {
  std::uint64_t next = 0;
  std::vector<search::Evaluation> evaluations;
  while (Plan()) {
    const std::uint64_t first = next;
    next += round_.size();
    if (!RunRound(first, evaluations)) {
      outcome_.interrupted = true;
      outcome_.runs = journal_.completed_runs();
      return outcome_;
    }
    Report(first, evaluations);
    ++round_number_;
  }
  outcome_.runs = next;
  const io::SearchTables tables = Tables();
  for (std::size_t s = 0; s < searches_.size(); ++s)
    outcome_.answers.push_back(searches_[s]->Answer());
  BuildOutput(next, tables);
  journal_.Remove();
  return outcome_;
}

}  // namespace

SearchRunOutcome RunSearches(const config::Experiment& experiment, io::ResultsHeader header,
                             const std::string& output_path, const SearchRunSettings& settings,
                             std::ostream& notes) {
  SearchRounds rounds(experiment, std::move(header), output_path, settings, notes);
  return rounds.Run();
}

}  // namespace aquasim::runner
