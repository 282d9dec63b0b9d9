#include "core/decimal.h"

#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <limits>
#include <sstream>

namespace volohm::core {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// The length of a run of digits at `text[at]`.
size_t DigitsAt(std::string_view text, size_t at) {
  size_t end = at;
  while (end < text.size() && IsDigit(text[end])) ++end;
  return end - at;
}

// Digits with no leading zero (a lone "0" is fine).
bool IsPlainDigits(std::string_view digits) {
  if (digits.empty() || DigitsAt(digits, 0) != digits.size()) return false;
  return digits.size() == 1 || digits[0] != '0';
}

}  // namespace

std::optional<uint64_t> ParseDecimalCount(std::string_view text) {
  if (!IsPlainDigits(text)) return std::nullopt;
  uint64_t value = 0;
  for (const char c : text) {
    const uint64_t digit = static_cast<uint64_t>(c - '0');
    if (value > (std::numeric_limits<uint64_t>::max() - digit) / 10) {
      return std::nullopt;
    }
    value = value * 10 + digit;
  }
  return value;
}

std::optional<int64_t> ParseDecimalInteger(std::string_view text) {
  const bool negative = !text.empty() && text[0] == '-';
  const std::optional<uint64_t> magnitude =
      ParseDecimalCount(negative ? text.substr(1) : text);
  if (!magnitude) return std::nullopt;
  const uint64_t limit =
      static_cast<uint64_t>(std::numeric_limits<int64_t>::max()) + negative;
  if (*magnitude > limit) return std::nullopt;
  if (!negative) return static_cast<int64_t>(*magnitude);
  // -(2^63) has no positive twin: negate in unsigned arithmetic.
  return static_cast<int64_t>(0 - *magnitude);
}

std::optional<double> ParseDecimalReal(std::string_view text) {
  size_t at = !text.empty() && text[0] == '-' ? 1 : 0;
  const size_t whole = DigitsAt(text, at);
  if (whole > 0 && !IsPlainDigits(text.substr(at, whole))) return std::nullopt;
  at += whole;
  size_t fraction = 0;
  if (at < text.size() && text[at] == '.') {
    fraction = DigitsAt(text, at + 1);
    at += 1 + fraction;
  }
  if (whole == 0 && fraction == 0) return std::nullopt;
  if (at < text.size() && (text[at] == 'e' || text[at] == 'E')) {
    ++at;
    if (at < text.size() && (text[at] == '+' || text[at] == '-')) ++at;
    const size_t exponent = DigitsAt(text, at);
    if (exponent == 0) return std::nullopt;
    at += exponent;
  }
  if (at != text.size()) return std::nullopt;
  const std::string copy(text);
  const double value = std::strtod(copy.c_str(), nullptr);
  // Overflow is refused; underflow to zero or a subnormal is a fine number.
  if (!std::isfinite(value)) return std::nullopt;
  return value;
}

std::string ShortestDecimal(double value) {
  for (int digits = 6;; ++digits) {
    std::ostringstream out;
    out << std::setprecision(digits) << value;
    if (digits >= std::numeric_limits<double>::max_digits10 ||
        std::strtod(out.str().c_str(), nullptr) == value) {
      return out.str();
    }
  }
}

std::string DecimalProblem(std::string_view text, std::string_view kind) {
  if (kind == "count") {
    return ParseDecimalCount(text) ? ""
                                   : "expected an integer >= 0 in decimal, "
                                     "at most 2^64 - 1 (no sign, no leading "
                                     "zero)";
  }
  if (kind == "integer") {
    return ParseDecimalInteger(text) ? ""
                                     : "expected an integer in decimal (no "
                                       "leading zero)";
  }
  return ParseDecimalReal(text) ? ""
                                : "expected a number: finite, in decimal "
                                  "(such as 2, 0.5 or 1e-3)";
}

}  // namespace volohm::core
