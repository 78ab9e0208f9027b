// Reading a whole input file within limits (see bounded_file.h).
#include "common/bounded_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/file_kind.h"

namespace aquasim {
namespace {

BoundedFileError Unreadable() {
  return BoundedFileError(BoundedFileError::Reason::kUnreadable, std::strerror(errno));
}

BoundedFileError TooLarge(std::uintmax_t bytes) {
  return BoundedFileError(BoundedFileError::Reason::kTooLarge, std::to_string(bytes >> 20) + " MiB",
                          bytes);
}

// The open descriptor's file: regular and within the limit, else throws.
void CheckOpen(int fd, std::uintmax_t max_bytes) {
  struct stat info {};
  if (::fstat(fd, &info) != 0) throw Unreadable();
  if (!S_ISREG(info.st_mode)) {
    throw BoundedFileError(BoundedFileError::Reason::kNotRegular, FileKind(info.st_mode));
  }
  const auto size = static_cast<std::uintmax_t>(info.st_size);
  if (size > max_bytes) throw TooLarge(size);
}

// A descriptor closed on every path out.
class OpenFile {
 public:
  explicit OpenFile(const std::string& path)
      : fd_(::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC)) {
    if (fd_ < 0) throw Unreadable();
  }
  OpenFile(const OpenFile&) = delete;
  OpenFile& operator=(const OpenFile&) = delete;
  ~OpenFile() { ::close(fd_); }
  int fd() const { return fd_; }

 private:
  int fd_;
};

}  // namespace

std::string ReadBoundedFile(const std::string& path, std::uintmax_t max_bytes) {
  const OpenFile file(path);
  CheckOpen(file.fd(), max_bytes);
  // At most one byte past the limit, whatever the size said.
  std::string bytes;
  char block[1 << 16];
  while (bytes.size() <= max_bytes) {
    const ssize_t n = ::read(file.fd(), block, sizeof(block));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw Unreadable();
    if (n == 0) break;
    bytes.append(block, static_cast<std::size_t>(n));
  }
  if (bytes.size() > max_bytes) throw TooLarge(bytes.size());
  return bytes;
}

void CheckBoundedFile(const std::string& path, std::uintmax_t max_bytes) {
  const OpenFile file(path);
  CheckOpen(file.fd(), max_bytes);
}

}  // namespace aquasim
