// The shared load options (see load_flags.h).
#include "cli/load_flags.h"

namespace aquasim::cli {

config::LoadOptions LoadFlags::ToLoadOptions(int check_threads) const {
  config::LoadOptions load;
  load.sets = sets;
  load.allow_large = allow_large;
  load.allow_long = allow_long;
  load.check_threads = check_threads;
  return load;
}

void AddLoadFlags(CLI::App& command, LoadFlags& flags) {
  command.add_option("--set", flags.sets,
                     "override a key for every run: key.path=value (YAML value), repeatable");
  command.add_flag("--allow-large", flags.allow_large, "allow sweeps of more than 1000000 runs");
  command.add_flag("--allow-long", flags.allow_long,
                   "allow runs of more than 100000000 control ticks (hours of CPU time each)");
}

}  // namespace aquasim::cli
