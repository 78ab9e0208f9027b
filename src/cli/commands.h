// The subcommands of `aquasim`, one file each; main.cc wires them to CLI11.
#pragma once

#include <CLI/CLI.hpp>
#include <algorithm>
#include <string>
#include <thread>
#include <vector>

namespace aquasim::cli {

// Adds each subcommand with its options to `app`; the callback runs it and
// stores its exit code in `exit_code`.
void AddRunCommand(CLI::App& app, int& exit_code, const std::string& command_line);
void AddValidateCommand(CLI::App& app, int& exit_code);
void AddPlanCommand(CLI::App& app, int& exit_code);
void AddSchemaCommand(CLI::App& app, int& exit_code);
void AddInfoCommand(CLI::App& app, int& exit_code);
void AddMergeCommand(CLI::App& app, int& exit_code, const std::string& command_line);

// Threads to use: `requested`, or one per core when it is 0 (-j's default).
inline int Threads(int requested) {
  return requested > 0 ? requested
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

}  // namespace aquasim::cli
