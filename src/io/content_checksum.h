// Content checksums: what HDF5's own checksums leave uncovered. Fletcher-32
// covers each stored chunk and the 1.10 format its metadata, but variable-
// length strings (runs.id, status, message, events.kind, /experiment/*,
// string attributes) live in the global heap outside every chunk, /time is
// stored without filters, and an edit through the library (a table cut
// short) recomputes the checksums it touches. So every object of a results
// file carries an attribute `content_checksum` (uint64, FNV-1a 64) of what
// it holds, computed when the file is committed:
//   - every attribute but the checksum, by name: its name and value;
//   - a dataset's shape, and its values unless they are signal rows (those
//     are chunk-checksummed, and reading them all back would cost as much
//     as writing them): each row's fields in order, numbers by their
//     little-endian bytes, strings by length and bytes.
// `info --verify`, `merge` and `--resume` recompute and compare them.
#pragma once

#include <hdf5.h>

#include <string>

namespace aquasim::io {

inline constexpr const char* kContentChecksum = "content_checksum";

// Writes the attribute on the root group and on every group and dataset
// below it (the file must be open for writing; existing checksums are
// replaced).
void WriteContentChecksums(hid_t file, const std::string& path);

// Whether the file carries content checksums (files written before them do not).
bool HasContentChecksums(hid_t file);

// Recomputes every object's checksum and compares; throws IoError naming
// the first object that differs or lacks one. Returns false (and checks
// nothing) for a file written before content checksums (none on the root).
bool VerifyContentChecksums(hid_t file, const std::string& path);

}  // namespace aquasim::io
