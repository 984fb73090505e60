// The state registry: open addressing with linear probing, grown at half load.
#include "aip/statespace/state.hpp"

#include <algorithm>

namespace aip::statespace {

std::size_t StateRegistry::hash(const Word* s) const {
  std::uint64_t h = 0x9e3779b97f4a7c15ULL;
  for (std::size_t i = 0; i < words_; ++i) {
    h ^= s[i] + 0x9e3779b97f4a7c15ULL + (h << 6U) + (h >> 2U);
    h *= 0xff51afd7ed558ccdULL;
  }
  return static_cast<std::size_t>(h ^ (h >> 33U));
}

std::pair<std::uint32_t, bool> StateRegistry::insert(const Word* s) {
  if ((count_ + 1) * 2 > table_.size()) grow();
  const std::size_t mask = table_.size() - 1;
  for (std::size_t i = hash(s) & mask;; i = (i + 1) & mask) {
    const std::uint32_t id = table_[i];
    if (id == empty) {
      const auto fresh = static_cast<std::uint32_t>(count_++);
      data_.insert(data_.end(), s, s + words_);
      table_[i] = fresh;
      return {fresh, true};
    }
    if (std::equal(s, s + words_, get(id))) return {id, false};
  }
}

void StateRegistry::grow() {
  std::vector<std::uint32_t> bigger(table_.size() * 2, empty);
  const std::size_t mask = bigger.size() - 1;
  for (std::uint32_t id = 0; id < count_; ++id) {
    std::size_t i = hash(get(id)) & mask;
    while (bigger[i] != empty) i = (i + 1) & mask;
    bigger[i] = id;
  }
  table_ = std::move(bigger);
}

}  // namespace aip::statespace
