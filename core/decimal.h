// Numbers as a user writes them, read strictly: plain decimal only, so that
// "010" is never octal, "0x10" never hex, "" never 0 and "-1" never 2^64 - 1.
// The flag parser and the config readers go through these.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace volohm::core {

// An integer in decimal: an optional '-', then 0 or digits without a leading
// zero. Empty when `text` is anything else or lies outside int64.
std::optional<int64_t> ParseDecimalInteger(std::string_view text);

// A non-negative decimal integer that fits uint64 (no sign at all).
std::optional<uint64_t> ParseDecimalCount(std::string_view text);

// A finite number in decimal: [-]digits[.digits][e[+-]digits], or .digits;
// the integer part has no leading zero. Empty for hex, inf, nan, overflow
// and anything else.
std::optional<double> ParseDecimalReal(std::string_view text);

// The shortest decimal that reads back to `value` exactly ("0.08", not
// "0.080000000000000002"), for files that are read again.
std::string ShortestDecimal(double value);

// Why `text` is not a number of the kind asked for, as "expected ...", or
// empty when it is one. `kind` is "integer", "count" (>= 0) or "real".
std::string DecimalProblem(std::string_view text, std::string_view kind);

}  // namespace volohm::core
