// The options every command that loads an experiment shares (run, plan,
// validate): the --set overrides and the two size refusals lifted, declared
// once so that their names, help and meaning cannot drift apart.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "config/experiment_loader.h"

namespace aquasim::cli {

struct LoadFlags {
  std::vector<std::string> sets;  // --set key.path=value, in order
  bool allow_large = false;       // sweeps of more than 10^6 runs
  bool allow_long = false;        // runs of more than 10^8 control ticks

  // The loader's options these flags give, checking every run with
  // `check_threads` threads.
  config::LoadOptions ToLoadOptions(int check_threads) const;
};

// Declares --set, --allow-large and --allow-long on `command`, into `flags`.
void AddLoadFlags(CLI::App& command, LoadFlags& flags);

}  // namespace aquasim::cli
