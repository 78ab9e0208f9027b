// RAII ownership of HDF5 identifiers, and error checking that turns a failed
// HDF5 call into an IoError naming the file and the operation.
#pragma once

#include <hdf5.h>

#include <string>
#include <utility>

#include "common/errors.h"

namespace aquasim::io {

class H5Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  H5Handle() = default;
  H5Handle(hid_t id, Closer close) : id_(id), close_(close) {}
  H5Handle(const H5Handle&) = delete;
  H5Handle& operator=(const H5Handle&) = delete;
  H5Handle(H5Handle&& other) noexcept
      : id_(std::exchange(other.id_, H5I_INVALID_HID)), close_(other.close_) {}
  H5Handle& operator=(H5Handle&& other) noexcept {
    if (this != &other) {
      Reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      close_ = other.close_;
    }
    return *this;
  }
  ~H5Handle() { Reset(); }

  hid_t get() const { return id_; }
  // Gives up ownership without closing.
  hid_t Release() { return std::exchange(id_, H5I_INVALID_HID); }
  bool valid() const { return id_ >= 0; }
  void Reset() {
    if (id_ >= 0 && close_ != nullptr) close_(id_);
    id_ = H5I_INVALID_HID;
  }

 private:
  hid_t id_ = H5I_INVALID_HID;
  Closer close_ = nullptr;
};

// Throws IoError("<file>: <what> failed: <reason>") when `status` is
// negative; the reason is the system's, from HDF5's error stack, when a
// read or write of the file failed ("No space left on device").
hid_t CheckH5(hid_t status, const std::string& file, const char* what);

// The system's reason for the last failed HDF5 call ("" if it gave none).
std::string Hdf5FailureReason();

// A variable-length UTF-8 string type.
inline H5Handle VariableString() {
  H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

// A dataset transfer property list with a 64 KiB type-conversion buffer.
// HDF5's default is 1 MiB, allocated zeroed for every H5Dread and H5Dwrite
// that converts (variable-length strings, compound tables, doubles to
// floats): a one-run experiment's 24 such calls cost 24 MB of memset and
// most of its page faults. HDF5 converts in strips of the buffer's size,
// so the values are the same; every row type here is far smaller.
inline H5Handle SmallConversionBuffer() {
  H5Handle plist(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_buffer(plist.get(), 64 * 1024, nullptr, nullptr);
  return plist;
}

// Process-wide HDF5 settings, before any file is opened: automatic error
// stack printing off (errors are reported through IoError instead) and the
// library's free lists bounded.
void SilenceHdf5Errors();

// The HDF5 library's lifetime in a program (main): Begin before any HDF5
// call keeps HDF5 from closing itself at exit, and End closes it, unless a
// file failed to close. HDF5 1.10 frees such a file but keeps its id, and
// closing the library then crashes (CVE-2020-10812, fixed in 1.14.1); a
// disk-full run must end with its message and exit code, not a segfault.
void BeginHdf5Library();
void EndHdf5Library();
// Records that a file did not close (its flush failed).
void NoteFailedFileClose();

}  // namespace aquasim::io
