// Encodes a run's signal rows into the results file's chunks in the layout
// of HDF5's shuffle + deflate + Fletcher-32 filters (the deflate stream made
// by libdeflate rather than zlib: other bytes, the same values), so that the
// costly compression runs on the worker threads and the single writer only
// stores finished chunks (H5Dwrite_chunk). Readers see ordinary filtered
// datasets, and HDF5 (or VerifyFletcher32) detects a corrupted chunk by its
// checksum.
#pragma once

#include <cstdint>
#include <vector>

namespace aquasim::io {

// One stored chunk of one signal: its first sample and its encoded bytes.
struct EncodedChunk {
  std::uint64_t first_sample = 0;
  std::vector<unsigned char> bytes;
};

// HDF5's Fletcher-32 (H5_checksum_fletcher32): 16-bit big-endian words,
// sums reduced every 360 words, an odd last byte as the high half.
std::uint32_t Fletcher32(const unsigned char* data, std::size_t size);
// Whether a stored chunk (payload + 4-byte little-endian checksum, as the
// fletcher32 filter writes it) is intact.
bool VerifyFletcher32(const unsigned char* chunk, std::size_t size);

class ChunkEncoder {
 public:
  // The stored type: little-endian doubles, or floats (each sample rounded
  // to nearest, as HDF5's own conversion of a double to a float).
  enum class Samples { kFloat64, kFloat32 };

  // `chunk_samples` per chunk, gzip `level` 1-9.
  ChunkEncoder(std::size_t chunk_samples, int level, Samples samples = Samples::kFloat64)
      : chunk_samples_(chunk_samples), level_(level), samples_(samples) {}

  // The chunks holding `samples` values (the rest of the last chunk is the
  // dataset's NaN fill).
  std::vector<EncodedChunk> Encode(const std::vector<double>& samples) const;

 private:
  // The chunk's `count` samples from `first` (NaN after them) in the stored
  // type, shuffled: byte k of element i goes to k·n + i.
  template <class Stored>
  void Shuffle(const std::vector<double>& samples, std::size_t first, std::size_t count,
               std::vector<unsigned char>& shuffled) const;

  std::size_t chunk_samples_;
  int level_;
  Samples samples_;
};

}  // namespace aquasim::io
