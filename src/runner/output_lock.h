// The lock a writer that keeps no checkpoints (`run --no-checkpoint`,
// `merge`) holds on its output, so that it and a checkpointed run of the
// same output (which holds OUTPUT.partial/lock while its journal is open,
// run_journal.h) exclude each other: two processes writing one file would
// leave whichever finished last. It is the journal's own lock file: when
// OUTPUT.partial/ does not exist, it is made with just the lock and removed
// when the writer is done; an existing journal stays as it is (a later
// --resume finds it), and a directory aquasim did not make (no lock file)
// is left alone.
#pragma once

#include <string>

namespace aquasim::runner {

class OutputLock {
 public:
  // Takes the lock of `output` (a regular file's path, as claimed); IoError
  // when another aquasim holds it.
  explicit OutputLock(const std::string& output);
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;
  // Releases the lock, removing the directory and lock it made.
  ~OutputLock();

 private:
  std::string directory_;
  std::string lock_path_;
  int fd_ = -1;
  bool made_ = false;  // the directory was made here
};

}  // namespace aquasim::runner
