// The closed partial order: rows grow by doubling their width; an ordering a < b adds every
// step at or after b to the rows of every step at or before a (and the mirror image).
#include "aip/pocl/detail/order.hpp"

#include <bit>

namespace aip::pocl::detail {

void Order::restride(std::size_t stride) {
  std::vector<std::uint64_t> after(stride * (size_ + 1) * 2, 0);
  std::vector<std::uint64_t> before(after.size(), 0);
  for (std::size_t r = 0; r < size_; ++r) {
    for (std::size_t w = 0; w < stride_; ++w) {
      after[r * stride + w] = after_[r * stride_ + w];
      before[r * stride + w] = before_[r * stride_ + w];
    }
  }
  after_ = std::move(after);
  before_ = std::move(before);
  stride_ = stride;
}

void Order::grow() {
  if (size_ + 1 > stride_ * 64) {
    restride(stride_ * 2);
  } else if ((size_ + 1) * stride_ > after_.size()) {
    after_.resize(std::max<std::size_t>(stride_ * 8, after_.size() * 2), 0);
    before_.resize(after_.size(), 0);
  }
  ++size_;
}

bool Order::add(StepId a, StepId b) {
  if (a == b || before(b, a)) return false;
  if (before(a, b)) return true;
  // Rows to widen: a and the steps before it get b and the steps after it, and conversely.
  std::vector<StepId> lows{a};
  std::vector<StepId> highs{b};
  for (std::size_t w = 0; w < stride_; ++w) {
    for (std::uint64_t bits = before_[a * stride_ + w]; bits != 0; bits &= bits - 1) {
      lows.push_back(static_cast<StepId>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
    }
    for (std::uint64_t bits = after_[b * stride_ + w]; bits != 0; bits &= bits - 1) {
      highs.push_back(static_cast<StepId>(w * 64 + static_cast<std::size_t>(std::countr_zero(bits))));
    }
  }
  for (StepId l : lows) {
    for (std::size_t w = 0; w < stride_; ++w) after_[l * stride_ + w] |= after_[b * stride_ + w];
    set(after_, l, stride_, b);
  }
  for (StepId h : highs) {
    for (std::size_t w = 0; w < stride_; ++w) before_[h * stride_ + w] |= before_[a * stride_ + w];
    set(before_, h, stride_, a);
  }
  return true;
}

std::vector<StepId> Order::linearise() const {
  // Kahn's algorithm on the closed order: a step is ready when no unplaced step precedes it.
  std::vector<StepId> out;
  std::vector<bool> placed(size_, false);
  while (out.size() < size_) {
    for (StepId s = 0; s < size_; ++s) {
      if (placed[s]) continue;
      bool ready = true;
      for (StepId p = 0; p < size_ && ready; ++p) ready = placed[p] || !before(p, s);
      if (ready) {
        placed[s] = true;
        out.push_back(s);
        break;
      }
    }
  }
  return out;
}

std::vector<std::pair<StepId, StepId>> Order::reduction() const {
  std::vector<std::pair<StepId, StepId>> out;
  for (StepId a = 0; a < size_; ++a) {
    for (StepId b = 0; b < size_; ++b) {
      if (!before(a, b)) continue;
      bool direct = true;
      for (StepId c = 0; c < size_ && direct; ++c) direct = !(before(a, c) && before(c, b));
      if (direct) out.emplace_back(a, b);
    }
  }
  return out;
}

}  // namespace aip::pocl::detail
