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

void WriteTextAtomically(const fs::path& path, const std::string& text) {
  const fs::path temp = path.string() + ".tmp";
  {
    std::ofstream out(temp, std::ios::binary);
    out << text;
    if (!out) throw IoError("cannot write '" + temp.string() + "'");
  }
  std::error_code error;
  fs::rename(temp, path, error);
  if (error) throw IoError("cannot write '" + path.string() + "': " + error.message());
}

bool IsBatchName(const std::string& name) {
  return name.rfind("runs-", 0) == 0 && name.size() > 8 &&
         name.compare(name.size() - 3, 3, ".h5") == 0;
}

}  // namespace

std::string JournalManifest(const std::string& merged_text, const std::string& shard,
                            std::uint64_t first, std::uint64_t end) {
  std::string text = "aquasim checkpoint journal\n";
  text += "program: " + std::string(ProgramVersion()) + " " + GitRevision() + "\n";
  text += "experiment: " + HexId(Fnv1a64(merged_text)) + "\n";
  text += "shard: " + (shard.empty() ? std::string("1/1") : shard) + "\n";
  text += "runs: " + std::to_string(first) + "-" + std::to_string(end) + "\n";
  return text;
}

void RemoveStaleTemporaries(const std::string& output) {
  const fs::path target(output);
  const fs::path directory = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string prefix = Concat({".", target.filename().string(), ".tmp-"});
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

RunJournal::RunJournal(const std::string& output, const std::string& manifest, ResumeMode mode,
                       std::ostream& notes)
    : directory_(output + ".partial") {
  std::error_code error;
  const bool existed = fs::exists(directory_, error);
  if (existed && !fs::is_directory(directory_, error)) {
    throw IoError("cannot keep checkpoints in '" + directory_ + "': it is not a directory");
  }
  fs::create_directory(directory_, error);
  if (error) {
    throw IoError("cannot create the checkpoint directory '" + directory_ +
                  "': " + error.message());
  }
  const std::string lock_path = directory_ + "/lock";
  lock_fd_ = ::open(lock_path.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
  if (lock_fd_ < 0) throw IoError("cannot create '" + lock_path + "': " + std::strerror(errno));
  if (::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    ::close(lock_fd_);
    lock_fd_ = -1;
    throw IoError("another aquasim is writing '" + output + "' (its checkpoints in '" + directory_ +
                  "' are locked)");
  }

  // Leftovers of a process killed while writing: temporary files.
  for (const auto& entry : fs::directory_iterator(directory_, error)) {
    const std::string name = entry.path().filename().string();
    if (name.find(".tmp") != std::string::npos) fs::remove(entry.path(), error);
  }
  RemoveStaleTemporaries(output);

  const fs::path manifest_path = fs::path(directory_) / kManifest;
  std::vector<std::string> batches;
  for (const auto& entry : fs::directory_iterator(directory_, error)) {
    const std::string name = entry.path().filename().string();
    if (IsBatchName(name)) batches.push_back(entry.path().string());
  }
  std::sort(batches.begin(), batches.end());
  const bool has_manifest = fs::exists(manifest_path, error);
  const std::string old = has_manifest ? ReadText(manifest_path) : "";
  if (has_manifest && !batches.empty() && old != manifest && mode == ResumeMode::kResumeOrRestart) {
    notes << "aquasim: note: discarding the checkpoints in '" << directory_
          << "': they were made by another program version, experiment or shard\n";
    for (const std::string& batch : batches) fs::remove(batch, error);
    batches.clear();
  }
  if (has_manifest && !batches.empty()) {
    if (mode == ResumeMode::kRefuse) {
      throw InputError(SourceLocation{output, 0, 0}, "",
                       "an interrupted run left " + std::to_string(batches.size()) +
                           " checkpoint batch" + (batches.size() == 1 ? "" : "es") + " in '" +
                           directory_ +
                           "'; pass --resume to finish only the missing runs, or remove that "
                           "directory to start over");
    }
    if (old != manifest) {
      throw InputError(SourceLocation{output, 0, 0}, "",
                       "cannot resume: the checkpoints in '" + directory_ +
                           "' were made by another program version, experiment or shard:\n" + old +
                           "now:\n" + manifest +
                           "remove that directory to start over (or pass --resume-or-restart), or "
                           "write to another output");
    }
    for (const std::string& batch : batches) {
      try {
        // Every chunk is read through its checksum: a damaged batch is
        // rerun, not merged.
        io::ResultsPart part = io::ReadResultsPart(batch);
        io::VerifyResultsData(io::OpenResultsFile(batch).file.get(), batch);
        parts_.push_back(std::move(part));
      } catch (const IoError& e) {
        notes << "aquasim: note: discarding an unreadable checkpoint (" << e.what()
              << "); its runs are run again\n";
        fs::remove(batch, error);
      }
    }
  } else {
    // A fresh journal (or one killed before its first batch).
    for (const std::string& batch : batches) fs::remove(batch, error);
  }
  WriteTextAtomically(manifest_path, manifest);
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
  std::error_code error;
  fs::remove_all(directory_, error);
  if (lock_fd_ >= 0) ::close(lock_fd_);
  lock_fd_ = -1;
}

}  // namespace aquasim::runner
