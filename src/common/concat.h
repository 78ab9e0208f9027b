// String concatenation by appending: `"a" + std::string` chains make GCC 12
// warn falsely (-Wrestrict, GCC bug 105329), so code that builds text from
// literals and strings uses Concat instead.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>

namespace aquasim {

inline std::string Concat(std::initializer_list<std::string_view> parts) {
  std::size_t size = 0;
  for (const std::string_view part : parts) size += part.size();
  std::string text;
  text.reserve(size);
  for (const std::string_view part : parts) text.append(part);
  return text;
}

}  // namespace aquasim
