// The worker-side chunk encoder stores what HDF5's own shuffle + deflate +
// Fletcher-32 filters would (for float64 and float32 datasets): the same
// shuffled bytes once inflated (its deflate stream is libdeflate's, not
// zlib's, so the compressed bytes differ), a checksum HDF5 accepts, and
// chunks written directly read back as the original values (NaN-padded); a
// flipped byte is caught by the checksum, both by HDF5's reader and by
// VerifyFletcher32.
#include "io/chunk_encoder.h"

#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>
#include <zlib.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

namespace aquasim::io {
namespace {

std::vector<double> Samples(std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = std::sin(0.01 * static_cast<double>(i)) * 1e3;
  return v;
}

// A stored chunk's filtered payload: the checksum dropped, inflated (zlib).
std::vector<unsigned char> Inflated(const std::vector<unsigned char>& chunk, std::size_t size) {
  std::vector<unsigned char> out(size + 1);
  uLongf length = static_cast<uLongf>(out.size());
  EXPECT_EQ(uncompress(out.data(), &length, chunk.data(), static_cast<uLong>(chunk.size() - 4)),
            Z_OK);
  out.resize(length);
  return out;
}

// A scratch file of this test alone: named by the test (parameters
// included) and the process, so tests running side by side (ctest -j, a
// sanitizer build next to a Release one) never open each other's file.
std::string ScratchPath(const char* stem) {
  const ::testing::TestInfo* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(stem) + "_" + test->name() + "_" + std::to_string(getpid());
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return (std::filesystem::temp_directory_path() / (name + ".h5")).string();
}

hid_t CreateDataset(hid_t file, const char* name, hsize_t chunk, int level, hid_t type) {
  const hsize_t dims[2] = {2, chunk};
  const hid_t space = H5Screate_simple(2, dims, nullptr);
  const hid_t plist = H5Pcreate(H5P_DATASET_CREATE);
  const hsize_t chunks[2] = {1, chunk};
  H5Pset_chunk(plist, 2, chunks);
  const double fill = std::numeric_limits<double>::quiet_NaN();
  H5Pset_fill_value(plist, H5T_NATIVE_DOUBLE, &fill);
  H5Pset_shuffle(plist);
  H5Pset_deflate(plist, static_cast<unsigned>(level));
  H5Pset_fletcher32(plist);
  const hid_t dataset = H5Dcreate2(file, name, type, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  H5Pclose(plist);
  H5Sclose(space);
  return dataset;
}

// Doubles, and floats (HDF5 converting the doubles it is given to the
// file's float32 as the encoder rounds them).
class ChunkEncoderTypes : public ::testing::TestWithParam<ChunkEncoder::Samples> {};

TEST_P(ChunkEncoderTypes, StoresWhatHdf5sOwnFiltersWould) {
  const bool single = GetParam() == ChunkEncoder::Samples::kFloat32;
  const hid_t type = single ? H5T_IEEE_F32LE : H5T_IEEE_F64LE;
  const auto stored_value = [&](double v) { return single ? double(static_cast<float>(v)) : v; };
  const std::string path = ScratchPath("aquasim_chunk_test");
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const std::size_t chunk = 1000;
  const std::vector<double> full = Samples(chunk);
  const std::vector<double> partial = Samples(640);  // a run that ends early
  for (const int level : {1, 4, 9}) {
    const std::string name = "level" + std::to_string(level);
    const hid_t by_hdf5 = CreateDataset(file, (name + "_hdf5").c_str(), chunk, level, type);
    const hid_t direct = CreateDataset(file, (name + "_direct").c_str(), chunk, level, type);
    const ChunkEncoder encoder(chunk, level, GetParam());
    for (hsize_t row = 0; row < 2; ++row) {
      const std::vector<double>& values = row == 0 ? full : partial;
      // HDF5 filters a NaN-padded row...
      std::vector<double> padded(chunk, std::numeric_limits<double>::quiet_NaN());
      std::copy(values.begin(), values.end(), padded.begin());
      const hsize_t start[2] = {row, 0}, count[2] = {1, chunk};
      const hid_t file_space = H5Dget_space(by_hdf5);
      H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start, nullptr, count, nullptr);
      const hid_t memory_space = H5Screate_simple(2, count, nullptr);
      ASSERT_GE(H5Dwrite(by_hdf5, H5T_NATIVE_DOUBLE, memory_space, file_space, H5P_DEFAULT,
                         padded.data()),
                0);
      H5Sclose(memory_space);
      H5Sclose(file_space);
      // ...and the encoder's chunk goes in as it is.
      const std::vector<EncodedChunk> encoded = encoder.Encode(values);
      ASSERT_EQ(encoded.size(), 1u);
      ASSERT_GE(H5Dwrite_chunk(direct, H5P_DEFAULT, 0, start, encoded[0].bytes.size(),
                               encoded[0].bytes.data()),
                0);
      // The stored payloads are the same once inflated, and both checksums
      // hold.
      hsize_t stored_size = 0;
      ASSERT_GE(H5Dget_chunk_storage_size(by_hdf5, start, &stored_size), 0);
      std::vector<unsigned char> stored(stored_size);
      std::uint32_t filters = 0;
      ASSERT_GE(H5Dread_chunk(by_hdf5, H5P_DEFAULT, start, &filters, stored.data()), 0);
      const std::size_t payload = chunk * (single ? sizeof(float) : sizeof(double));
      EXPECT_EQ(Inflated(stored, payload), Inflated(encoded[0].bytes, payload))
          << "level " << level << " row " << row;
      EXPECT_TRUE(VerifyFletcher32(encoded[0].bytes.data(), encoded[0].bytes.size()));
    }
    // The directly written chunks read back as the values, NaN past the end.
    std::vector<double> back(2 * chunk);
    ASSERT_GE(H5Dread(direct, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, back.data()), 0);
    for (std::size_t i = 0; i < chunk; ++i) {
      ASSERT_EQ(back[i], stored_value(full[i]));
      if (i < partial.size()) {
        ASSERT_EQ(back[chunk + i], stored_value(partial[i]));
      } else {
        ASSERT_TRUE(std::isnan(back[chunk + i]));
      }
    }
    H5Dclose(by_hdf5);
    H5Dclose(direct);
  }
  H5Fclose(file);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(StoredTypes, ChunkEncoderTypes,
                         ::testing::Values(ChunkEncoder::Samples::kFloat64,
                                           ChunkEncoder::Samples::kFloat32));

TEST(ChunkEncoder, ACorruptedChunkFailsItsChecksum) {
  const std::string path = ScratchPath("aquasim_chunk_corrupt");
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  const std::size_t chunk = 500;
  const hid_t dataset = CreateDataset(file, "signal", chunk, 1, H5T_IEEE_F64LE);
  std::vector<EncodedChunk> encoded = ChunkEncoder(chunk, 1).Encode(Samples(chunk));
  std::vector<unsigned char>& bytes = encoded[0].bytes;
  EXPECT_TRUE(VerifyFletcher32(bytes.data(), bytes.size()));
  bytes[bytes.size() / 2] ^= 0x10;  // one bit inside the compressed payload
  EXPECT_FALSE(VerifyFletcher32(bytes.data(), bytes.size()));
  const hsize_t start[2] = {0, 0};
  ASSERT_GE(H5Dwrite_chunk(dataset, H5P_DEFAULT, 0, start, bytes.size(), bytes.data()), 0);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  std::vector<double> back(2 * chunk);
  EXPECT_LT(H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, back.data()), 0);
  H5Dclose(dataset);
  H5Fclose(file);
  std::remove(path.c_str());
  // An odd length by hand: words 0x6162, 0x6364, then 0x6500 for the odd
  // 'e'; sum1 = 0x129C6 -> 0x29C7, sum2 = 0x14FEF -> 0x4FF0 (HDF5 reads
  // big-endian words, unlike the little-endian textbook Fletcher-32).
  const unsigned char abcde[] = {'a', 'b', 'c', 'd', 'e'};
  EXPECT_EQ(Fletcher32(abcde, 5), 0x4FF029C7u);
}

TEST(ChunkEncoder, SplitsLongRowsIntoChunks) {
  const ChunkEncoder encoder(100, 1);
  const auto chunks = encoder.Encode(Samples(250));
  ASSERT_EQ(chunks.size(), 3u);
  EXPECT_EQ(chunks[1].first_sample, 100u);
  EXPECT_EQ(chunks[2].first_sample, 200u);
  EXPECT_TRUE(encoder.Encode({}).empty());
}

}  // namespace
}  // namespace aquasim::io
