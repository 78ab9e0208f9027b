// A search experiment's run from the command line (see run_search.h).
#include "cli/run_search.h"

#include <csignal>
#include <iostream>

#include "common/errors.h"
#include "config/number_format.h"
#include "io/output_paths.h"
#include "runner/interrupt.h"
#include "runner/search_runner.h"

namespace aquasim::cli {
namespace {

// "model.update_period = 0.0315 (bracket [0.0315, 0.0316], 14 runs in 13 rounds)".
std::string AnswerLine(const config::SearchSpec& spec, const search::SearchAnswer& answer) {
  if (!answer.found) return "no answer: " + answer.outcome;
  std::string text;
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    text +=
        (k ? ", " : "") + spec.parameters[k].path + " = " + config::FormatNumber(answer.values[k]);
  }
  if (spec.kind == config::SearchSpec::Kind::kBisect) {
    text += " (bracket [" + config::FormatNumber(answer.low) + ", " +
            config::FormatNumber(answer.high) + "]";
  } else {
    text += " (" + spec.objective + " " + config::FormatNumber(answer.value);
  }
  return text + ", " + std::to_string(answer.evaluations) + " runs in " +
         std::to_string(answer.rounds) + " rounds)";
}

}  // namespace

std::string RunReportLine(const std::string& experiment, const io::RunRecord& record) {
  std::string line = experiment + ": run " + std::to_string(record.index) + " (" + record.id +
                     ") " + sim::StatusName(record.result.status);
  if (!record.result.message.empty()) line += ": " + record.result.message;
  const std::string warnings = sim::WarningsText(record.result.metrics.warnings);
  if (!warnings.empty())
    line += (record.result.message.empty() ? ", warning: " : "; warning: ") + warnings;
  return line + "\n";
}

int RunSearchExperiment(const config::Experiment& experiment, const io::ResultsHeader& header,
                        const SearchRunRequest& request) {
  runner::SearchRunSettings settings;
  settings.jobs = request.jobs;
  settings.resume = request.resume;
  settings.quiet = request.quiet;
  settings.stop = [] { return runner::InterruptGuard::Received() != 0; };
  const io::RunEncoder encoder(header);
  settings.prepare = [&encoder](io::RunRecord& record) { encoder.Encode(record); };
  settings.on_run = [&](const io::RunRecord& record) {
    // (Quiet: none; a search's points fail and warn as it goes.)
    if (request.quiet ||
        (record.result.status == sim::RunStatus::kOk && record.result.metrics.warnings.empty())) {
      return;
    }
    std::cerr << RunReportLine(experiment.name(), record);
  };
  const runner::InterruptGuard interrupts;
  const runner::SearchRunOutcome outcome =
      runner::RunSearches(experiment, header, request.output_path, settings, std::cerr);
  if (outcome.interrupted) {
    const int signal = runner::InterruptGuard::Received();
    std::cerr << experiment.name() << ": stopped by " << (signal == SIGTERM ? "SIGTERM" : "SIGINT")
              << "; " << outcome.runs << " runs kept in "
              << io::SiblingPath(request.output_path, "", ".partial")
              << "; run again with --resume to go on with the search\n";
    return runner::InterruptGuard::ExitCode();
  }
  const config::SearchSpec& spec = *experiment.search();
  std::size_t found = 0;
  for (std::size_t s = 0; s < outcome.answers.size(); ++s) {
    const search::SearchAnswer& answer = outcome.answers[s];
    if (answer.found) ++found;
    if (request.quiet && answer.found) continue;
    std::cerr << experiment.name() << ": "
              << (outcome.answers.size() > 1 ? "search " + std::to_string(s) + ": " : "")
              << AnswerLine(spec, answer) << "\n";
  }
  if (!request.quiet) {
    std::cerr << experiment.name() << ": " << spec.KindName() << ", " << found << " of "
              << outcome.answers.size() << " search" << (outcome.answers.size() == 1 ? "" : "es")
              << " answered; " << outcome.runs << " runs (" << outcome.ok << " ok, "
              << outcome.failed << " failed, " << outcome.incomplete << " incomplete"
              << (outcome.reused > 0 ? ", " + std::to_string(outcome.reused) +
                                           " kept from the "
                                           "checkpoints"
                                     : "")
              << ") -> " << request.output << "\n";
  }
  return found == outcome.answers.size() ? kExitOk : kExitRunsFailed;
}

}  // namespace aquasim::cli
