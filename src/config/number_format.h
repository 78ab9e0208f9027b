// Shortest round-trip decimal text of a double ("0.1", not
// "0.10000000000000001"), used in messages, schemas and resolved files.
#pragma once

#include <string>

namespace aquasim::config {
std::string FormatNumber(double value);
}  // namespace aquasim::config
