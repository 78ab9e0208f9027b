// `aquasim validate`: check experiment files without running them.
#include <iostream>

#include "cli/commands.h"
#include "common/errors.h"
#include "config/experiment_loader.h"

namespace aquasim::cli {

void AddValidateCommand(CLI::App& app, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* validate =
      app.add_subcommand("validate",
                         "Check experiment files without running them: YAML syntax, unknown or\n"
                         "missing keys, types, ranges and the model's own parameter checks.\n"
                         "Each error names file:line:column and the key.\n\n"
                         "  aquasim validate experiments/thesis/*.yaml\n\n"
                         "Exit codes: 0 every file is valid, 2 at least one is not.");
  validate->add_option("experiments", *files, "experiment files (YAML)")->required();
  validate->callback([files, &exit_code] {
    exit_code = kExitOk;
    for (const std::string& file : *files) {
      try {
        const config::Experiment experiment = config::Experiment::Load(file);
        std::cout << file << ": ok (" << experiment.name() << ", " << experiment.RunCount()
                  << (experiment.RunCount() == 1 ? " run" : " runs") << ")\n";
      } catch (const InputError& e) {
        std::cerr << "aquasim: error: " << e.what() << "\n";
        exit_code = kExitBadInput;
      }
    }
  });
}

}  // namespace aquasim::cli
