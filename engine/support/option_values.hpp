// Numbers given as option values (limits, seeds, seconds), read strictly: a value that would
// wrap, truncate to "no limit" or mean nothing is refused with the reason.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace aip::support {

/// A whole number in [min, max], written in decimal digits only (no sign, no spaces, no
/// exponent). nullopt with `error` set ("expected a whole number from 1 to 100, found '-5'") for
/// anything else, including a number past `max` such as 2^64.
[[nodiscard]] std::optional<std::uint64_t> parse_count(std::string_view text, std::uint64_t min, std::uint64_t max,
                                                       std::string& error);

/// The largest time limit accepted, in seconds (about 31.7 years): beyond it a count of
/// milliseconds would be an overflow waiting for an addition.
inline constexpr double max_timeout_seconds = 1e9;

/// A time limit in seconds: a finite number from 0 to `max_timeout_seconds`, 0 meaning no
/// limit. The limits count whole milliseconds, so a positive value below 0.001 (which would
/// truncate to 0, no limit) is refused, as are `nan`, `inf` and negative values; others are
/// rounded to the nearest millisecond.
[[nodiscard]] std::optional<std::chrono::milliseconds> parse_timeout(std::string_view text, std::string& error);

}  // namespace aip::support
