// `aquasim info`: print the summary of a results file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "cli/commands.h"
#include "common/errors.h"
#include "config/number_format.h"
#include "io/content_checksum.h"
#include "io/results_file.h"
#include "io/results_reader.h"

namespace aquasim::cli {
namespace {

// Runs shown in full before the listing is cut (without --runs).
constexpr std::size_t kRunsShown = 20;

// Which runs `info` lists: those of --runs ("0-4,7"), else the first 20.
class RunSelection {
 public:
  // Parses "A,B,C-D"; throws std::invalid_argument naming the bad part.
  explicit RunSelection(const std::string& text) {
    if (text.empty()) return;
    chosen_ = true;
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      const std::string part = text.substr(start, comma - start);
      const std::size_t dash = part.find('-');
      const std::uint64_t first = Index(part.substr(0, dash), text);
      const std::uint64_t last =
          dash == std::string::npos ? first : Index(part.substr(dash + 1), text);
      if (last < first)
        throw std::invalid_argument("--runs " + text + ": range '" + part + "' runs backwards");
      ranges_.push_back({first, last});
      start = comma + 1;
    }
  }
  bool chosen() const { return chosen_; }
  // The first chosen index that is not among `present` (sorted), if any.
  std::optional<std::uint64_t> FirstMissing(const std::vector<std::uint64_t>& present) const {
    for (const auto& [first, last] : ranges_) {
      const auto begin = std::lower_bound(present.begin(), present.end(), first);
      const auto end = std::upper_bound(present.begin(), present.end(), last);
      // The range is whole when it holds last - first + 1 present indices.
      std::uint64_t expected = first;
      for (auto it = begin; it != end; ++it, ++expected) {
        if (*it != expected) return expected;
      }
      if (expected <= last) return expected;
    }
    return std::nullopt;
  }
  // Whether run `index` (the k-th listed) is shown.
  bool Shows(std::uint64_t index, std::size_t k) const {
    if (!chosen_) return k < kRunsShown;
    return std::any_of(ranges_.begin(), ranges_.end(),
                       [&](const auto& r) { return index >= r.first && index <= r.second; });
  }

 private:
  static std::uint64_t Index(const std::string& digits, const std::string& text) {
    if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos ||
        digits.size() > 18) {
      throw std::invalid_argument("--runs " + text + ": expected run indices like 0,3,5-9, got '" +
                                  digits + "'");
    }
    return std::stoull(digits);
  }
  bool chosen_ = false;
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges_;
};

// How numbers print: to 6 significant digits (%g), or exactly (the
// shortest text that reads back as the file's value: --exact).
enum class Digits { kSix, kExact };

// A table cell: text as it is, numbers as `digits` says.
std::string Cell(const io::TableColumn& column, std::size_t row, Digits digits) {
  if (!column.numeric) return column.texts[row];
  const double value = column.numbers[row];
  if (digits == Digits::kExact) return config::FormatNumber(value);
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

// The run index of row r of a per-run table (its run column, else r).
std::uint64_t RunOfRow(const io::Table& table, std::size_t r) {
  const io::TableColumn* run = table.Find("run");
  return run == nullptr ? r : static_cast<std::uint64_t>(run->numbers[r]);
}

// One line per run: swept values, then the run metrics that apply.
void PrintParametersAndMetrics(const io::ResultsSummary& s, const RunSelection& selection,
                               Digits digits) {
  const std::size_t runs = s.metrics.rows;
  if (runs == 0) return;
  std::printf("  metrics      per run (units: ");
  bool first = true;
  for (const auto& column : s.metrics.columns) {
    if (column.name == "run") continue;
    std::printf("%s%s [%s]", first ? "" : ", ", column.name.c_str(), column.unit.c_str());
    first = false;
  }
  std::printf(")\n");
  std::size_t shown = 0;
  for (std::size_t r = 0; r < runs; ++r) {
    const std::uint64_t index = RunOfRow(s.metrics, r);
    if (!selection.Shows(index, r)) continue;
    ++shown;
    std::printf("    run %llu:", static_cast<unsigned long long>(index));
    if (r < s.parameters.rows) {
      for (const auto& column : s.parameters.columns) {
        std::printf(" %s=%s", column.name.c_str(), Cell(column, r, digits).c_str());
      }
      std::printf(" |");
    }
    for (const auto& column : s.metrics.columns) {
      if (column.name == "run" || (column.numeric && std::isnan(column.numbers[r]))) continue;
      std::printf(" %s=%s", column.name.c_str(), Cell(column, r, digits).c_str());
    }
    std::printf("\n");
  }
  if (shown < runs) {
    std::printf("    ... %zu more runs%s\n", runs - shown,
                selection.chosen() ? "" : " (--runs A,B-C lists others)");
  }

  // Per-move metrics, for the runs shown.
  const io::Table& items = s.item_metrics;
  const io::TableColumn* run_column = items.Find("run");
  if (items.rows == 0 || run_column == nullptr) return;
  std::printf("  %s\n    %4s", items.name.c_str(), "run");
  for (const auto& column : items.columns) {
    if (column.name != "run") std::printf(" %18s", column.name.c_str());
  }
  std::printf("\n    %4s", "");
  for (const auto& column : items.columns) {
    if (column.name != "run") std::printf(" %18s", ("[" + column.unit + "]").c_str());
  }
  std::printf("\n");
  std::map<std::uint64_t, std::size_t> rank;  // a run's place among the listed ones
  for (std::size_t r = 0; r < runs; ++r) rank[RunOfRow(s.metrics, r)] = r;
  for (std::size_t r = 0; r < items.rows; ++r) {
    const auto index = static_cast<std::uint64_t>(run_column->numbers[r]);
    if (!selection.Shows(index, rank.count(index) ? rank[index] : r)) continue;
    std::printf("    %4.0f", run_column->numbers[r]);
    for (const auto& column : items.columns) {
      if (column.name != "run") std::printf(" %18s", Cell(column, r, digits).c_str());
    }
    std::printf("\n");
  }
}

struct InfoOptions {
  bool show_experiment = false;
  bool metrics_only = false;
  Digits digits = Digits::kSix;
  RunSelection runs{""};
};

// A table's rows, every column (a search's evaluations and answers).
void PrintTable(const io::Table& table, const char* indent, Digits digits) {
  std::printf("%s", indent);
  for (const auto& column : table.columns) std::printf("  %s", column.name.c_str());
  std::printf("\n");
  for (std::size_t r = 0; r < table.rows; ++r) {
    std::printf("%s", indent);
    for (const auto& column : table.columns) {
      std::printf("  %s", Cell(column, r, digits).c_str());
    }
    std::printf("\n");
  }
}

// The answer of each search, then how it was reached.
void PrintSearch(const io::ResultsSummary& s, Digits digits) {
  if (s.search_kind.empty()) return;
  std::printf("  search       %s: %s\n", s.search_kind.c_str(), s.search_criterion.c_str());
  std::string plan = s.search_plan;
  for (std::size_t at = 0; (at = plan.find('\n', at)) != std::string::npos && at + 1 < plan.size();
       at += 2) {
    plan.insert(at + 1, "    ");
  }
  std::printf("    %s", plan.c_str());
  std::printf("  answers\n");
  PrintTable(s.search_answers, "   ", digits);
  std::printf("  evaluations (in order; run = the /runs index)\n");
  PrintTable(s.search_evaluations, "   ", digits);
}

// The runs: their count by status, and a line each of those --runs shows.
void PrintRuns(const io::ResultsSummary& s, const InfoOptions& options) {
  std::map<std::string, int> statuses;
  int warned = 0;
  for (const auto& run : s.runs) {
    ++statuses[run.status];
    if (!run.warnings.empty()) ++warned;
  }
  std::printf("  runs         %zu (", s.runs.size());
  bool first = true;
  for (const auto& [status, count] : statuses) {
    std::printf("%s%d %s", first ? "" : ", ", count, status.c_str());
    first = false;
  }
  if (warned > 0) std::printf("; %d with warnings", warned);
  std::printf(")");
  if (!s.shard.empty()) {
    std::printf(", shard %s of a %llu-run sweep", s.shard.c_str(),
                static_cast<unsigned long long>(s.total_runs));
  }
  std::printf("\n");
  std::printf("  %6s  %-16s  %-10s  %8s  %10s  %10s  %9s  %s\n", "index", "id", "status", "samples",
              "end [s]", "steps", "wall [s]", "message");
  std::size_t listed = 0, place = 0;
  for (const auto& run : s.runs) {
    if (!options.runs.Shows(run.index, place++)) continue;
    ++listed;
    // A run's warnings after its message (an ok run has none).
    std::string said = run.message;
    if (!run.warnings.empty()) said += (said.empty() ? "warning: " : "; warning: ") + run.warnings;
    std::printf("  %6llu  %-16s  %-10s  %8llu  %10.4g  %10llu  %9.3g  %s\n",
                static_cast<unsigned long long>(run.index), run.id.c_str(), run.status.c_str(),
                static_cast<unsigned long long>(run.samples), run.end_time,
                static_cast<unsigned long long>(run.steps), run.wall_time, said.c_str());
  }

  if (listed < s.runs.size()) {
    std::printf("  ... %zu more runs%s\n", s.runs.size() - listed,
                options.runs.chosen() ? "" : " (--runs A,B-C lists others)");
  }
}

// The recorded signals with their units, and the events of the runs shown.
void PrintSignalsAndEvents(const io::ResultsSummary& s, const InfoOptions& options) {
  std::printf("  signals      %zu, up to %zu samples per run\n", s.signals.size(),
              s.samples_per_run);
  for (const auto& signal : s.signals) {
    std::printf("    %-20s [%s]  %s\n", signal.name.c_str(), signal.unit.c_str(),
                signal.description.c_str());
  }

  std::printf("  events       %zu\n", s.events.size());
  for (const auto& event : s.events) {
    if (options.runs.chosen() ? !options.runs.Shows(event.run, 0) : event.run >= kRunsShown) {
      continue;
    }
    std::printf("    run %llu  t = %10.4f s  %-18s index %3d  value %.6g\n",
                static_cast<unsigned long long>(event.run), event.time, event.kind.c_str(),
                event.index, event.value);
  }
}

void PrintSummary(const io::ResultsSummary& s, const std::string& path,
                  const InfoOptions& options) {
  std::printf("%s: aquasim results, layout version %d\n", path.c_str(), s.layout_version);
  if (options.metrics_only) {
    PrintParametersAndMetrics(s, options.runs, options.digits);
    return;
  }
  std::printf("  experiment   %s (from %s)\n", s.experiment_name.c_str(), s.source_path.c_str());
  std::printf("  written by   aquasim %s, git %s, %s\n", s.program_version.c_str(),
              s.git_revision.c_str(), s.created_utc.c_str());
  std::printf("  command      %s\n", s.command_line.c_str());

  PrintRuns(s, options);
  PrintParametersAndMetrics(s, options.runs, options.digits);
  PrintSearch(s, options.digits);

  PrintSignalsAndEvents(s, options);
  if (options.show_experiment) {
    std::printf("  resolved experiment:\n");
    std::string line;
    for (const char c : s.resolved_text) {
      if (c == '\n') {
        std::printf("    %s\n", line.c_str());
        line.clear();
      } else {
        line += c;
      }
    }
  }
}

// --runs naming a run the file does not hold is refused (it would list
// nothing, silently).
void CheckRunsPresent(const io::ResultsSummary& summary, const std::string& file,
                      const RunSelection& selection, const std::string& text) {
  if (!selection.chosen()) return;
  std::vector<std::uint64_t> present;
  for (const auto& run : summary.runs) present.push_back(run.index);
  std::sort(present.begin(), present.end());
  const auto missing = selection.FirstMissing(present);
  if (!missing) return;
  const std::string held = present.empty() ? std::string("no runs")
                                           : "runs " + std::to_string(present.front()) + "-" +
                                                 std::to_string(present.back());
  throw InputError(
      SourceLocation{"--runs " + text, 0, 0}, "",
      "'" + file + "' holds no run " + std::to_string(*missing) + " (it holds " + held + ")");
}

}  // namespace

void AddInfoCommand(CLI::App& app, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto show_experiment = std::make_shared<bool>(false);
  auto verify = std::make_shared<bool>(false);
  auto metrics_only = std::make_shared<bool>(false);
  auto runs = std::make_shared<std::string>();
  auto exact = std::make_shared<bool>(false);
  CLI::App* info = app.add_subcommand(
      "info",
      "Print the summary of results files: provenance, the run table with\n"
      "status and solver step counts, the signals with their units, events.\n\n"
      "  aquasim info fig6_5b.h5\n"
      "  aquasim info --experiment fig6_5b.h5   # also the resolved experiment\n"
      "  aquasim info --verify study.h5         # also read every chunk (checksums)\n"
      "  aquasim info --runs 3,10-12 study.h5   # only these runs (default: the first 20)\n"
      "  aquasim info --metrics-only study.h5   # only the swept values and metrics\n\n"
      "Numbers print to 6 significant digits; --exact prints them in their\n"
      "shortest round-trip form (the file's values exactly).\n\n"
      "Exit codes: 0 ok, 3 a file is missing, truncated, corrupted, not an\n"
      "aquasim results file, or of a newer layout.");
  info->add_option("results", *files, "results files (HDF5)")->required();
  info->add_flag("-e,--experiment", *show_experiment, "also print the resolved experiment");
  info->add_flag("--verify", *verify,
                 "read every signal chunk and table through its Fletcher-32 checksum, and "
                 "check every content checksum (strings, /time, attributes) and row count");
  info->add_option("--runs", *runs,
                   "list only these runs (indices and ranges: 0,3,5-9); default the first 20")
      ->check(
          [](const std::string& text) {
            try {
              RunSelection{text};
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
            return std::string();
          },
          "RUNS");
  info->add_flag("--metrics-only", *metrics_only,
                 "print only each run's swept values and metrics, and the per-item metrics");
  info->add_flag("--exact", *exact,
                 "print numbers exactly (shortest round-trip form) instead of to 6 digits");
  info->callback([files, show_experiment, verify, metrics_only, runs, exact, &exit_code] {
    exit_code = kExitOk;
    InfoOptions options;
    options.show_experiment = *show_experiment;
    options.metrics_only = *metrics_only;
    options.digits = *exact ? Digits::kExact : Digits::kSix;
    options.runs = RunSelection(*runs);
    for (const std::string& file : *files) {
      const io::ResultsSummary summary = io::ReadResultsSummary(file);
      CheckRunsPresent(summary, file, options.runs, *runs);
      PrintSummary(summary, file, options);
      if (*verify) {
        const io::OpenResults results = io::OpenResultsFile(file);
        const std::uint64_t chunks = io::VerifyResultsData(results.file.get(), file);
        std::printf("  verified     %llu run rows and tables: every checksum matches\n",
                    static_cast<unsigned long long>(chunks));
        if (!io::HasContentChecksums(results.file.get())) {
          std::printf(
              "  note         written before content checksums: strings, /time and attributes "
              "could not be checked\n");
        }
      }
    }
  });
}

}  // namespace aquasim::cli
