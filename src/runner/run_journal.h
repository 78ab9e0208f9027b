// The checkpoint journal of `aquasim run`: OUTPUT.partial/ holds a manifest
// (which program, experiment and shard it belongs to) and the batch files
// completed so far, each a complete results file of consecutive runs
// written to a temporary name and renamed, so a SIGKILL at any moment
// loses at most the batch in progress. `run --resume` reopens the journal,
// keeps its batches (each read through its checksums: a damaged one is
// discarded and its runs run again) and runs only the rest; the finished output is the
// merge of the batches (results_merge.h), after which the journal goes.
// An exclusive lock keeps two processes from writing one output. An
// existing OUTPUT.partial/ that aquasim did not make (no manifest, files of
// someone else's) is refused, and only aquasim's own files are ever deleted.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "io/results_merge.h"

namespace aquasim::runner {

// What to do with the checkpoints of an earlier, interrupted run: refuse to
// start (the default: never throw work away silently), resume them (and
// refuse another experiment's), or resume them when they are this
// experiment's and discard them otherwise (for Make rules, which rerun a
// target exactly when its experiment changed).
enum class ResumeMode { kRefuse, kResume, kResumeOrRestart };

class RunJournal {
 public:
  // Opens (creating) the journal of `output`. An existing journal is kept
  // or refused as `mode` says (an InputError saying what to do); a kept
  // batch that cannot be read is discarded with a note on `notes`.
  RunJournal(const std::string& output, const std::string& manifest, ResumeMode mode,
             std::ostream& notes);
  RunJournal(const RunJournal&) = delete;
  RunJournal& operator=(const RunJournal&) = delete;
  ~RunJournal();

  const std::string& directory() const { return directory_; }
  // The completed batches, in the order found or added.
  const std::vector<io::ResultsPart>& parts() const { return parts_; }
  // The runs the batches hold (a run in two batches counts once).
  RunRanges Completed() const;
  std::uint64_t completed_runs() const { return Completed().size(); }
  // Where the batch starting at run `first_index` goes.
  std::string BatchPath(std::uint64_t first_index) const;
  // Records a batch just committed at `path`.
  void Add(const std::string& path);
  // Deletes the journal's files (the output is complete), and the
  // directory unless it holds files aquasim did not write (then a note).
  void Remove();

 private:
  // Creates the directory, or checks that an existing one is aquasim's; locks it.
  void OpenDirectory(const std::string& output);
  // Keeps (resumes) the batches of an earlier run, or refuses them.
  void KeepBatches(const std::string& output, const std::vector<std::string>& batches,
                   const std::string& old, const std::string& manifest, ResumeMode mode);

  std::string directory_;
  std::ostream* notes_;
  int lock_fd_ = -1;
  std::vector<io::ResultsPart> parts_;
};

// The manifest text of a run: program, experiment (a hash of its merged
// text), the files its models read with their digests (lines "NAME
// DIGEST", Experiment::model_files_text()) and the runs it covers.
std::string JournalManifest(const std::string& merged_text, const std::string& model_files,
                            const std::string& shard, std::uint64_t first, std::uint64_t end);

// The manifest of the journal of `output` as an earlier run left it ("" when
// there is none).
std::string ExistingManifest(const std::string& output);

// Removes temporary files left next to `output` by aquasim processes that
// were killed (".NAME.tmp-PID" whose PID is gone).
void RemoveStaleTemporaries(const std::string& output);

}  // namespace aquasim::runner
