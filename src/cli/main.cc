// aquasim: batch experiment runner for the Aquarobot thesis models.
// Parses the command line and dispatches to the subcommands; maps errors to
// the documented exit codes (0 ok, 1 runs failed, 2 bad input, 3 I/O,
// 130/143 signals).
#include <iostream>
#include <memory>
#include <new>
#include <string>

#include "cli/command_help.h"
#include "cli/commands.h"
#include "common/build_info.h"
#include "common/errors.h"
#include "io/hdf5_handle.h"

namespace {

// The command line as a shell would accept it back, for provenance.
std::string JoinCommandLine(int argc, char** argv) {
  std::string text;
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    const bool plain = !arg.empty() && arg.find_first_not_of(
                                           "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                           "0123456789-_./=:,+@%") == std::string::npos;
    if (!plain) {
      std::string quoted = "'";
      for (const char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
      arg = quoted + "'";
    }
    text += (i > 0 ? " " : "") + arg;
  }
  return text;
}

// The program: parses the command line, runs the subcommand, maps errors to
// exit codes.
int Main(int argc, char** argv) {
  CLI::App app{
      "aquasim runs experiments on the models of the 1994 Aquarobot thesis\n"
      "(the DC-servo joint actuator and the Aquarobot hexapod) from YAML files\n"
      "and writes HDF5 results.\n\n"
      "  aquasim run experiments/thesis/fig6_5b.yaml -o fig6_5b.h5\n"
      "  aquasim info fig6_5b.h5\n"
      "  aquasim help run          (or aquasim run --help: a command's options)\n\n"
      "Exit codes: 0 ok, 1 some runs failed or did not complete, 2 bad input\n"
      "or usage, 3 a file could not be read or written (a missing experiment,\n"
      "a full disk), 130/143 stopped by SIGINT/SIGTERM.",
      "aquasim"};
  app.set_version_flag("--version", std::string("aquasim ") + aquasim::ProgramVersion() + " (" +
                                        aquasim::GitRevision() + ")");
  app.require_subcommand(1);
  app.fallthrough(false);
  app.formatter(std::make_shared<aquasim::cli::CommandListFormatter>());

  int exit_code = aquasim::kExitOk;
  const std::string command_line = JoinCommandLine(argc, argv);
  aquasim::cli::AddRunCommand(app, exit_code, command_line);
  aquasim::cli::AddPlanCommand(app, exit_code);
  aquasim::cli::AddValidateCommand(app, exit_code);
  aquasim::cli::AddSchemaCommand(app, exit_code);
  aquasim::cli::AddInfoCommand(app, exit_code);
  aquasim::cli::AddMergeCommand(app, exit_code, command_line);

  if (const auto answered =
          aquasim::cli::AnswerHelpOrUnknownCommand(app, argc, argv, std::cout, std::cerr)) {
    return *answered;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return aquasim::kExitBadInput;
  } catch (const aquasim::InputError& e) {
    aquasim::PrintInputError(std::cerr, e);
    return aquasim::kExitBadInput;
  } catch (const aquasim::IoError& e) {
    std::cerr << "aquasim: error: " << e.what() << "\n";
    return aquasim::kExitIoError;
  } catch (const std::bad_alloc&) {
    std::cerr << "aquasim: error: out of memory (the process's limit, e.g. ulimit -v, or the "
                 "machine's)\n";
    return aquasim::kExitIoError;
  }
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  aquasim::io::BeginHdf5Library();
  const int code = Main(argc, argv);
  aquasim::io::EndHdf5Library();
  return code;
}
