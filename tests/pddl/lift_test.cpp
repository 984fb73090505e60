// Deordering a total order: the producer of each condition, the protection of its link and
// the order of writes to one fluent are kept; nothing else.
#include <gtest/gtest.h>

#include "aip/pddl/lift.hpp"

namespace aip::pddl {
namespace {

planner::Fluent fluent(planner::Symbol attr, planner::ConstId obj) { return {attr, {planner::Term::constant(obj)}}; }

planner::GroundStep step(std::vector<planner::Fluent> reads, std::vector<planner::Fluent> writes) {
  planner::GroundStep s;
  for (const auto& f : reads) {
    planner::GroundCondition c;
    c.fluent = f;
    c.value = 1;
    s.conditions.push_back(c);
  }
  for (const auto& f : writes) s.effects.emplace_back(f, 1);
  s.maintained = true;
  return s;
}

bool before(const Lifted& l, std::size_t i, std::size_t j) {
  return l.network.get(static_cast<temporal::NodeId>(i), static_cast<temporal::NodeId>(j)) == temporal::Relation(temporal::Base::before);
}

TEST(PddlLift, KeepsOnlyWhatLinksNeed) {
  const planner::Fluent f = fluent(0, 0), g = fluent(1, 0), h = fluent(2, 0);
  planner::GroundPlan p;
  p.steps = {step({}, {f}),    // 0 gives f to 1
             step({}, {g}),    // 1 independent of 0
             step({f}, {h}),   // 2 needs f from 0
             step({}, {f})};   // 3 writes f again: after 2 has read it
  Lifted l = lift(p);
  EXPECT_TRUE(before(l, 0, 2));
  EXPECT_TRUE(before(l, 2, 3));
  EXPECT_TRUE(before(l, 0, 3));  // writers of one fluent keep their order
  EXPECT_EQ(l.network.get(0, 1), temporal::Relation::universal());
  EXPECT_EQ(l.network.get(1, 2), temporal::Relation::universal());
  EXPECT_EQ(l.network.get(1, 3), temporal::Relation::universal());
  EXPECT_EQ(l.ordered, 3U);
}

TEST(PddlLift, AnIndependentPlanIsUnordered) {
  planner::GroundPlan p;
  for (planner::ConstId o = 0; o < 4; ++o) p.steps.push_back(step({}, {fluent(0, o)}));
  EXPECT_EQ(lift(p).ordered, 0U);
}

}  // namespace
}  // namespace aip::pddl
