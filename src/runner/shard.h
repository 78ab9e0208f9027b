// Shards: `run --shard K/N` runs the K-th of N contiguous, count-balanced
// blocks of a sweep's run indices (block sizes differ by at most one run).
// Runs keep their global index and id, so `merge` can put the shards back
// together into the file an unsharded run writes.
#pragma once

#include <cstdint>
#include <string>

#include "common/run_ranges.h"

namespace aquasim::runner {

inline constexpr std::uint64_t kMaxShards = 1000000000;

struct Shard {
  std::uint64_t k = 1;  // 1-based
  std::uint64_t n = 1;
  bool whole() const { return n == 1; }
  std::string Text() const { return std::to_string(k) + "/" + std::to_string(n); }
};

// Parses "K/N" (1 <= K <= N); throws InputError naming `option` otherwise.
Shard ParseShard(const std::string& text, const std::string& option = "--shard");

// The runs [first, end) of shard `shard` of `total` runs.
RunRange ShardRange(std::uint64_t total, const Shard& shard);

}  // namespace aquasim::runner
