// Edit distance and nearest-candidate suggestions.
#include "aip/support/suggest.hpp"

#include <algorithm>

namespace aip::support {

namespace {

std::size_t levenshtein(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t corner = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, corner + (a[i - 1] == b[j - 1] ? 0U : 1U)});
      corner = up;
    }
  }
  return row[b.size()];
}

std::size_t optimal_string_alignment(std::string_view a, std::string_view b) {
  // Three rows: the one before the previous is needed for swaps.
  std::vector<std::size_t> before(b.size() + 1);
  std::vector<std::size_t> previous(b.size() + 1);
  std::vector<std::size_t> current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        current[j] = std::min(current[j], before[j - 2] + 1);
      }
    }
    std::swap(before, previous);
    std::swap(previous, current);
  }
  return previous[b.size()];
}

// The distance from `word` to `known` if it is a likely slip, else nullopt.
std::optional<std::size_t> slip_distance(std::string_view word, std::string_view known, Slips slips) {
  if (word == known) return std::nullopt;
  std::size_t d = edit_distance(word, known, slips);
  switch (slips) {
    case Slips::spelling:
      if (d <= std::max<std::size_t>(1, word.size() / 3)) return d;
      break;
    case Slips::typing:
      if (d <= (word.size() <= 3 ? 1U : 2U) && d < std::max(word.size(), known.size())) return d;
      break;
  }
  return std::nullopt;
}

}  // namespace

std::size_t edit_distance(std::string_view a, std::string_view b, Slips slips) {
  return slips == Slips::typing ? optimal_string_alignment(a, b) : levenshtein(a, b);
}

bool is_near(std::string_view word, std::string_view known, Slips slips) {
  return slip_distance(word, known, slips).has_value();
}

std::optional<std::string> closest(std::string_view word, const std::vector<std::string>& candidates, Slips slips) {
  std::optional<std::string> best;
  std::size_t best_distance = 0;
  for (const std::string& c : candidates) {
    std::optional<std::size_t> d = slip_distance(word, c, slips);
    if (d && (!best || *d < best_distance)) {
      best = c;
      best_distance = *d;
    }
  }
  return best;
}

}  // namespace aip::support
