// Checkpoint journal (see run_journal.h).
#include "runner/run_journal.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/types.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "common/build_info.h"
#include "common/concat.h"
#include "common/errors.h"
#include "common/hash.h"
#include "io/output_paths.h"

namespace aquasim::runner {
namespace fs = std::filesystem;
namespace {

constexpr const char* kManifest = "manifest";

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

bool IsBatchName(const std::string& name) {
  return name.rfind("runs-", 0) == 0 && name.size() > 8 &&
         name.compare(name.size() - 3, 3, ".h5") == 0;
}

}  // namespace

std::string JournalManifest(const std::string& merged_text, const std::string& model_files,
                            const std::string& shard, std::uint64_t first, std::uint64_t end) {
  std::string text = "aquasim checkpoint journal\n";
  text += "program: " + std::string(ProgramVersion()) + " " + GitRevision() + "\n";
  text += "experiment: " + HexId(Fnv1a64(merged_text)) + "\n";
  std::size_t line = 0;
  while (line < model_files.size()) {
    const std::size_t end_of_line = model_files.find('\n', line);
    text += "model file: " + model_files.substr(line, end_of_line - line) + "\n";
    line = end_of_line == std::string::npos ? model_files.size() : end_of_line + 1;
  }
  text += "shard: " + (shard.empty() ? std::string("1/1") : shard) + "\n";
  text += "runs: " + std::to_string(first) + "-" + std::to_string(end) + "\n";
  return text;
}

std::string ExistingManifest(const std::string& output) {
  const fs::path path = fs::path(io::SiblingPath(output, "", ".partial")) / kManifest;
  std::error_code error;
  return fs::is_regular_file(path, error) ? ReadText(path) : "";
}

void RemoveStaleTemporaries(const std::string& output) {
  const fs::path target(output);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = fs::path(io::TemporaryPrefix(output)).filename().string();
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (name.rfind(prefix, 0) != 0) continue;
    const std::string pid_text = name.substr(prefix.size());
    if (pid_text.empty() || pid_text.find_first_not_of("0123456789") != std::string::npos) {
      continue;
    }
    const pid_t pid = static_cast<pid_t>(std::stol(pid_text));
    if (pid != ::getpid() && ::kill(pid, 0) != 0 && errno == ESRCH) {
      fs::remove(entry.path(), error);
    }
  }
}

namespace {

constexpr const char* kLock = "lock";
constexpr const char* kManifestHeading = "aquasim checkpoint journal\n";

// A name aquasim makes in a journal: the lock, the manifest, batch files,
// and the temporaries of either (".NAME.tmp-PID").
bool IsTemporaryName(const std::string& name) {
  return name.size() > 1 && name[0] == '.' && name.find(".tmp-") != std::string::npos &&
         (IsBatchName(name.substr(1, name.find(".tmp-") - 1)) ||
          name.rfind(".manifest.tmp-", 0) == 0);
}
bool IsJournalName(const std::string& name) {
  return name == kLock || name == kManifest || IsBatchName(name) || IsTemporaryName(name);
}

// The entries of `directory` that aquasim did not make.
std::vector<std::string> ForeignEntries(const fs::path& directory) {
  std::vector<std::string> foreign;
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory, error)) {
    const std::string name = entry.path().filename().string();
    if (!IsJournalName(name)) foreign.push_back(name);
  }
  std::sort(foreign.begin(), foreign.end());
  return foreign;
}

std::string ListNames(const std::vector<std::string>& names) {
  std::string text;
  for (std::size_t i = 0; i < names.size() && i < 3; ++i) text += (i ? ", " : "") + names[i];
  return names.size() > 3 ? text + ", ..." : text;
}

}  // namespace

RunJournal::RunJournal(const std::string& output, const std::string& manifest, ResumeMode mode,
                       std::ostream& notes)
    : directory_(io::SiblingPath(output, "", ".partial")), notes_(&notes) {
  OpenDirectory(output);
  // Leftovers of a process killed while writing: its temporary files.
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory_, error)) {
    if (IsTemporaryName(entry.path().filename().string())) fs::remove(entry.path(), error);
  }
  RemoveStaleTemporaries(output);

  const fs::path manifest_path = fs::path(directory_) / kManifest;
  std::vector<std::string> batches;
  for (const auto& entry : fs::directory_iterator(directory_, error)) {
    const std::string name = entry.path().filename().string();
    if (IsBatchName(name)) batches.push_back(entry.path().string());
  }
  std::sort(batches.begin(), batches.end());
  const std::string old = fs::exists(manifest_path, error) ? ReadText(manifest_path) : "";
  if (!batches.empty() && old != manifest && mode == ResumeMode::kResumeOrRestart) {
    notes << "aquasim: note: discarding the checkpoints in '" << directory_
          << "': they were made by another program version, experiment, model file or shard\n";
    for (const std::string& batch : batches) fs::remove(batch, error);
    batches.clear();
  }
  if (!batches.empty()) KeepBatches(output, batches, old, manifest, mode);
  io::WriteFileAtomically(manifest_path.string(), manifest, "the checkpoint manifest");
}

void RunJournal::OpenDirectory(const std::string& output) {
  std::error_code error;
  const bool existed = fs::exists(fs::symlink_status(directory_, error));
  if (existed && !fs::is_directory(fs::symlink_status(directory_, error))) {
    throw InputError(SourceLocation{"--output", 0, 0}, "",
                     "'" + directory_ + "' (where the checkpoints of '" + output +
                         "' go) exists and is not a directory; move it away or choose another "
                         "output");
  }
  if (!existed) {
    fs::create_directory(directory_, error);
    if (error) {
      throw IoError("cannot create the checkpoint directory '" + directory_ +
                    "': " + error.message());
    }
  }
  // An existing directory is only used when aquasim made it: it has a
  // journal's manifest, or nothing but the files of one killed at its start.
  const fs::path manifest_path = fs::path(directory_) / kManifest;
  const bool has_manifest = fs::is_regular_file(manifest_path, error) &&
                            ReadText(manifest_path).rfind(kManifestHeading, 0) == 0;
  const std::vector<std::string> foreign = ForeignEntries(directory_);
  if (existed && ((!has_manifest && fs::exists(manifest_path, error)) ||
                  (!has_manifest && !foreign.empty()))) {
    throw InputError(SourceLocation{"--output", 0, 0}, "",
                     "'" + directory_ + "' exists but is not an aquasim checkpoint directory (" +
                         (foreign.empty() ? std::string("its manifest is not one")
                                          : "it holds " + ListNames(foreign)) +
                         "); aquasim neither deletes nor writes into it: move it away or choose "
                         "another output");
  }
  const std::string lock_path = (fs::path(directory_) / kLock).string();
  lock_fd_ = ::open(lock_path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw IoError("cannot create '" + lock_path + "': " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw IoError("another aquasim is writing '" + output + "' (its checkpoints in '" + directory_ +
                  "' are locked)");
  }
}

void RunJournal::KeepBatches(const std::string& output, const std::vector<std::string>& batches,
                             const std::string& old, const std::string& manifest, ResumeMode mode) {
  if (mode == ResumeMode::kRefuse) {
    throw InputError(SourceLocation{output, 0, 0}, "",
                     "an interrupted run left " + std::to_string(batches.size()) +
                         " checkpoint batch" + (batches.size() == 1 ? "" : "es") + " in '" +
                         directory_ +
                         "'; pass --resume to finish only the missing runs, or remove that "
                         "directory to start over");
  }
  if (old != manifest) {
    throw InputError(
        SourceLocation{output, 0, 0}, "",
        "cannot resume: the checkpoints in '" + directory_ +
            "' were made by another program version, experiment, model file or shard:\n" + old +
            "now:\n" + manifest +
            "remove that directory to start over (or pass --resume-or-restart), or "
            "write to another output");
  }
  std::error_code error;
  for (const std::string& batch : batches) {
    try {
      // Every chunk and every string is read through its checksum: a
      // damaged batch is rerun, not merged.
      io::ResultsPart part = io::ReadResultsPart(batch);
      io::VerifyResultsData(io::OpenResultsFile(batch).file.get(), batch);
      parts_.push_back(std::move(part));
    } catch (const IoError& e) {
      *notes_ << "aquasim: note: discarding an unreadable checkpoint (" << e.what()
              << "); its runs are run again\n";
      fs::remove(batch, error);
    }
  }
}

RunJournal::~RunJournal() {
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

RunRanges RunJournal::Completed() const {
  std::vector<RunRange> pieces;
  for (const auto& part : parts_) {
    pieces.insert(pieces.end(), part.runs.ranges().begin(), part.runs.ranges().end());
  }
  std::sort(pieces.begin(), pieces.end(),
            [](const RunRange& a, const RunRange& b) { return a.first < b.first; });
  RunRanges done;
  for (const RunRange& piece : pieces) {
    done.Append(done.empty() ? piece.first : std::max(piece.first, done.back() + 1), piece.end);
  }
  return done;
}

std::string RunJournal::BatchPath(std::uint64_t first_index) const {
  char name[48];
  std::snprintf(name, sizeof(name), "runs-%012llu.h5",
                static_cast<unsigned long long>(first_index));
  return (fs::path(directory_) / name).string();
}

void RunJournal::Add(const std::string& path) { parts_.push_back(io::ReadResultsPart(path)); }

void RunJournal::Remove() {
  // Only what aquasim wrote goes; a directory that also holds someone
  // else's files stays, with them.
  std::error_code error;
  for (const auto& entry : fs::directory_iterator(directory_, error)) {
    const std::string name = entry.path().filename().string();
    if (IsJournalName(name) && name != kLock) fs::remove(entry.path(), error);
  }
  fs::remove(fs::path(directory_) / kLock, error);
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
  if (!fs::remove(directory_, error)) {
    *notes_ << "aquasim: note: left '" << directory_ << "' in place: it holds files aquasim did "
            << "not write (" << ListNames(ForeignEntries(directory_)) << ")\n";
  }
}

}  // namespace aquasim::runner
