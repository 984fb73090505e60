// The bitset of items not done that the flaw selection walks: next, previous and truncation
// against a plain vector of flags, through random pushes, settings and truncations.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "aip/planner/detail/partial_plan.hpp"

namespace aip::planner::detail {
namespace {

TEST(Pending, WalksTheItemsNotDoneAsAVectorOfFlagsWould) {
  std::mt19937 rng(5);
  Pending p;
  std::vector<bool> flags;
  for (int step = 0; step < 20'000; ++step) {
    const unsigned what = rng() % 10;
    if (what < 5 || flags.empty()) {
      const bool pending = rng() % 3 != 0;
      p.push(pending);
      flags.push_back(pending);
    } else if (what < 8) {
      const std::size_t i = rng() % flags.size();
      const bool pending = rng() % 2 == 0;
      p.set(i, pending);
      flags[i] = pending;
    } else if (what == 8) {
      const std::size_t n = rng() % (flags.size() + 1);
      p.truncate(n);
      flags.resize(n);
    }
    const std::size_t from = rng() % (flags.size() + 2);
    std::size_t next = flags.size();
    for (std::size_t i = from; i < flags.size(); ++i) {
      if (flags[i]) {
        next = i;
        break;
      }
    }
    ASSERT_EQ(p.next(from), next) << "step " << step << " from " << from;
    const std::size_t before = std::min(from, flags.size());
    std::size_t previous = flags.size();
    for (std::size_t i = before; i-- > 0;) {
      if (flags[i]) {
        previous = i;
        break;
      }
    }
    ASSERT_EQ(p.previous(before), previous) << "step " << step << " before " << before;
  }
}

}  // namespace
}  // namespace aip::planner::detail
