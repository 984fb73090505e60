// "Did you mean": the closest candidate to a misspelt name.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aip::support {

/// Which slips a suggestion forgives, by where the word was written.
enum class Slips : std::uint8_t {
  /// A name misspelt in a file: Levenshtein edits (insert, delete or replace a byte), at most one
  /// for short words and a third of the word's length for longer ones.
  spelling,
  /// A word typed at a prompt, where swapped neighbours are the commonest slip: Levenshtein edits
  /// and swaps of two neighbours (optimal string alignment, so `wyh` is one edit from `why`), one
  /// for words of up to three letters and two for longer ones, and never a rewrite of a whole word
  /// (`a` does not suggest `?`).
  typing,
};

/// Edit distance between two strings (bytes): Levenshtein's, plus a swap of neighbours costing one
/// under `Slips::typing`.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b, Slips slips = Slips::spelling);

/// True if `word` differs from `known` and is close enough to be a slip for it.
[[nodiscard]] bool is_near(std::string_view word, std::string_view known, Slips slips = Slips::spelling);

/// The candidate nearest to `word` among those `is_near` it, if any. Ties go to the first candidate.
[[nodiscard]] std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& candidates,
                                                 Slips slips = Slips::spelling);

}  // namespace aip::support
