// HDF5 error reporting and library lifetime (see hdf5_handle.h).
#include "io/hdf5_handle.h"

#include <atomic>

namespace aquasim::io {
namespace {

std::atomic<bool> failed_close{false};

// The text after "error message = '" in an error's description: HDF5's
// POSIX file driver puts strerror(errno) there ("No space left on device").
herr_t FindSystemReason(unsigned, const H5E_error2_t* error, void* data) {
  auto& reason = *static_cast<std::string*>(data);
  if (!reason.empty() || error == nullptr || error->desc == nullptr) return 0;
  const std::string description = error->desc;
  const std::string marker = "error message = '";
  const std::size_t start = description.find(marker);
  if (start == std::string::npos) return 0;
  const std::size_t end = description.find('\'', start + marker.size());
  reason = description.substr(start + marker.size(), end == std::string::npos
                                                         ? std::string::npos
                                                         : end - start - marker.size());
  return 0;
}

}  // namespace

std::string Hdf5FailureReason() {
  std::string reason;
  H5Ewalk2(H5E_DEFAULT, H5E_WALK_DOWNWARD, FindSystemReason, &reason);
  return reason;
}

hid_t CheckH5(hid_t status, const std::string& file, const char* what) {
  if (status >= 0) return status;
  const std::string reason = Hdf5FailureReason();
  std::string message = file + ": HDF5 " + what + " failed";
  if (!reason.empty()) message.append(": ").append(reason);
  throw IoError(message);
}

void SilenceHdf5Errors() {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  // HDF5 keeps freed blocks on free lists for reuse, unbounded by default:
  // over a 10^5-run sweep they grew to most of the heap. Bounded (bytes):
  // regular, array and block lists, in total and per list.
  H5set_free_list_limits(1 << 18, 1 << 16, 1 << 18, 1 << 16, 1 << 20, 1 << 18);
}

void BeginHdf5Library() {
  H5dont_atexit();
  SilenceHdf5Errors();
}

void EndHdf5Library() {
  if (!failed_close.load()) H5close();
}

void NoteFailedFileClose() { failed_close.store(true); }

}  // namespace aquasim::io
