// Content checksums (content_checksum.h): written on every object, they
// verify an untouched file and find what HDF5's own checksums miss: a
// variable-length string changed, an unfiltered dataset's value changed, a
// table cut short, an attribute changed or a checksum removed.
#include "io/content_checksum.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <functional>
#include <string>

#include "common/errors.h"
#include "io/hdf5_handle.h"

namespace aquasim::io {
namespace {

// A file with a table of a number and a string, a plain dataset and a
// string attribute, each checksummed.
class ContentChecksumTest : public ::testing::Test {
 protected:
  struct Row {
    double value;
    const char* text;
  };
  void SetUp() override {
    SilenceHdf5Errors();
    path_ = "/tmp/aquasim-checksum-" + std::to_string(::getpid()) + ".h5";
    const H5Handle file(H5Fcreate(path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                        H5Fclose);
    const H5Handle text = VariableString();
    const H5Handle type(H5Tcreate(H5T_COMPOUND, sizeof(Row)), H5Tclose);
    H5Tinsert(type.get(), "value", HOFFSET(Row, value), H5T_NATIVE_DOUBLE);
    H5Tinsert(type.get(), "text", HOFFSET(Row, text), text.get());
    const hsize_t rows = 3;
    const H5Handle space(H5Screate_simple(1, &rows, nullptr), H5Sclose);
    const Row data[3] = {{1.0, "ok"}, {2.0, "failed"}, {3.0, "ok"}};
    const H5Handle table(H5Dcreate2(file.get(), "runs", type.get(), space.get(), H5P_DEFAULT,
                                    H5P_DEFAULT, H5P_DEFAULT),
                         H5Dclose);
    H5Dwrite(table.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, data);
    const double times[3] = {0.0, 0.5, 1.0};
    const H5Handle time(H5Dcreate2(file.get(), "time", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT),
                        H5Dclose);
    H5Dwrite(time.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times);
    SetUnit(time.get(), "s");
    WriteContentChecksums(file.get(), path_);
  }
  void TearDown() override { std::remove(path_.c_str()); }

  static void SetUnit(hid_t object, const char* unit) {
    const H5Handle text = VariableString();
    if (H5Aexists(object, "unit") > 0) H5Adelete(object, "unit");
    const H5Handle scalar(H5Screate(H5S_SCALAR), H5Sclose);
    const H5Handle attribute(
        H5Acreate2(object, "unit", text.get(), scalar.get(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    H5Awrite(attribute.get(), text.get(), &unit);
  }
  // Opens the file for writing, lets `edit` change it, then verifies.
  std::string VerifyAfter(const std::function<void(hid_t)>& edit) {
    {
      const H5Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
      edit(file.get());
    }
    const H5Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
    try {
      VerifyContentChecksums(file.get(), path_);
    } catch (const IoError& e) {
      return e.what();
    }
    return "";
  }
  std::string path_;
};

TEST_F(ContentChecksumTest, AnUntouchedFileVerifies) {
  EXPECT_EQ(VerifyAfter([](hid_t) {}), "");
  const H5Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  EXPECT_TRUE(HasContentChecksums(file.get()));
}

TEST_F(ContentChecksumTest, AChangedStringIsFound) {
  const std::string error = VerifyAfter([](hid_t file) {
    const H5Handle table(H5Dopen2(file, "runs", H5P_DEFAULT), H5Dclose);
    const H5Handle text = VariableString();
    const H5Handle type(H5Tcreate(H5T_COMPOUND, sizeof(char*)), H5Tclose);
    H5Tinsert(type.get(), "text", 0, text.get());
    const char* values[3] = {"ok", "Failed", "ok"};
    H5Dwrite(table.get(), type.get(), H5S_ALL, H5S_ALL, H5P_DEFAULT, values);
  });
  EXPECT_NE(error.find("/runs is corrupted (content checksum mismatch"), std::string::npos)
      << error;
}

TEST_F(ContentChecksumTest, AChangedValueAnAttributeAndAMissingChecksumAreFound) {
  EXPECT_NE(VerifyAfter([](hid_t file) {
              const H5Handle time(H5Dopen2(file, "time", H5P_DEFAULT), H5Dclose);
              const double times[3] = {0.0, 327680.0, 1.0};
              H5Dwrite(time.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, times);
            }).find("/time is corrupted"),
            std::string::npos);
  SetUp();
  EXPECT_NE(VerifyAfter([](hid_t file) {
              const H5Handle time(H5Dopen2(file, "time", H5P_DEFAULT), H5Dclose);
              SetUnit(time.get(), "ms");
            }).find("/time is corrupted"),
            std::string::npos);
  SetUp();
  EXPECT_NE(VerifyAfter([](hid_t file) {
              const H5Handle time(H5Dopen2(file, "time", H5P_DEFAULT), H5Dclose);
              H5Adelete(time.get(), kContentChecksum);
            }).find("/time has no content checksum"),
            std::string::npos);
}

TEST_F(ContentChecksumTest, AFileWithoutChecksumsIsReportedAsSuch) {
  {
    const H5Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDWR, H5P_DEFAULT), H5Fclose);
    H5Adelete(file.get(), kContentChecksum);
  }
  const H5Handle file(H5Fopen(path_.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  EXPECT_FALSE(HasContentChecksums(file.get()));
  EXPECT_FALSE(VerifyContentChecksums(file.get(), path_));
}

}  // namespace
}  // namespace aquasim::io
