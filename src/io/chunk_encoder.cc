// Shuffle + deflate + Fletcher-32 of signal chunks (see chunk_encoder.h). The
// byte layout is HDF5's: the shuffle filter (H5Zshuffle.c) groups byte k of
// every element together; the deflate filter (H5Zdeflate.c) stores a zlib
// stream (RFC 1950), here made by libdeflate, which compresses these chunks
// 1.5 times as fast as zlib at level 1 and a little smaller (HDF5's reader
// inflates it like any zlib stream); the fletcher32 filter (H5Zfletcher32.c)
// appends the checksum of the filtered bytes, little-endian.
#include "io/chunk_encoder.h"

#include <libdeflate.h>

#include <cstring>
#include <limits>

#include "common/errors.h"

namespace aquasim::io {
namespace {

// A libdeflate compressor kept by the thread for its level (allocating one
// costs about as much as compressing a short run's chunk).
class Deflater {
 public:
  Deflater() = default;
  Deflater(const Deflater&) = delete;
  Deflater& operator=(const Deflater&) = delete;
  ~Deflater() {
    if (compressor_ != nullptr) libdeflate_free_compressor(compressor_);
  }

  // Compresses `size` bytes into `out` (resized to the compressed size) as
  // a zlib stream at gzip level `level`.
  void Compress(int level, const unsigned char* in, std::size_t size,
                std::vector<unsigned char>& out) {
    if (level != level_) {
      if (compressor_ != nullptr) libdeflate_free_compressor(compressor_);
      compressor_ = libdeflate_alloc_compressor(level);
      AQUASIM_DEMAND(compressor_ != nullptr);
      level_ = level;
    }
    out.resize(libdeflate_zlib_compress_bound(compressor_, size));
    const std::size_t written =
        libdeflate_zlib_compress(compressor_, in, size, out.data(), out.size());
    AQUASIM_DEMAND(written > 0);  // the bound always fits
    out.resize(written);
  }

 private:
  libdeflate_compressor* compressor_ = nullptr;
  int level_ = -1;  // the compressor's level, -1 before the first chunk
};

}  // namespace

std::uint32_t Fletcher32(const unsigned char* data, std::size_t size) {
  std::uint32_t sum1 = 0;
  std::uint32_t sum2 = 0;
  std::size_t words = size / 2;
  while (words > 0) {
    std::size_t block = words > 360 ? 360 : words;
    words -= block;
    do {
      sum1 += (static_cast<std::uint32_t>(data[0]) << 8) | data[1];
      data += 2;
      sum2 += sum1;
    } while (--block > 0);
    sum1 = (sum1 & 0xffff) + (sum1 >> 16);
    sum2 = (sum2 & 0xffff) + (sum2 >> 16);
  }
  if (size % 2 != 0) {
    sum1 += static_cast<std::uint32_t>(*data) << 8;
    sum2 += sum1;
    sum1 = (sum1 & 0xffff) + (sum1 >> 16);
    sum2 = (sum2 & 0xffff) + (sum2 >> 16);
  }
  sum1 = (sum1 & 0xffff) + (sum1 >> 16);
  sum2 = (sum2 & 0xffff) + (sum2 >> 16);
  return (sum2 << 16) | sum1;
}

bool VerifyFletcher32(const unsigned char* chunk, std::size_t size) {
  if (size < 4) return false;
  const std::uint32_t sum = Fletcher32(chunk, size - 4);
  const unsigned char* stored = chunk + size - 4;
  const std::uint32_t value =
      static_cast<std::uint32_t>(stored[0]) | (static_cast<std::uint32_t>(stored[1]) << 8) |
      (static_cast<std::uint32_t>(stored[2]) << 16) | (static_cast<std::uint32_t>(stored[3]) << 24);
  return value == sum;
}

template <class Stored>
void ChunkEncoder::Shuffle(const std::vector<double>& samples, std::size_t first, std::size_t count,
                           std::vector<unsigned char>& shuffled) const {
  // The chunk's values, NaN past the end of the run (the fill value).
  std::vector<Stored> chunk(chunk_samples_, std::numeric_limits<Stored>::quiet_NaN());
  for (std::size_t i = 0; i < count; ++i) chunk[i] = static_cast<Stored>(samples[first + i]);
  shuffled.resize(chunk_samples_ * sizeof(Stored));
  const auto* bytes = reinterpret_cast<const unsigned char*>(chunk.data());
  for (std::size_t i = 0; i < chunk_samples_; ++i) {
    for (std::size_t k = 0; k < sizeof(Stored); ++k) {
      shuffled[k * chunk_samples_ + i] = bytes[i * sizeof(Stored) + k];
    }
  }
}

std::vector<EncodedChunk> ChunkEncoder::Encode(const std::vector<double>& samples) const {
  std::vector<EncodedChunk> chunks;
  std::vector<unsigned char> shuffled;
  for (std::size_t first = 0; first < samples.size(); first += chunk_samples_) {
    const std::size_t count = std::min(chunk_samples_, samples.size() - first);
    if (samples_ == Samples::kFloat32) {
      Shuffle<float>(samples, first, count, shuffled);
    } else {
      Shuffle<double>(samples, first, count, shuffled);
    }
    // Deflate.
    EncodedChunk encoded;
    encoded.first_sample = first;
    thread_local Deflater deflater;
    deflater.Compress(level_, shuffled.data(), shuffled.size(), encoded.bytes);
    const std::uint32_t checksum = Fletcher32(encoded.bytes.data(), encoded.bytes.size());
    for (int b = 0; b < 4; ++b) {
      encoded.bytes.push_back(static_cast<unsigned char>(checksum >> (8 * b)));
    }
    chunks.push_back(std::move(encoded));
  }
  return chunks;
}

}  // namespace aquasim::io
