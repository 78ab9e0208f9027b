// What stops a plain YAML scalar that looks like a number from being read as
// one, so that the message says why: numbers are decimal (yaml-cpp would
// read 0x10 as an integer but not as a real, so hexadecimal and octal are
// refused for both), a leading zero without a point (0120: octal to YAML 1.1
// readers such as PyYAML, decimal to YAML 1.2) is refused, and a decimal that overflows a double
// (1e400) or underflows to zero (1e-400) is named as such instead of "not a number" or "value 0 is
// out of range".
#pragma once

#include <string>

namespace aquasim::config {

// The problem with `text` as a number, or "" when it has none that the
// number parser would hide.
std::string NumberTextProblem(const std::string& text);

}  // namespace aquasim::config
