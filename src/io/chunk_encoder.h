// Encodes a run's signal rows into the results file's chunks exactly as
// HDF5's shuffle + deflate filters would, so that the costly compression runs
// on the worker threads and the single writer only stores finished chunks
// (H5Dwrite_chunk). Readers see ordinary shuffle+deflate datasets.
#pragma once

#include <cstdint>
#include <vector>

namespace aquasim::io {

// One stored chunk of one signal: its first sample and its encoded bytes.
struct EncodedChunk {
  std::uint64_t first_sample = 0;
  std::vector<unsigned char> bytes;
};

class ChunkEncoder {
 public:
  // `chunk_samples` per chunk, gzip `level` 1-9.
  ChunkEncoder(std::size_t chunk_samples, int level)
      : chunk_samples_(chunk_samples), level_(level) {}

  // The chunks holding `samples` values (the rest of the last chunk is the
  // dataset's NaN fill).
  std::vector<EncodedChunk> Encode(const std::vector<double>& samples) const;

 private:
  std::size_t chunk_samples_;
  int level_;
};

}  // namespace aquasim::io
