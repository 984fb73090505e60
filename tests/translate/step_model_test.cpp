// Translation's internal parts on their own: the step model of a plan for one agent (the arms a
// step needs, the steps that move the agent, the per-arm state, the levels the endpoint method
// works up by) and the simulated world's undo, which the depth-first search backtracks with.
#include <gtest/gtest.h>

#include <algorithm>

#include "aip/translate/detail/simulation.hpp"
#include "aip/translate/detail/step_model.hpp"
#include "translate/support.hpp"

namespace aip::translate {
namespace {

using testing::translate_shipped;

detail::PlanModel model_of(const testing::Translated& t) {
  return detail::model_plan(*t.domain, t.world, t.result.plan, *t.result.agent, written_attributes(t.domain->model));
}

std::string primitive_of(const detail::PlanModel& m, int s) { return m.step(s).primitive->name; }

TEST(StepModel, TheTwoHandedUnitTakesBothArmsOfACrewmemberAndMovingIsDoneAlone) {
  auto t = translate_shipped("examples/swap-oru", "swap-mbsu-1-by-task", "crew.aip", "crew-novice");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  const detail::PlanModel m = model_of(*t);
  EXPECT_EQ(m.capacity, 2);
  // What a crewmember holds is each arm's own; where it is, the agent's.
  EXPECT_EQ(m.per_arm.count(t->domain->symbols.intern("holding")), 1U);
  EXPECT_EQ(m.per_arm.count(t->domain->symbols.intern("location")), 0U);
  ASSERT_FALSE(m.primitives.empty());
  int grasps = 0, moves = 0;
  for (int s : m.primitives) {
    const std::string p = primitive_of(m, s);
    // move-to and carry-to write the agent's location: nothing else can be done meanwhile.
    EXPECT_EQ(m.of(s).moves_agent, p == "move-to" || p == "carry-to") << m.name(s);
    moves += m.of(s).moves_agent ? 1 : 0;
    if (p == "grasp") {
      ++grasps;
      EXPECT_EQ(m.of(s).hands, 2) << m.name(s);  // an MBSU: hands-needed = 2
    }
    if (p == "rotate-ccw" || p == "rotate-cw") EXPECT_EQ(m.of(s).hands, 1) << m.name(s);
    ASSERT_TRUE(m.patient(s)) << m.name(s);
  }
  EXPECT_EQ(grasps, 2);
  EXPECT_GT(moves, 0);
}

TEST(StepModel, AOneArmedAgentHasNoPerArmStateAndNoStepTakesMoreThanItsArm) {
  auto t = translate_shipped("examples/swap-oru", "swap-mbsu-1-by-task", "puma-560.aip", "puma-560");
  const detail::PlanModel m = model_of(*t);
  EXPECT_EQ(m.capacity, 1);
  EXPECT_TRUE(m.per_arm.empty());
  for (int s : m.primitives) EXPECT_EQ(m.of(s).hands, 1) << m.name(s);
}

TEST(StepModel, LevelsRunFromTheDeepestParentUpToTheTop) {
  auto t = translate_shipped("examples/replace-pcb", "replace-board-7-by-task", "crew.aip", "crew-expert");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  const detail::PlanModel m = model_of(*t);
  ASSERT_FALSE(m.levels.empty());
  EXPECT_EQ(m.levels.back(), -1);  // the top steps last
  auto depth = [&](int parent) { return parent < 0 ? 0U : m.ancestors[static_cast<std::size_t>(parent)].size() + 1; };
  for (std::size_t i = 1; i < m.levels.size(); ++i) EXPECT_GE(depth(m.levels[i - 1]), depth(m.levels[i]));
  // Every step with subtasks is a level, and each subtask's nearest ancestor is its parent.
  for (int parent : m.levels) {
    EXPECT_FALSE(m.children_of(parent).empty());
    for (int child : m.children_of(parent)) {
      if (parent >= 0) {
        ASSERT_FALSE(m.ancestors[static_cast<std::size_t>(child)].empty());
        EXPECT_EQ(m.ancestors[static_cast<std::size_t>(child)].front(), parent);
        EXPECT_TRUE(m.related(child, parent));
      } else {
        EXPECT_TRUE(m.ancestors[static_cast<std::size_t>(child)].empty());
      }
    }
  }
}

TEST(Overlay, UndoToAMarkRestoresTheValuesAndWritersBeforeIt) {
  planner::State base;
  const planner::Fluent f{1, {planner::Term::constant(7)}}, g{2, {planner::Term::constant(7)}};
  base.set(f, 10);
  detail::Overlay world(base);
  detail::Journal journal;
  world.set(f, {11, 3}, &journal);
  const std::size_t mark = journal.size();
  world.set(f, {12, 4}, &journal);
  world.set(g, {13, 4}, &journal);
  EXPECT_EQ(world.get(f), 12U);
  EXPECT_EQ(world.writer(g), 4);
  world.undo(journal, mark);
  EXPECT_EQ(journal.size(), mark);
  EXPECT_EQ(world.get(f), 11U);
  EXPECT_EQ(world.writer(f), 3);
  EXPECT_FALSE(world.get(g));
  EXPECT_EQ(world.writer(g), -1);
  world.undo(journal, 0);
  EXPECT_EQ(world.get(f), 10U);  // the initial state's
  EXPECT_EQ(world.writer(f), -1);
}

}  // namespace
}  // namespace aip::translate
