// The search's observer: what it is told matches what the search did, and the text trace
// writes it where the caller says.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "aip/planner/planner.hpp"
#include "planner/load.hpp"

namespace aip::planner {
namespace {

using testing::load_file;
using testing::load_text;

struct Recorder : PlanObserver {
  std::vector<Refinement> refinements;
  std::vector<DeadEnd> dead_ends;
  std::uint64_t undone = 0;
  std::size_t backtracks = 0;
  void refinement(const Refinement& r) override { refinements.push_back(r); }
  void dead_end(const DeadEnd& d) override { dead_ends.push_back(d); }
  void backtrack(std::size_t from, std::size_t to) override {
    EXPECT_GT(from, to);
    undone += from - to;
    ++backtracks;
  }
};

PlanResult plan_with(const model::Model& m, const std::string& problem, PlanObserver* observer, PlannerLimits limits = {}) {
  Domain d(m);
  const model::Problem* pr = m.problem(problem);
  EXPECT_NE(pr, nullptr) << problem;
  if (!pr) return {};
  World w = make_world(d, *pr);
  return make_plan(d, w, PlannerOptions{limits, observer});
}

TEST(PlanObserver, IsToldOfEveryRefinementAndTheDeadEndOfAShippedProblem) {
  auto l = load_file("examples/replace-pcb.aip");
  Recorder rec;
  const PlanResult r = plan_with(l->model, "replace-board-7", &rec);
  ASSERT_EQ(r.status, PlanResult::Status::found) << r.failure;
  EXPECT_EQ(rec.refinements.size(), r.stats.nodes);
  EXPECT_EQ(rec.undone, r.stats.backtracks);
  for (const Refinement& x : rec.refinements) {
    EXPECT_GE(x.depth, 1U);
    EXPECT_GE(x.choice, 1U);
    EXPECT_LE(x.choice, x.choices);
    EXPECT_FALSE(x.flaw.empty());
    EXPECT_FALSE(x.how.empty());
  }
  // A promotion that the network cannot take fails at once and is undone.
  EXPECT_TRUE(std::any_of(rec.refinements.begin(), rec.refinements.end(),
                          [](const Refinement& x) { return !x.applied && x.how == "promote"; }));
  // The first refinement works on a goal condition, at the top of the stack.
  EXPECT_EQ(rec.refinements.front().depth, 1U);
  EXPECT_NE(rec.refinements.front().flaw.find(" for goal"), std::string::npos) << rec.refinements.front().flaw;
  // The search meets one dead end on its way (a condition that nothing in the plan as it then
  // stood could give) and recovers from it.
  ASSERT_EQ(rec.dead_ends.size(), 1U);
  const DeadEnd& d = rec.dead_ends[0];
  EXPECT_EQ(d.kind, FlawKind::open_condition);
  EXPECT_FALSE(d.flaw.empty());
  EXPECT_TRUE(d.where.valid());
  EXPECT_GE(d.step, 2);
}

TEST(PlanObserver, SeesTheSameSearchAsNoObserverDoes) {
  auto l = load_file("examples/replace-pump.aip");
  Recorder rec;
  const PlanResult watched = plan_with(l->model, "replace-pump-27", &rec);
  const PlanResult alone = plan_with(l->model, "replace-pump-27", nullptr);
  ASSERT_EQ(watched.status, PlanResult::Status::found) << watched.failure;
  EXPECT_EQ(watched.stats.nodes, alone.stats.nodes);
  EXPECT_EQ(watched.stats.backtracks, alone.stats.backtracks);
  EXPECT_EQ(watched.plan.steps.size(), alone.plan.steps.size());
  EXPECT_EQ(rec.refinements.size(), watched.stats.nodes);
  EXPECT_EQ(rec.undone, watched.stats.backtracks);
  EXPECT_GT(rec.backtracks, 0U);
  EXPECT_FALSE(rec.dead_ends.empty());
}

TEST(PlanObserver, ADeadEndOnAGoalIsToldAtTheDepthItsRepairWouldHaveHad) {
  // Nothing gives a.clean = no: the dead end is reported at the depth its repair would have
  // been, with the goal condition's range and no step.
  auto l = load_text(R"(
primitive act(O? : thing)
characteristic thing {
  done : bool = no
  clean : bool = yes
  on act() { main-effects { self.done = yes } }
}
object a : thing
problem never { goal { a.done = yes  a.clean = no } }
)");
  Recorder rec;
  const PlanResult r = plan_with(l->model, "never", &rec);
  EXPECT_EQ(r.status, PlanResult::Status::no_plan);
  ASSERT_FALSE(rec.dead_ends.empty());
  EXPECT_EQ(rec.dead_ends[0].flaw, "a.clean = no for goal");
  EXPECT_EQ(rec.dead_ends[0].depth, 1U);
  EXPECT_EQ(rec.dead_ends[0].step, -1);
  EXPECT_EQ(rec.dead_ends[0].where, r.failure_where);
  EXPECT_EQ(rec.refinements.size(), r.stats.nodes);
}

TEST(PlanTrace, WritesEachRefinementIndentedByDepthToTheGivenStream) {
  auto l = load_file("examples/replace-pcb.aip");
  std::ostringstream text;
  PlanTrace trace(text);
  const PlanResult r = plan_with(l->model, "replace-board-7", &trace);
  ASSERT_EQ(r.status, PlanResult::Status::found) << r.failure;
  const std::string s = text.str();
  EXPECT_EQ(s.rfind(" [1/", 0), 0U) << s.substr(0, 200);
  EXPECT_NE(s.find(" for goal: "), std::string::npos);
  EXPECT_NE(s.find("dead end: nothing achieves "), std::string::npos);
  const auto lines = static_cast<std::uint64_t>(std::count(s.begin(), s.end(), '\n'));
  EXPECT_GE(lines, r.stats.nodes + 1);  // every refinement and the dead end
}

TEST(PlanObserver, TheLimitStopsTheSearchAfterAsManyRefinementsAsItAllows) {
  auto l = load_file("examples/replace-pcb.aip");
  Recorder rec;
  PlannerLimits limits;
  limits.max_nodes = 7;
  const PlanResult r = plan_with(l->model, "replace-board-7", &rec, limits);
  EXPECT_EQ(r.status, PlanResult::Status::limit);
  EXPECT_EQ(r.stats.nodes, 7U);
  EXPECT_EQ(rec.refinements.size(), 7U);
}

}  // namespace
}  // namespace aip::planner
