// Shuffle + deflate of signal chunks (see chunk_encoder.h). The byte layout
// is HDF5's: the shuffle filter (H5Zshuffle.c) groups byte k of every
// element together; the deflate filter (H5Zdeflate.c) is zlib's compress2.
#include "io/chunk_encoder.h"

#include <zlib.h>

#include <cstring>
#include <limits>

#include "common/errors.h"

namespace aquasim::io {

std::vector<EncodedChunk> ChunkEncoder::Encode(const std::vector<double>& samples) const {
  std::vector<EncodedChunk> chunks;
  std::vector<double> chunk(chunk_samples_);
  std::vector<unsigned char> shuffled(chunk_samples_ * sizeof(double));
  for (std::size_t first = 0; first < samples.size(); first += chunk_samples_) {
    // The chunk's values, NaN past the end of the run (the fill value).
    const std::size_t count = std::min(chunk_samples_, samples.size() - first);
    std::copy(samples.begin() + static_cast<std::ptrdiff_t>(first),
              samples.begin() + static_cast<std::ptrdiff_t>(first + count), chunk.begin());
    std::fill(chunk.begin() + static_cast<std::ptrdiff_t>(count), chunk.end(),
              std::numeric_limits<double>::quiet_NaN());
    // Shuffle: byte k of element i goes to k·n + i.
    const auto* bytes = reinterpret_cast<const unsigned char*>(chunk.data());
    for (std::size_t i = 0; i < chunk_samples_; ++i) {
      for (std::size_t k = 0; k < sizeof(double); ++k) {
        shuffled[k * chunk_samples_ + i] = bytes[i * sizeof(double) + k];
      }
    }
    // Deflate.
    EncodedChunk encoded;
    encoded.first_sample = first;
    uLongf size = compressBound(static_cast<uLong>(shuffled.size()));
    encoded.bytes.resize(size);
    const int status = compress2(encoded.bytes.data(), &size, shuffled.data(),
                                 static_cast<uLong>(shuffled.size()), level_);
    AQUASIM_DEMAND(status == Z_OK);
    encoded.bytes.resize(size);
    chunks.push_back(std::move(encoded));
  }
  return chunks;
}

}  // namespace aquasim::io
