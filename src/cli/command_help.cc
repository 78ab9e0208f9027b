// The top level of aquasim's help (see command_help.h).
#include "cli/command_help.h"

#include <sstream>
#include <string>
#include <vector>

#include "common/errors.h"
#include "config/yaml_reader.h"

namespace aquasim::cli {
namespace {

std::vector<std::string> CommandNames(const CLI::App& app) {
  std::vector<std::string> names;
  for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
  return names;
}

// The error for a word that names no subcommand, with the closest one.
int UnknownCommand(const CLI::App& app, const std::string& word, std::ostream& err) {
  const std::string guess = config::ClosestMatch(word, CommandNames(app));
  err << "aquasim: error: unknown command '" << word << "'"
      << (guess.empty() ? "" : "; did you mean '" + guess + "'?")
      << " (aquasim --help lists the commands)\n";
  return kExitBadInput;
}

// A description's gist: its first sentence up to a colon, on one line
// ("Check experiment files without running them: YAML syntax, ..." gives
// "Check experiment files without running them").
std::string Gist(std::string text) {
  const std::size_t paragraph = text.find("\n\n");
  if (paragraph != std::string::npos) text.resize(paragraph);
  for (char& c : text) c = c == '\n' ? ' ' : c;
  for (const char* end : {". ", ": "}) {
    const std::size_t at = text.find(end);
    if (at != std::string::npos) text.resize(at);
  }
  if (!text.empty() && text.back() == '.') text.pop_back();
  return text;
}

}  // namespace

std::string CommandListFormatter::make_subcommand(const CLI::App* sub) const {
  std::stringstream out;
  CLI::detail::format_help(out, sub->get_display_name(true), Gist(sub->get_description()),
                           column_width_);
  return out.str();
}

std::optional<int> AnswerHelpOrUnknownCommand(const CLI::App& app, int argc, char** argv,
                                              std::ostream& out, std::ostream& err) {
  if (argc < 2 || argv[1][0] == '-') return std::nullopt;  // options: CLI11's
  const std::string word = argv[1];
  if (word == "help") {
    if (argc == 2) {
      out << app.help();
      return kExitOk;
    }
    if (argc > 3) {
      err << "aquasim: error: help takes one command (aquasim help CMD)\n";
      return kExitBadInput;
    }
    for (const CLI::App* sub : app.get_subcommands({})) {
      if (sub->get_name() == argv[2]) {
        out << sub->help(app.get_name());
        return kExitOk;
      }
    }
    return UnknownCommand(app, argv[2], err);
  }
  for (const std::string& name : CommandNames(app)) {
    if (name == word) return std::nullopt;
  }
  return UnknownCommand(app, word, err);
}

}  // namespace aquasim::cli
