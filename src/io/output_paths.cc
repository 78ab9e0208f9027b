// Output path checks and sibling names (see output_paths.h).
#include "io/output_paths.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstring>
#include <filesystem>

#include "common/concat.h"
#include "common/errors.h"
#include "common/file_kind.h"
#include "common/hash.h"

namespace aquasim::io {
namespace fs = std::filesystem;
namespace {

// `path` with every symbolic link at its end followed (also a dangling
// one: its target is where the file will be made).
std::string FollowLinks(const std::string& option, const std::string& path) {
  std::string current = path;
  for (int hop = 0; hop < 40; ++hop) {
    struct stat info {};
    if (::lstat(current.c_str(), &info) != 0 || !S_ISLNK(info.st_mode)) return current;
    std::error_code error;
    const fs::path target = fs::read_symlink(current, error);
    if (error) {
      throw IoError(Concat({option, " ", path, ": cannot read the link: ", error.message()}));
    }
    current = target.is_absolute() ? target.string()
                                   : (fs::path(current).parent_path() / target).string();
  }
  throw InputError(SourceLocation{option, 0, 0}, "",
                   Concat({"'", path, "': too many levels of symbolic links"}));
}

bool SameFile(const struct stat& a, const struct stat& b) {
  return a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

// The absolute, lexically normal form of a path that may not exist yet.
std::string Normal(const std::string& path) {
  std::error_code error;
  const fs::path canonical = fs::weakly_canonical(fs::absolute(path, error), error);
  return (error ? fs::absolute(path) : canonical).lexically_normal().string();
}

}  // namespace

std::string OutputClaims::Claim(const std::string& option, const std::string& path) {
  const auto refuse = [&](const std::string& message) {
    return InputError(SourceLocation{option, 0, 0}, "", message);
  };
  if (path.empty()) throw refuse("the path is empty: name the file to write");
  const auto not_regular = [&](mode_t mode) {
    return refuse(Concat({"'", path, "' is ", FileKind(mode),
                          ": aquasim writes a complete file and renames it into place, and never "
                          "replaces a directory, device, FIFO or socket; give a regular file's "
                          "path"}));
  };
  // What the path reaches, as the system follows its links (/dev/stdout
  // on a pipe ends at a pipe that has no name to follow by hand).
  struct stat reached {};
  if (::stat(path.c_str(), &reached) == 0 && !S_ISREG(reached.st_mode)) {
    throw not_regular(reached.st_mode);
  }
  const std::string resolved = FollowLinks(option, path);
  const fs::path target(resolved);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code error;
  if (!fs::is_directory(directory, error)) {
    throw IoError(
        Concat({"cannot write '", path, "': directory '", directory.string(), "' does not exist"}));
  }
  struct stat info {};
  const bool exists = ::stat(resolved.c_str(), &info) == 0;
  if (exists && !S_ISREG(info.st_mode)) throw not_regular(info.st_mode);
  // The name must fit the file system (found before any run, not at the
  // final rename); the names made next to it are shortened to fit.
  const std::string name = target.filename().string();
  long longest = ::pathconf(directory.c_str(), _PC_NAME_MAX);
  if (longest <= 0) longest = NAME_MAX;
  if (name.size() > static_cast<std::size_t>(longest)) {
    throw refuse(Concat({"the file name '", name, "' is ", std::to_string(name.size()),
                         " bytes long; this file system allows ", std::to_string(longest),
                         ": choose a shorter name"}));
  }
  for (const std::string& input : inputs_) {
    struct stat input_info {};
    const bool same = exists ? ::stat(input.c_str(), &input_info) == 0 && SameFile(info, input_info)
                             : Normal(input) == Normal(resolved);
    if (same) {
      throw refuse(Concat({"'", path, "' is the input file '", input,
                           "': writing there would destroy it; choose another output"}));
    }
  }
  for (const auto& [other_option, other] : claimed_) {
    struct stat other_info {};
    const bool same = exists && ::stat(other.c_str(), &other_info) == 0
                          ? SameFile(info, other_info)
                          : Normal(other) == Normal(resolved);
    if (same) {
      throw refuse(Concat(
          {"'", path, "' is also the ", other_option, " file: each output needs its own file"}));
    }
  }
  claimed_.emplace_back(option, resolved);
  return resolved;
}

std::string SiblingPath(const std::string& target, std::string_view prefix,
                        std::string_view suffix) {
  const fs::path path(target);
  const fs::path directory = path.has_parent_path() ? path.parent_path() : fs::path(".");
  const std::string name = path.filename().string();
  long longest = ::pathconf(directory.c_str(), _PC_NAME_MAX);
  if (longest <= 0) longest = NAME_MAX;
  std::string sibling = Concat({prefix, name, suffix});
  if (sibling.size() > static_cast<std::size_t>(longest)) {
    // The name's beginning, then a hash of the whole name: unique and short.
    const std::string hash = Concat({"~", HexId(Fnv1a64(name))});
    const std::size_t keep =
        static_cast<std::size_t>(longest) - prefix.size() - suffix.size() - hash.size();
    sibling = Concat({prefix, std::string_view(name).substr(0, keep), hash, suffix});
  }
  return path.has_parent_path() ? (path.parent_path() / sibling).string() : sibling;
}

std::string TemporaryPrefix(const std::string& target) {
  const std::string room(10, '0');  // a process id's digits
  std::string path = SiblingPath(target, ".", Concat({".tmp-", room}));
  path.resize(path.size() - room.size());
  return path;
}

std::string TemporaryPath(const std::string& target) {
  return TemporaryPrefix(target) + std::to_string(::getpid());
}

void WriteFileAtomically(const std::string& path, const std::string& text,
                         const std::string& what) {
  const std::string temp = TemporaryPath(path);
  const auto fail = [&] {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    return IoError(Concat({"cannot write ", what, " '", path, "': ", reason}));
  };
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw fail();
  std::size_t written = 0;
  while (written < text.size()) {
    const ssize_t n = ::write(fd, text.data() + written, text.size() - written);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int saved = errno;
      ::close(fd);
      errno = saved;
      throw fail();
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) throw fail();
  if (::rename(temp.c_str(), path.c_str()) != 0) throw fail();
}

}  // namespace aquasim::io
