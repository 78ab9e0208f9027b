// The top level of `aquasim`'s help: the subcommands listed a line each
// (their full descriptions in `aquasim CMD --help`), `aquasim help [CMD]`,
// and a did-you-mean for a mistyped subcommand.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <ostream>

namespace aquasim::cli {

// Lists each subcommand by the first line of its description.
class CommandListFormatter : public CLI::Formatter {
 public:
  std::string make_subcommand(const CLI::App* sub) const override;
};

// `aquasim help [CMD]` (prints that help, exit 0) and an unknown first word
// (an error naming the closest subcommand, exit 2): the exit code when the
// command line was one of these, else nothing (CLI11 parses it).
std::optional<int> AnswerHelpOrUnknownCommand(const CLI::App& app, int argc, char** argv,
                                              std::ostream& out, std::ostream& err);

}  // namespace aquasim::cli
