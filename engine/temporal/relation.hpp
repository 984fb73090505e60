// Allen's interval relations as 13-bit sets: the vocabulary of every temporal link in aip.
#pragma once

#include <array>
#include <bit>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace aip::temporal {

/// The 13 base relations of Allen's interval algebra, in the bit order used everywhere.
/// `x R y` for intervals x = [x-, x+], y = [y-, y+]:
///   before <  : x+ < y-          after >  : converse of <
///   equal  =  : x- = y-, x+ = y+
///   meets  m  : x+ = y-          met-by mi
///   overlaps o: x- < y- < x+ < y+  overlapped-by oi
///   during d  : y- < x-, x+ < y+   contains di
///   starts s  : x- = y-, x+ < y+   started-by si
///   finishes f: y- < x-, x+ = y+   finished-by fi
enum class Base : std::uint8_t { before, after, equal, meets, met_by, overlaps, overlapped_by,
                                 during, contains, starts, started_by, finishes, finished_by };

inline constexpr int base_count = 13;

/// The short names of the paper (Fig. 4) and of GQR, indexed by Base.
inline constexpr std::array<std::string_view, base_count> base_names = {
    "<", ">", "=", "m", "mi", "o", "oi", "d", "di", "s", "si", "f", "fi"};

/// A disjunction of base relations. All operations are bit operations.
class Relation {
 public:
  using Bits = std::uint16_t;
  static constexpr Bits all_bits = (1U << base_count) - 1;

  constexpr Relation() = default;
  constexpr explicit Relation(Bits bits) : bits_(static_cast<Bits>(bits & all_bits)) {}
  constexpr Relation(Base b) : bits_(static_cast<Bits>(1U << static_cast<unsigned>(b))) {}  // NOLINT: a base is a relation

  static constexpr Relation empty() { return Relation(); }
  static constexpr Relation universal() { return Relation(all_bits); }

  [[nodiscard]] constexpr Bits bits() const { return bits_; }
  [[nodiscard]] constexpr bool is_empty() const { return bits_ == 0; }
  [[nodiscard]] constexpr bool is_universal() const { return bits_ == all_bits; }
  [[nodiscard]] constexpr bool is_base() const { return std::has_single_bit(bits_); }
  [[nodiscard]] constexpr int size() const { return std::popcount(bits_); }
  [[nodiscard]] constexpr bool contains(Base b) const { return (bits_ >> static_cast<unsigned>(b)) & 1U; }
  [[nodiscard]] constexpr bool subset_of(Relation r) const { return (bits_ & ~r.bits_) == 0; }
  /// The lowest base relation in the set; the set must not be empty.
  [[nodiscard]] constexpr Base first() const { return static_cast<Base>(std::countr_zero(bits_)); }

  /// The converse: x R y  iff  y R^-1 x. Swaps each relation with its inverse (= is its own).
  [[nodiscard]] constexpr Relation converse() const {
    constexpr Bits forward = 0b0'1010'1010'1001;   // < m o d s f
    constexpr Bits backward = 0b1'0101'0101'0010;  // > mi oi di si fi
    constexpr Bits equal = 0b100;
    return Relation(static_cast<Bits>(((bits_ & forward) << 1) | ((bits_ & backward) >> 1) | (bits_ & equal)));
  }

  constexpr Relation operator&(Relation r) const { return Relation(static_cast<Bits>(bits_ & r.bits_)); }
  constexpr Relation operator|(Relation r) const { return Relation(static_cast<Bits>(bits_ | r.bits_)); }
  constexpr Relation operator~() const { return Relation(static_cast<Bits>(~bits_ & all_bits)); }
  constexpr Relation& operator&=(Relation r) { bits_ &= r.bits_; return *this; }
  constexpr Relation& operator|=(Relation r) { bits_ |= r.bits_; return *this; }
  friend constexpr bool operator==(Relation, Relation) = default;

  /// Iterates the base relations of the set in bit order.
  class iterator {
   public:
    constexpr explicit iterator(Bits rest) : rest_(rest) {}
    constexpr Base operator*() const { return static_cast<Base>(std::countr_zero(rest_)); }
    constexpr iterator& operator++() { rest_ &= static_cast<Bits>(rest_ - 1); return *this; }
    friend constexpr bool operator==(iterator, iterator) = default;

   private:
    Bits rest_;
  };
  [[nodiscard]] constexpr iterator begin() const { return iterator(bits_); }
  [[nodiscard]] constexpr iterator end() const { return iterator(0); }

 private:
  Bits bits_ = 0;
};

/// The paper's set notation: `[<, s, o]`; the empty set prints `[]`.
[[nodiscard]] std::string to_string(Relation r);
/// GQR's notation: `( < s o )`; the empty set prints `( )`.
[[nodiscard]] std::string to_gqr(Relation r);
/// The base relation named `name`: a short name (`<`, `mi`, …), a long one (`before`, `met-by`, …)
/// or `equal`.
[[nodiscard]] std::optional<Base> parse_base(std::string_view name);
/// Parses `[<, s, o]`, `( < s o )`, `<`, or a space/comma separated list; nullopt if malformed.
[[nodiscard]] std::optional<Relation> parse_relation(std::string_view text);

}  // namespace aip::temporal
