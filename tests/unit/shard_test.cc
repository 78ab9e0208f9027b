// Shard arithmetic (runner/shard.h) and run-range descriptions of merge
// messages (io/results_merge.h).
#include "runner/shard.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/errors.h"
#include "io/results_merge.h"

namespace aquasim::runner {
namespace {

TEST(Shard, BlocksCoverEveryRunOnceInOrderAndDifferByAtMostOne) {
  for (std::uint64_t total = 0; total <= 130; ++total) {
    for (std::uint64_t n = 1; n <= 40; ++n) {
      std::uint64_t expected = 0;
      std::uint64_t smallest = std::numeric_limits<std::uint64_t>::max();
      std::uint64_t largest = 0;
      for (std::uint64_t k = 1; k <= n; ++k) {
        const RunRange range = ShardRange(total, Shard{k, n});
        ASSERT_EQ(range.first, expected) << total << " runs, shard " << k << "/" << n;
        ASSERT_LE(range.first, range.end);
        expected = range.end;
        smallest = std::min(smallest, range.size());
        largest = std::max(largest, range.size());
      }
      ASSERT_EQ(expected, total);
      ASSERT_LE(largest - smallest, 1u);
    }
  }
}

TEST(Shard, HugeCountsDoNotOverflow) {
  const std::uint64_t total = std::numeric_limits<std::uint64_t>::max() - 5;
  const std::uint64_t n = 7;
  std::uint64_t expected = 0;
  for (std::uint64_t k = 1; k <= n; ++k) {
    const RunRange range = ShardRange(total, Shard{k, n});
    EXPECT_EQ(range.first, expected);
    expected = range.end;
  }
  EXPECT_EQ(expected, total);
  EXPECT_EQ(ShardRange(10, Shard{kMaxShards, kMaxShards}).size(), 1u);
}

TEST(Shard, ParsesKOverN) {
  const Shard shard = ParseShard("3/8");
  EXPECT_EQ(shard.k, 3u);
  EXPECT_EQ(shard.n, 8u);
  EXPECT_EQ(shard.Text(), "3/8");
  EXPECT_TRUE(ParseShard("1/1").whole());
  for (const char* bad : {"", "3", "0/3", "4/3", "1/0", "a/2", "1/b", "-1/2", "1/2/3", " 1/2",
                          "1/2000000000", "99999999999999999999/1"}) {
    EXPECT_THROW(ParseShard(bad), InputError) << bad;
  }
}

TEST(DescribeRanges, CompressesConsecutiveRuns) {
  EXPECT_EQ(io::DescribeRanges({}), "");
  EXPECT_EQ(io::DescribeRanges({4}), "4");
  EXPECT_EQ(io::DescribeRanges({1, 2, 3, 7, 9, 10}), "1-3, 7, 9-10");
  EXPECT_EQ(io::DescribeRanges({1, 3, 5, 7}, 2), "1, 3, ...");
}

}  // namespace
}  // namespace aquasim::runner
