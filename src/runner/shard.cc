// Shard arithmetic (see shard.h).
#include "runner/shard.h"

#include <cerrno>
#include <cstdlib>

#include "common/errors.h"

namespace aquasim::runner {
namespace {

bool ParseCount(const std::string& text, std::uint64_t& value) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos) return false;
  errno = 0;
  char* end = nullptr;
  const unsigned long long parsed = std::strtoull(text.c_str(), &end, 10);
  if (errno != 0 || *end != '\0') return false;
  value = parsed;
  return true;
}

}  // namespace

Shard ParseShard(const std::string& text, const std::string& option) {
  const auto bad = [&](const std::string& why) {
    return InputError(SourceLocation{option, 0, 0}, "",
                      "'" + text + "' is not a shard: " + why +
                          " (write K/N, e.g. 3/8 for the third of 8 shards)");
  };
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos) throw bad("no '/'");
  Shard shard;
  if (!ParseCount(text.substr(0, slash), shard.k) || !ParseCount(text.substr(slash + 1), shard.n)) {
    throw bad("K and N must be whole numbers");
  }
  if (shard.n == 0) throw bad("N must be at least 1");
  if (shard.n > kMaxShards) throw bad("N must be at most " + std::to_string(kMaxShards));
  if (shard.k < 1 || shard.k > shard.n) throw bad("K must be between 1 and N");
  return shard;
}

RunRange ShardRange(std::uint64_t total, const Shard& shard) {
  // Block k covers [floor((k-1)·total/N), floor(k·total/N)), computed as
  // k·q + floor(k·r/N) with total = q·N + r so that nothing overflows
  // (N <= kMaxShards keeps k·r below 2^64).
  const std::uint64_t q = total / shard.n;
  const std::uint64_t r = total % shard.n;
  const auto bound = [&](std::uint64_t k) { return k * q + k * r / shard.n; };
  return RunRange{bound(shard.k - 1), bound(shard.k)};
}

}  // namespace aquasim::runner
