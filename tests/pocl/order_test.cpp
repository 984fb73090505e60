// The closed partial order of a partial plan: transitivity, cycles refused, growth past a row's
// 64 bits, linearisations and the transitive reduction.
#include <gtest/gtest.h>

#include "aip/pocl/detail/order.hpp"

namespace aip::pocl::detail {
namespace {

TEST(PoclOrder, KeepsTheTransitiveClosureAndRefusesCycles) {
  Order o;
  for (int i = 0; i < 4; ++i) o.grow();
  EXPECT_TRUE(o.add(0, 1));
  EXPECT_TRUE(o.add(2, 3));
  EXPECT_TRUE(o.add(1, 2));
  EXPECT_TRUE(o.before(0, 3));
  EXPECT_TRUE(o.before(0, 2));
  EXPECT_TRUE(o.before(1, 3));
  EXPECT_FALSE(o.before(3, 0));
  EXPECT_FALSE(o.add(3, 0));
  EXPECT_FALSE(o.add(2, 2));
  EXPECT_FALSE(o.before(3, 0));  // a refused ordering leaves the order as it was
  EXPECT_TRUE(o.may_precede(0, 3));
  EXPECT_FALSE(o.may_precede(3, 1));
}

TEST(PoclOrder, GrowsPastOneWordARow) {
  Order o;
  for (StepId i = 0; i < 200; ++i) {
    o.grow();
    if (i > 0) ASSERT_TRUE(o.add(i - 1, i));
  }
  EXPECT_TRUE(o.before(0, 199));
  EXPECT_TRUE(o.before(63, 64));
  EXPECT_TRUE(o.before(5, 130));
  EXPECT_FALSE(o.before(130, 5));
  const std::vector<StepId> line = o.linearise();
  ASSERT_EQ(line.size(), 200U);
  for (StepId i = 0; i < 200; ++i) EXPECT_EQ(line[i], i);
  EXPECT_EQ(o.reduction().size(), 199U);  // the chain's own links, none of the implied pairs
}

TEST(PoclOrder, LinearisesConsistentlyAndReducesToTheDirectPairs) {
  Order o;
  for (int i = 0; i < 5; ++i) o.grow();
  o.add(4, 2);
  o.add(2, 0);
  o.add(4, 0);
  o.add(3, 1);
  const std::vector<StepId> line = o.linearise();
  std::vector<std::size_t> at(5);
  for (std::size_t i = 0; i < line.size(); ++i) at[line[i]] = i;
  EXPECT_LT(at[4], at[2]);
  EXPECT_LT(at[2], at[0]);
  EXPECT_LT(at[3], at[1]);
  const auto r = o.reduction();
  EXPECT_EQ(r, (std::vector<std::pair<StepId, StepId>>{{2, 0}, {3, 1}, {4, 2}}));
}

}  // namespace
}  // namespace aip::pocl::detail
