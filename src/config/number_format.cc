// Shortest round-trip formatting of doubles via std::to_chars.
#include "config/number_format.h"

#include <charconv>
#include <cmath>

namespace aquasim::config {

std::string FormatNumber(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  std::string text(buffer, result.ptr);
  // YAML 1.1 readers (PyYAML) take "4e-05" for a string: write "4.0e-05".
  const auto e = text.find('e');
  if (e != std::string::npos && text.find('.') == std::string::npos) {
    text.insert(e, ".0");
  }
  return text;
}

}  // namespace aquasim::config
