// printf-style formatting into a std::string, for messages with numbers
// (a model's errors and failure reasons; the config layer has its own
// shortest-round-trip FormatNumber for values it echoes back).
#pragma once

#include <cstdio>
#include <string>

namespace aquasim {

template <class... Args>
std::string FormatText(const char* format, Args... args) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), format, args...);
  return buffer;
}

}  // namespace aquasim
