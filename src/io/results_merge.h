// Merging results files that hold disjoint parts of one sweep (the shards of
// `run --shard`, the checkpoint batches of an interrupted run) into one file
// whose datasets equal those of an unsharded run: the parts are checked
// (same experiment, same program, every run of the range exactly once, else
// the missing and duplicated runs are named), ordered by run index, and
// copied row by row (tables converted field by field, signal chunks copied
// as stored, no recompression).
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "io/results_file.h"
#include "io/results_writer.h"

namespace aquasim::io {

// What one results file holds.
struct ResultsPart {
  std::string path;
  ResultsIdentity identity;
  RunRanges runs;  // the run indices it holds, in row order
  StatusCounts statuses;
};

// Opens `path` and reads its identity and run indices (IoError if it is not
// a readable results file).
ResultsPart ReadResultsPart(const std::string& path);

// Checks that `parts` can be merged into runs [first, end) of one sweep and
// returns them in run order. Throws InputError naming the offending files:
// a different experiment or program, runs outside the range, duplicated
// runs, missing runs (unless `allow_missing`), parts whose runs interleave.
std::vector<ResultsPart> PlanMerge(std::vector<ResultsPart> parts, std::uint64_t first,
                                   std::uint64_t end, bool allow_missing = false);

// Appends every run of `part` to `writer` (whose header is the same
// experiment's). `stop` is polled between blocks; when it returns true the
// copy ends early and CopyRuns returns false.
bool CopyRuns(const ResultsPart& part, ResultsWriter& writer,
              const std::function<bool()>& stop = {});

}  // namespace aquasim::io
