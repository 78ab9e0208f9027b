// The lock of a writer without checkpoints (see output_lock.h).
#include "runner/output_lock.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "common/errors.h"
#include "io/output_paths.h"

namespace aquasim::runner {

OutputLock::OutputLock(const std::string& output)
    : directory_(io::SiblingPath(output, "", ".partial")), lock_path_(directory_ + "/lock") {
  if (::mkdir(directory_.c_str(), 0755) == 0) {
    made_ = true;
  } else if (errno != EEXIST) {
    throw IoError("cannot create '" + directory_ + "' (the lock of '" + output +
                  "'): " + std::strerror(errno));
  }
  fd_ = ::open(lock_path_.c_str(), O_RDWR | O_CLOEXEC | (made_ ? O_CREAT : 0), 0644);
  if (fd_ < 0) {
    if (made_) {
      const std::string reason = std::strerror(errno);
      ::rmdir(directory_.c_str());
      throw IoError("cannot create '" + lock_path_ + "': " + reason);
    }
    return;  // a directory without a lock: not a journal's, not ours to touch
  }
  if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(fd_);
    fd_ = -1;
    throw IoError("another aquasim is writing '" + output + "' (it holds '" + lock_path_ +
                  "'); wait for it to finish, or choose another output");
  }
}

OutputLock::~OutputLock() {
  if (fd_ < 0) return;
  if (made_) ::unlink(lock_path_.c_str());
  ::close(fd_);
  if (made_) ::rmdir(directory_.c_str());  // (fails, harmlessly, if another run made files)
}

}  // namespace aquasim::runner
