// Strict reading of the numbers given to limits and seeds on command lines.
#include "aip/support/option_values.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

namespace aip::support {

std::optional<std::uint64_t> parse_count(std::string_view text, std::uint64_t min, std::uint64_t max,
                                         std::string& error) {
  std::uint64_t v = 0;
  const char* end = text.data() + text.size();
  bool digits = !text.empty() && text.find_first_not_of("0123456789") == std::string_view::npos;
  auto [p, ec] = digits ? std::from_chars(text.data(), end, v) : std::from_chars_result{text.data(), std::errc::invalid_argument};
  if (!digits || ec != std::errc() || p != end || v < min || v > max) {
    error = fmt::format("expected a whole number from {} to {}, found '{}'", min, max, text);
    return std::nullopt;
  }
  return v;
}

std::optional<std::chrono::milliseconds> parse_timeout(std::string_view text, std::string& error) {
  std::string s(text);
  char* end = nullptr;
  double seconds = s.empty() ? std::nan("") : std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || !std::isfinite(seconds) || seconds < 0 ||
      seconds > max_timeout_seconds) {
    error = fmt::format("expected seconds from 0 (no limit) to {:.0f}, found '{}'", max_timeout_seconds, text);
    return std::nullopt;
  }
  if (seconds > 0 && seconds < 0.001) {
    error = fmt::format("'{}' is below the resolution of the limits, 0.001 seconds (0 means no limit)", text);
    return std::nullopt;
  }
  return std::chrono::milliseconds(std::llround(seconds * 1000));
}

}  // namespace aip::support
