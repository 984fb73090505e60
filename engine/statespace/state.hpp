// Compact states: one bit per atom of the grounded task, packed into 64-bit words.
#pragma once

#include <bit>
#include <cstdint>
#include <vector>

namespace aip::statespace {

using Word = std::uint64_t;

/// Words needed for `atoms` bits (at least one, so every state has a key).
[[nodiscard]] constexpr std::size_t words_for(std::size_t atoms) { return atoms / 64 + 1; }

[[nodiscard]] inline bool test(const Word* s, std::uint32_t a) { return ((s[a >> 6U] >> (a & 63U)) & 1U) != 0; }
inline void set(Word* s, std::uint32_t a) { s[a >> 6U] |= Word{1} << (a & 63U); }
inline void reset(Word* s, std::uint32_t a) { s[a >> 6U] &= ~(Word{1} << (a & 63U)); }

/// Calls `f(atom)` for each atom true in `s` (of `words` words), in increasing order.
template <typename F>
void for_each_atom(const Word* s, std::size_t words, F&& f) {
  for (std::size_t w = 0; w < words; ++w) {
    for (Word bits = s[w]; bits != 0; bits &= bits - 1) {
      f(static_cast<std::uint32_t>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
    }
  }
}

/// Every state met, stored once: packed in one array, found again by an open-addressing hash
/// table of ids. Ids are dense and stable; pointers into the array are not (it grows).
class StateRegistry {
 public:
  explicit StateRegistry(std::size_t words) : words_(words), table_(1024, empty) {}

  /// The id of state `s`, and whether it is new.
  std::pair<std::uint32_t, bool> insert(const Word* s);
  [[nodiscard]] const Word* get(std::uint32_t id) const { return &data_[std::size_t{id} * words_]; }
  [[nodiscard]] std::size_t size() const { return count_; }
  [[nodiscard]] std::size_t words() const { return words_; }
  [[nodiscard]] std::size_t bytes() const { return data_.capacity() * sizeof(Word) + table_.capacity() * 4; }

 private:
  static constexpr std::uint32_t empty = ~std::uint32_t{0};
  [[nodiscard]] std::size_t hash(const Word* s) const;
  void grow();

  std::size_t words_;
  std::vector<Word> data_;
  std::vector<std::uint32_t> table_;
  std::size_t count_ = 0;
};

}  // namespace aip::statespace
