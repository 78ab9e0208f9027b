// Shard arithmetic (runner/shard.h) and run-range descriptions of merge
// messages (io/results_merge.h).
#include "runner/shard.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/errors.h"
#include "common/run_ranges.h"

namespace aquasim::runner {
namespace {

using aquasim::RunRanges;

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

RunRanges Of(const std::vector<std::uint64_t>& indices) {
  RunRanges set;
  for (const std::uint64_t i : indices) set.Append(i);
  return set;
}

TEST(RunRanges, KeepsConsecutiveRunsAsOneRange) {
  const RunRanges set = Of({1, 2, 3, 7, 9, 10});
  EXPECT_EQ(set.ranges().size(), 3u);
  EXPECT_EQ(set.size(), 6u);
  EXPECT_EQ(set.Describe(), "1-3, 7, 9-10");
  EXPECT_EQ(Of({}).Describe(), "");
  EXPECT_EQ(Of({4}).Describe(), "4");
  EXPECT_EQ(Of({1, 3, 5, 7}).Describe(2), "1, 3, ...");
  EXPECT_EQ(set.At(0), 1u);
  EXPECT_EQ(set.At(3), 7u);
  EXPECT_EQ(set.At(5), 10u);
  EXPECT_EQ(set.EndOfRangeHolding(2), 4u);
  EXPECT_EQ(set.EndOfRangeHolding(7), 8u);
  EXPECT_EQ(set.EndOfRangeHolding(9), 11u);
}

TEST(RunRanges, ComplementWithinARange) {
  const RunRanges set = Of({1, 2, 3, 7, 9, 10});
  EXPECT_EQ(set.ComplementWithin(0, 12).Describe(), "0, 4-6, 8, 11");
  EXPECT_EQ(set.ComplementWithin(2, 9).Describe(), "4-6, 8");
  EXPECT_EQ(set.ComplementWithin(1, 4).size(), 0u);
  EXPECT_EQ(RunRanges().ComplementWithin(5, 8).Describe(), "5-7");
  // A million runs, one range.
  EXPECT_EQ(RunRanges::Interval(0, 1000000).ranges().size(), 1u);
}

}  // namespace
}  // namespace aquasim::runner
