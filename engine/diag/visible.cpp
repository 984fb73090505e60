// Control characters and invalid UTF-8 shown by name in printed diagnostics.
#include "aip/diag/visible.hpp"

#include <fmt/format.h>

namespace aip::diag {

namespace {

bool is_control(char32_t c) { return (c < 0x20 && c != '\t') || c == 0x7F || (c >= 0x80 && c <= 0x9F); }

}  // namespace

Utf8Char utf8_char_at(std::string_view text, std::size_t i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  unsigned char c = byte(i);
  Utf8Char bad{c, 1, false};
  std::uint32_t n = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
  if (n == 0 || (n == 2 && c < 0xC2) || i + n > text.size()) return bad;
  char32_t code = n == 1 ? c : n == 2 ? (c & 0x1FU) : n == 3 ? (c & 0x0FU) : (c & 0x07U);
  for (std::uint32_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0U) != 0x80U) return bad;
    code = (code << 6) | (byte(i + k) & 0x3FU);
  }
  if ((n == 3 && (code < 0x800 || (code >= 0xD800 && code <= 0xDFFF))) || (n == 4 && (code < 0x10000 || code > 0x10FFFF)))
    return bad;
  return {code, n, true};
}

std::optional<std::uint32_t> first_invalid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    Utf8Char c = utf8_char_at(text, i);
    if (!c.valid) return static_cast<std::uint32_t>(i);
    i += c.length;
  }
  return std::nullopt;
}

std::uint32_t visible_width(const Utf8Char& c) {
  if (!c.valid || (is_control(c.code) && c.code < 0x80)) return 4;
  return is_control(c.code) ? 6 : 1;
}

std::string visible(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    Utf8Char c = utf8_char_at(text, i);
    if (!c.valid || (is_control(c.code) && c.code < 0x80)) out += fmt::format("\\x{:02x}", static_cast<unsigned>(c.code));
    else if (is_control(c.code)) out += fmt::format("\\u{:04x}", static_cast<unsigned>(c.code));
    else out.append(text.substr(i, c.length));
    i += c.length;
  }
  return out;
}

}  // namespace aip::diag
