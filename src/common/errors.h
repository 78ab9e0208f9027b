// Error types and exit codes shared by every module.
//
// Two tiers: bad user input is an InputError that carries where it was
// found (file, line, column, key path) and maps to exit code 2; a file that
// cannot be read or written (missing, no permission, disk full) is an
// IoError (exit code 3).
// A broken invariant inside the program is a bug: it aborts via AQUASIM_DEMAND.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace aquasim {

// Documented process exit codes.
enum ExitCode : int {
  kExitOk = 0,          // every run succeeded
  kExitRunsFailed = 1,  // the sweep completed but some runs failed
  kExitBadInput = 2,    // bad experiment file, bad option, bad usage
  kExitIoError = 3,     // a file could not be read or written
};

// Where a problem in an input file is: 1-based line and column (0 = unknown).
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// "file:line:column" (line and column left out when 0).
std::string FormatPlace(const SourceLocation& where);
// "file:line:column: key.path: message" (line and column left out when 0).
std::string FormatLocated(const SourceLocation& where, const std::string& key_path,
                          const std::string& message);

// Bad user input: formats as "file:line:column: key.path: message".
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key_path, std::string message);
  const SourceLocation& where() const { return where_; }
  const std::string& key_path() const { return key_path_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_path_;
  std::string message_;
};

// Several input errors of one file: the loader goes on past an error in
// one top-level section (model, command, output, ...) to report those of
// the others, up to kMaxInputErrors. where(), key_path() and message() are
// the first's; what() lists them all, a line each.
inline constexpr std::size_t kMaxInputErrors = 20;
class InputErrors : public InputError {
 public:
  explicit InputErrors(std::vector<InputError> errors);
  const std::vector<InputError>& errors() const { return errors_; }
  const char* what() const noexcept override { return text_.c_str(); }

 private:
  std::vector<InputError> errors_;
  std::string text_;
};

// "aquasim: error: LINE\n" for each error `e` holds (one, or InputErrors').
void PrintInputError(std::ostream& out, const InputError& e);

// A parameter rejected by a model's validate(): the key path is relative to
// the parameter struct that was validated; the loader adds the location.
class InvalidParameter : public std::runtime_error {
 public:
  InvalidParameter(std::string key_path, const std::string& message)
      : std::runtime_error(message), key_path_(std::move(key_path)) {}
  const std::string& key_path() const { return key_path_; }

 private:
  std::string key_path_;
};

// A file that could not be read, created, written or renamed.
class IoError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An input file (the experiment, an extends base) that exists in name but
// cannot be read (missing, no permission, an I/O error): an IoError (exit
// code 3), located where the file was asked for when that is known.
class UnreadableInput : public IoError {
 public:
  UnreadableInput(SourceLocation where, std::string key_path, const std::string& message)
      : IoError(where.line > 0 ? FormatLocated(where, key_path, message) : message),
        where_(std::move(where)),
        message_(message) {}
  const SourceLocation& where() const { return where_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string message_;
};

[[noreturn]] inline void DemandFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "aquasim: internal error: %s failed at %s:%d\n", condition, file, line);
  std::abort();
}

}  // namespace aquasim

// Aborts with a message when a program invariant is broken (a bug, not input).
#define AQUASIM_DEMAND(condition)                              \
  do {                                                         \
    if (!(condition)) {                                        \
      ::aquasim::DemandFailed(#condition, __FILE__, __LINE__); \
    }                                                          \
  } while (false)
