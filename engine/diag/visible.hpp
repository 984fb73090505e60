// Text from the input made safe to print: control and escape characters and bytes that are not
// UTF-8 are shown by name, so a crafted file cannot move the cursor, clear the screen or set a
// terminal's title through a diagnostic.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace aip::diag {

/// The offset of the first byte that does not start or continue a valid UTF-8 sequence
/// (overlong forms, surrogates and code points past U+10FFFF included), or nullopt.
[[nodiscard]] std::optional<std::uint32_t> first_invalid_utf8(std::string_view text);

/// One character of UTF-8 text at a byte offset: its code point and length in bytes; a byte that
/// starts no valid sequence is one character of its own with `valid` false.
struct Utf8Char {
  char32_t code = 0;
  std::uint32_t length = 1;
  bool valid = true;
};
[[nodiscard]] Utf8Char utf8_char_at(std::string_view text, std::size_t offset);

/// `text` as it is safe to show on a terminal: C0 controls but tab, DEL and C1 controls become
/// `\x1b`, `\x7f`, `\u009b`; a byte that is not UTF-8 becomes `\xff`. Other text is unchanged.
[[nodiscard]] std::string visible(std::string_view text);

/// How many columns the character takes once made visible (1 for ordinary characters, 4 for
/// `\x1b`, 6 for `\u009b`).
[[nodiscard]] std::uint32_t visible_width(const Utf8Char& c);

}  // namespace aip::diag
