// A set of run indices kept as sorted, disjoint, non-adjacent half-open
// ranges [first, end): a shard, a checkpoint batch or the runs still to do
// is one or a few ranges, so bookkeeping over 10^6 runs costs a few bytes,
// not 8 per run.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

namespace aquasim {

struct RunRange {
  std::uint64_t first = 0;
  std::uint64_t end = 0;
  std::uint64_t size() const { return end - first; }
};

class RunRanges {
 public:
  RunRanges() = default;
  static RunRanges Interval(std::uint64_t first, std::uint64_t end) {
    RunRanges set;
    set.Append(first, end);
    return set;
  }

  // Appends [first, end), which must lie at or after the last range.
  void Append(std::uint64_t first, std::uint64_t end) {
    if (first >= end) return;
    if (!ranges_.empty() && ranges_.back().end == first) {
      ranges_.back().end = end;
    } else {
      ranges_.push_back({first, end});
    }
    size_ += end - first;
  }
  void Append(std::uint64_t index) { Append(index, index + 1); }

  // The runs of [first, end) not in this set.
  RunRanges ComplementWithin(std::uint64_t first, std::uint64_t end) const {
    RunRanges rest;
    std::uint64_t from = first;
    for (const RunRange& r : ranges_) {
      if (r.end <= from) continue;
      if (r.first >= end) break;
      rest.Append(from, std::min(r.first, end));
      from = std::max(from, r.end);
    }
    rest.Append(from, end);
    return rest;
  }

  std::uint64_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const std::vector<RunRange>& ranges() const { return ranges_; }
  std::uint64_t front() const { return ranges_.front().first; }
  std::uint64_t back() const { return ranges_.back().end - 1; }

  // The `position`-th index of the set (position < size()).
  std::uint64_t At(std::uint64_t position) const {
    for (const RunRange& r : ranges_) {
      if (position < r.size()) return r.first + position;
      position -= r.size();
    }
    return 0;
  }
  bool Contains(std::uint64_t index) const {
    const auto it =
        std::upper_bound(ranges_.begin(), ranges_.end(), index,
                         [](std::uint64_t i, const RunRange& r) { return i < r.first; });
    return it != ranges_.begin() && index < std::prev(it)->end;
  }
  // The end of the range holding `index` (which must be in the set).
  std::uint64_t EndOfRangeHolding(std::uint64_t index) const {
    const auto it =
        std::upper_bound(ranges_.begin(), ranges_.end(), index,
                         [](std::uint64_t i, const RunRange& r) { return i < r.first; });
    return it == ranges_.begin() ? index : std::prev(it)->end;
  }

  // "3-5, 9, 12-40" (at most `limit` ranges, then "...").
  std::string Describe(std::size_t limit = 8) const {
    std::string text;
    for (std::size_t i = 0; i < ranges_.size(); ++i) {
      if (i == limit) return text + ", ...";
      if (i > 0) text += ", ";
      text += std::to_string(ranges_[i].first);
      if (ranges_[i].size() > 1) text.append("-").append(std::to_string(ranges_[i].end - 1));
    }
    return text;
  }

 private:
  std::vector<RunRange> ranges_;
  std::uint64_t size_ = 0;
};

}  // namespace aquasim
