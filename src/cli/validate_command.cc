// `aquasim validate`: check experiment files without running them.
#include <algorithm>
#include <iostream>

#include "cli/commands.h"
#include "cli/load_flags.h"
#include "common/errors.h"
#include "config/experiment_loader.h"

namespace aquasim::cli {
namespace {

struct ValidateOptions {
  std::vector<std::string> files;
  LoadFlags load;
};

int Validate(const ValidateOptions& options) {
  const config::LoadOptions load = options.load.ToLoadOptions(Threads(0));
  int exit_code = kExitOk;
  for (const std::string& file : options.files) {
    try {
      const config::Experiment experiment = config::Experiment::Load(file, load);
      std::cout << file << ": ok (" << experiment.name() << ", " << experiment.RunCount()
                << (experiment.RunCount() == 1 ? " run" : " runs") << ")\n";
    } catch (const InputError& e) {
      PrintInputError(std::cerr, e);
      exit_code = std::max<int>(exit_code, kExitBadInput);
    } catch (const IoError& e) {
      std::cerr << "aquasim: error: " << e.what() << "\n";
      exit_code = kExitIoError;
    }
  }
  return exit_code;
}

}  // namespace

void AddValidateCommand(CLI::App& app, int& exit_code) {
  auto options = std::make_shared<ValidateOptions>();
  CLI::App* validate = app.add_subcommand(
      "validate",
      "Check experiment files without running them: YAML syntax, extends chains,\n"
      "unknown or missing keys, types, ranges, the model's own parameter checks\n"
      "and every run of a sweep. Each error names file:line:column and the key.\n\n"
      "  aquasim validate experiments/thesis/*.yaml\n"
      "  aquasim validate study.yaml --set model.driver.error_gain=120\n\n"
      "Exit codes: 0 every file is valid, 2 at least one is not, 3 at least one\n"
      "could not be read (missing, no permission).");
  validate->add_option("experiments", options->files, "experiment files (YAML)")->required();
  AddLoadFlags(*validate, options->load);
  validate->callback([options, &exit_code] { exit_code = Validate(*options); });
}

}  // namespace aquasim::cli
