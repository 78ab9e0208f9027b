// Number text checks (see number_text.h).
#include "config/number_text.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "common/concat.h"

namespace aquasim::config {
namespace {

// [-+]?(digits[.digits] | .digits)([eE][-+]?digits)? with a nonzero digit
// somewhere in the mantissa reported through `nonzero`.
bool IsDecimal(const std::string& text, bool& nonzero) {
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  std::size_t digits = 0;
  nonzero = false;
  const auto mantissa_digits = [&] {
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
      nonzero = nonzero || text[i] != '0';
      ++i;
      ++digits;
    }
  };
  mantissa_digits();
  if (i < text.size() && text[i] == '.') {
    ++i;
    mantissa_digits();
  }
  if (digits == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
    std::size_t exponent = 0;
    while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
      ++i;
      ++exponent;
    }
    if (exponent == 0) return false;
  }
  return i == text.size();
}

}  // namespace

std::string NumberTextProblem(const std::string& text) {
  std::size_t sign = text.empty() || (text[0] != '-' && text[0] != '+') ? 0 : 1;
  if (text.size() > sign + 1 && text[sign] == '0' &&
      (text[sign + 1] == 'x' || text[sign + 1] == 'X' || text[sign + 1] == 'o' ||
       text[sign + 1] == 'O')) {
    return Concat(
        {"'", text, "' is hexadecimal or octal: numbers in experiment files are decimal"});
  }
  bool nonzero = false;
  if (!IsDecimal(text, nonzero)) return "";
  if (text.size() > sign + 1 && text[sign] == '0' &&
      std::isdigit(static_cast<unsigned char>(text[sign + 1])) &&
      text.find('.') == std::string::npos) {
    // YAML 1.1 readers (PyYAML among them) take 0120 as octal 80 (and
    // 012e3 as text), YAML 1.2 as decimal 120: a file that means one
    // thing to every reader writes neither. (With a point, 00.5, they
    // agree.)
    const std::size_t first = text.find_first_not_of('0', sign);
    const bool digit_follows =
        first < text.size() && std::isdigit(static_cast<unsigned char>(text[first]));
    const std::string plain = Concat({text.substr(0, sign), digit_follows ? "" : "0",
                                      first < text.size() ? text.substr(first) : ""});
    return Concat({"'", text,
                   "' has a leading zero, which YAML 1.1 readers take for octal and "
                   "YAML 1.2 readers for decimal: write ",
                   plain});
  }
  errno = 0;
  const double value = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE && std::isinf(value)) {
    return Concat({"'", text, "' overflows: the largest finite number is about 1.8e308"});
  }
  if (errno == ERANGE && value == 0.0 && nonzero) {
    return Concat({"'", text, "' underflows to 0: the smallest positive number is about 4.9e-324"});
  }
  return "";
}

}  // namespace aquasim::config
