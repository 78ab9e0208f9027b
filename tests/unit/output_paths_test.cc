// Output path checks (output_paths.h): an output that is an input (by path,
// hard link or symbolic link), a non-regular file, an empty path or another
// output is refused; a link is written through; names made next to an
// output stay within the file system's name length.
#include "io/output_paths.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "common/errors.h"

namespace aquasim::io {
namespace {
namespace fs = std::filesystem;

class OutputPathsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    char pattern[] = "/tmp/aquasim-output-paths-XXXXXX";
    directory_ = ::mkdtemp(pattern);
    input_ = directory_ + "/input.yaml";
    std::ofstream(input_) << "model: {}\n";
  }
  void TearDown() override { fs::remove_all(directory_); }
  std::string Refusal(OutputClaims& claims, const std::string& option, const std::string& path) {
    try {
      claims.Claim(option, path);
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, option);
      return e.message();
    }
    ADD_FAILURE() << path << " was accepted";
    return "";
  }
  std::string directory_;
  std::string input_;
};

TEST_F(OutputPathsTest, AnInputIsRefusedByPathHardLinkAndSymbolicLink) {
  fs::create_hard_link(input_, directory_ + "/hard.yaml");
  fs::create_symlink("input.yaml", directory_ + "/soft.yaml");
  OutputClaims claims({input_});
  for (const std::string& path : {input_, directory_ + "/./input.yaml", directory_ + "/hard.yaml",
                                  directory_ + "/soft.yaml"}) {
    EXPECT_NE(Refusal(claims, "--output", path).find("would destroy it"), std::string::npos)
        << path;
  }
}

TEST_F(OutputPathsTest, NonRegularFilesEmptyPathsAndRepeatsAreRefused) {
  ASSERT_EQ(::mkfifo((directory_ + "/fifo").c_str(), 0600), 0);
  OutputClaims claims({input_});
  EXPECT_NE(Refusal(claims, "-o", "/dev/null").find("a character device"), std::string::npos);
  EXPECT_NE(Refusal(claims, "-o", directory_ + "/fifo").find("a FIFO"), std::string::npos);
  EXPECT_NE(Refusal(claims, "-o", directory_).find("a directory"), std::string::npos);
  EXPECT_NE(Refusal(claims, "-o", "").find("the path is empty"), std::string::npos);
  EXPECT_EQ(claims.Claim("--output", directory_ + "/out.h5"), directory_ + "/out.h5");
  EXPECT_NE(Refusal(claims, "--depfile",
                    directory_ + "/../" + fs::path(directory_).filename().string() + "/out.h5")
                .find("is also the --output file"),
            std::string::npos);
  EXPECT_THROW(claims.Claim("-o", directory_ + "/missing/out.h5"), IoError);
}

TEST_F(OutputPathsTest, SymbolicLinksAreFollowedToTheFileTheyName) {
  fs::create_directory(directory_ + "/results");
  fs::create_symlink("results/real.h5", directory_ + "/link.h5");  // dangling
  fs::create_symlink("link.h5", directory_ + "/link2.h5");         // a chain
  OutputClaims claims({input_});
  EXPECT_EQ(claims.Claim("-o", directory_ + "/link2.h5"), directory_ + "/results/real.h5");
  fs::create_symlink("loop.h5", directory_ + "/loop.h5");
  EXPECT_NE(Refusal(claims, "-o", directory_ + "/loop.h5").find("too many levels"),
            std::string::npos);
}

TEST(SiblingPath, ShortNamesAreKeptLongOnesShortenedUniquely) {
  EXPECT_EQ(SiblingPath("/tmp/x/out.h5", "", ".partial"), "/tmp/x/out.h5.partial");
  EXPECT_EQ(SiblingPath("out.h5", ".", ".tmp-12"), ".out.h5.tmp-12");
  const std::string a(253, 'a');
  const std::string b = std::string(252, 'a') + "b";
  const std::string sa = fs::path(SiblingPath("/tmp/" + a, "", ".partial")).filename().string();
  const std::string sb = fs::path(SiblingPath("/tmp/" + b, "", ".partial")).filename().string();
  EXPECT_EQ(sa.size(), 255u);
  EXPECT_TRUE(sa.ends_with(".partial"));
  EXPECT_NE(sa, sb);
  // A temporary's prefix leaves room for a process id of ten digits.
  EXPECT_LE(fs::path(TemporaryPrefix("/tmp/" + a)).filename().string().size() + 10, 255u);
  EXPECT_TRUE(TemporaryPath("/tmp/" + a).starts_with(TemporaryPrefix("/tmp/" + a)));
}

TEST_F(OutputPathsTest, WriteFileAtomicallyReplacesAndNamesTheReason) {
  const std::string path = directory_ + "/out.d";
  WriteFileAtomically(path, "a: b\n", "the dependency file");
  WriteFileAtomically(path, "c: d\n", "the dependency file");
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "c: d\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(directory_), fs::directory_iterator()), 2);
  try {
    WriteFileAtomically(directory_ + "/missing/out.d", "x", "the dependency file");
    FAIL();
  } catch (const IoError& e) {
    EXPECT_NE(std::string(e.what()).find("No such file or directory"), std::string::npos);
  }
}

}  // namespace
}  // namespace aquasim::io
