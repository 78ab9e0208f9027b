// Where a command's outputs go, decided before anything runs, so that no
// output can destroy an input or another output:
// - an output path must not be empty, must be in an existing directory, and
//   must not name (by real path, or by device and inode for hard links) a
//   file the command reads or another of its outputs;
// - outputs are written to a temporary file and renamed into place, so an
//   existing output must be a regular file: a device (/dev/null), FIFO,
//   socket or directory is refused, never renamed over;
// - an output reached through a symbolic link is written through it: the
//   link stays and its target is replaced.
// Names made next to an output (temporaries, OUTPUT.partial/) stay within
// the file system's name length: a long name is shortened with a hash.
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace aquasim::io {

class OutputClaims {
 public:
  // `inputs`: every file the command reads (experiment and bases, merge inputs).
  explicit OutputClaims(std::vector<std::string> inputs) : inputs_(std::move(inputs)) {}

  // Checks `path`, given to `option` (e.g. "--output"), and returns where it
  // is written (a symbolic link's final target, else `path`). Throws
  // InputError for an empty, non-regular, input-naming or already claimed
  // path (exit 2), IoError for a missing directory (exit 3).
  std::string Claim(const std::string& option, const std::string& path);

 private:
  std::vector<std::string> inputs_;
  std::vector<std::pair<std::string, std::string>> claimed_;  // option, resolved path
};

// `directory/prefix + name + suffix` for the file `target` = directory/name,
// with the name part shortened (and made unique by a hash of it) when the
// whole would be longer than the directory's longest file name.
std::string SiblingPath(const std::string& target, std::string_view prefix,
                        std::string_view suffix);

// The temporary files of `target` are TemporaryPrefix(target) + a process
// id: ".NAME.tmp-" next to it, shortened to leave room for the id.
std::string TemporaryPrefix(const std::string& target);
std::string TemporaryPath(const std::string& target);  // with this process's id

// Writes `text` to a temporary sibling of `path` and renames it over `path`;
// IoError naming `what` ("the dependency file") and the system's reason (e.g. "No space left on
// device") on failure, with the temporary removed.
void WriteFileAtomically(const std::string& path, const std::string& text, const std::string& what);

}  // namespace aquasim::io
