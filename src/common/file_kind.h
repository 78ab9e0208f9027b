// What kind of file a stat mode names, for messages that refuse it
// ("'/dev/zero' is a character device").
#pragma once

#include <sys/stat.h>

#include <string>

namespace aquasim {

inline std::string FileKind(mode_t mode) {
  if (S_ISREG(mode)) return "a regular file";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO (named pipe)";
  if (S_ISSOCK(mode)) return "a socket";
  return "not a regular file";
}

}  // namespace aquasim
