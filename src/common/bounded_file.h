// Reading a whole input file with the limits every input of a run gets
// (the experiment and its bases, a height map): only a regular file — a
// device never ends and a FIFO blocks, and neither's size says what a read
// brings — opened without blocking and checked on the open descriptor, and
// at most a given number of bytes, whatever the file's size said when it was
// opened (a file that grows while it is read). Failures carry their reason,
// so that each caller words its own located error.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace aquasim {

class BoundedFileError : public std::runtime_error {
 public:
  enum class Reason { kUnreadable, kNotRegular, kTooLarge };
  BoundedFileError(Reason reason, const std::string& message, std::uintmax_t bytes = 0)
      : std::runtime_error(message), reason_(reason), bytes_(bytes) {}
  Reason reason() const { return reason_; }
  // The file's size (kTooLarge) [bytes].
  std::uintmax_t bytes() const { return bytes_; }

 private:
  Reason reason_;
  std::uintmax_t bytes_;
};

// The bytes of regular file `path` (at most `max_bytes`). The message of a
// failure: the system's reason ("No such file or directory"), the file's
// kind ("a FIFO (named pipe)"), or its size in MiB.
std::string ReadBoundedFile(const std::string& path, std::uintmax_t max_bytes);

// Checks, without reading it, that `path` is a regular file of at most
// `max_bytes` (for a file a library opens itself, such as HDF5).
void CheckBoundedFile(const std::string& path, std::uintmax_t max_bytes);

}  // namespace aquasim
