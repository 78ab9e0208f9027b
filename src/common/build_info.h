// Program version and git revision, generated at build time
// (cmake/WriteBuildInfo.cmake) and stored as provenance in results files.
#pragma once

namespace aquasim {
const char* ProgramVersion();
const char* GitRevision();
}  // namespace aquasim
