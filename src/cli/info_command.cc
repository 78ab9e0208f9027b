// `aquasim info`: print the summary of a results file.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <map>

#include "cli/commands.h"
#include "common/errors.h"
#include "io/content_checksum.h"
#include "io/results_file.h"
#include "io/results_reader.h"

namespace aquasim::cli {
namespace {

// Runs shown in full before the listing is cut.
constexpr std::size_t kRunsShown = 20;

std::string Cell(const io::TableColumn& column, std::size_t row) {
  if (!column.numeric) return column.texts[row];
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.6g", column.numbers[row]);
  return buffer;
}

// One line per run: swept values, then the run metrics that apply.
void PrintParametersAndMetrics(const io::ResultsSummary& s) {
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
  for (std::size_t r = 0; r < std::min(runs, kRunsShown); ++r) {
    std::printf("    run %zu:", r);
    if (r < s.parameters.rows) {
      for (const auto& column : s.parameters.columns) {
        std::printf(" %s=%s", column.name.c_str(), Cell(column, r).c_str());
      }
      std::printf(" |");
    }
    for (const auto& column : s.metrics.columns) {
      if (column.name == "run" || (column.numeric && std::isnan(column.numbers[r]))) continue;
      std::printf(" %s=%s", column.name.c_str(), Cell(column, r).c_str());
    }
    std::printf("\n");
  }
  if (runs > kRunsShown) std::printf("    ... %zu more runs\n", runs - kRunsShown);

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
  for (std::size_t r = 0; r < items.rows; ++r) {
    if (run_column->numbers[r] >= static_cast<double>(kRunsShown)) break;
    std::printf("    %4.0f", run_column->numbers[r]);
    for (const auto& column : items.columns) {
      if (column.name != "run") std::printf(" %18s", Cell(column, r).c_str());
    }
    std::printf("\n");
  }
}

void PrintSummary(const io::ResultsSummary& s, const std::string& path, bool show_experiment) {
  std::printf("%s: aquasim results, layout version %d\n", path.c_str(), s.layout_version);
  std::printf("  experiment   %s (from %s)\n", s.experiment_name.c_str(), s.source_path.c_str());
  std::printf("  written by   aquasim %s, git %s, %s\n", s.program_version.c_str(),
              s.git_revision.c_str(), s.created_utc.c_str());
  std::printf("  command      %s\n", s.command_line.c_str());

  std::map<std::string, int> statuses;
  for (const auto& run : s.runs) ++statuses[run.status];
  std::printf("  runs         %zu (", s.runs.size());
  bool first = true;
  for (const auto& [status, count] : statuses) {
    std::printf("%s%d %s", first ? "" : ", ", count, status.c_str());
    first = false;
  }
  std::printf(")");
  if (!s.shard.empty()) {
    std::printf(", shard %s of a %llu-run sweep", s.shard.c_str(),
                static_cast<unsigned long long>(s.total_runs));
  }
  std::printf("\n");
  std::printf("  %6s  %-16s  %-10s  %8s  %10s  %10s  %9s  %s\n", "index", "id", "status", "samples",
              "end [s]", "steps", "wall [s]", "message");
  for (const auto& run : s.runs) {
    std::printf("  %6llu  %-16s  %-10s  %8llu  %10.4g  %10llu  %9.3g  %s\n",
                static_cast<unsigned long long>(run.index), run.id.c_str(), run.status.c_str(),
                static_cast<unsigned long long>(run.samples), run.end_time,
                static_cast<unsigned long long>(run.steps), run.wall_time, run.message.c_str());
  }

  PrintParametersAndMetrics(s);

  std::printf("  signals      %zu, up to %zu samples per run\n", s.signals.size(),
              s.samples_per_run);
  for (const auto& signal : s.signals) {
    std::printf("    %-20s [%s]  %s\n", signal.name.c_str(), signal.unit.c_str(),
                signal.description.c_str());
  }

  std::printf("  events       %zu\n", s.events.size());
  for (const auto& event : s.events) {
    if (event.run >= kRunsShown) break;
    std::printf("    run %llu  t = %10.4f s  %-18s index %3d  value %.6g\n",
                static_cast<unsigned long long>(event.run), event.time, event.kind.c_str(),
                event.index, event.value);
  }
  if (show_experiment) {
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

}  // namespace

void AddInfoCommand(CLI::App& app, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  auto show_experiment = std::make_shared<bool>(false);
  auto verify = std::make_shared<bool>(false);
  CLI::App* info = app.add_subcommand(
      "info",
      "Print the summary of results files: provenance, the run table with\n"
      "status and solver step counts, the signals with their units, events.\n\n"
      "  aquasim info fig6_5b.h5\n"
      "  aquasim info --experiment fig6_5b.h5   # also the resolved experiment\n"
      "  aquasim info --verify study.h5         # also read every chunk (checksums)\n\n"
      "Exit codes: 0 ok, 3 a file is missing, truncated, corrupted, not an\n"
      "aquasim results file, or of a newer layout.");
  info->add_option("results", *files, "results files (HDF5)")->required();
  info->add_flag("-e,--experiment", *show_experiment, "also print the resolved experiment");
  info->add_flag("--verify", *verify,
                 "read every signal chunk and table through its Fletcher-32 checksum, and "
                 "check every content checksum (strings, /time, attributes) and row count");
  info->callback([files, show_experiment, verify, &exit_code] {
    exit_code = kExitOk;
    for (const std::string& file : *files) {
      PrintSummary(io::ReadResultsSummary(file), file, *show_experiment);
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
