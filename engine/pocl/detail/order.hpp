// A strict partial order over the steps of a partial plan, kept transitively closed as two bit
// matrices (the steps after each step, and the steps before it), so that "is a before b?" is
// one bit and adding an ordering costs O(n²/64).
#pragma once

#include <cstdint>
#include <vector>

namespace aip::pocl::detail {

using StepId = std::uint32_t;

class Order {
 public:
  /// The number of steps the order is over; `grow` adds one, unordered with the others.
  [[nodiscard]] std::size_t size() const { return size_; }
  void grow();

  /// True if a precedes b (directly or through other steps).
  [[nodiscard]] bool before(StepId a, StepId b) const {
    return ((after_[a * stride_ + (b >> 6U)] >> (b & 63U)) & 1U) != 0;
  }
  /// True if a may come before b in some linearisation: a ≠ b and b does not precede a.
  [[nodiscard]] bool may_precede(StepId a, StepId b) const { return a != b && !before(b, a); }

  /// Adds a < b and its consequences; false (the order unchanged) if b ≤ a already.
  bool add(StepId a, StepId b);

  /// The steps in an order consistent with this one, the lower id first among unordered ones.
  [[nodiscard]] std::vector<StepId> linearise() const;
  /// The pairs (a, b) with a < b and no step between them: the order's transitive reduction.
  [[nodiscard]] std::vector<std::pair<StepId, StepId>> reduction() const;

  [[nodiscard]] std::size_t bytes() const { return (after_.capacity() + before_.capacity()) * sizeof(std::uint64_t); }

 private:
  void restride(std::size_t stride);
  static void set(std::vector<std::uint64_t>& m, std::size_t row, std::size_t stride, StepId col) {
    m[row * stride + (col >> 6U)] |= std::uint64_t{1} << (col & 63U);
  }

  std::size_t size_ = 0;
  std::size_t stride_ = 1;  // words a row
  std::vector<std::uint64_t> after_;   // row a: the steps b with a < b
  std::vector<std::uint64_t> before_;  // row b: the steps a with a < b
};

}  // namespace aip::pocl::detail
