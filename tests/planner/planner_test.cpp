// The planner on small worlds written for each behaviour, and on the shipped Space Station
// problems: every plan it reports is checked again here by the independent checker.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>

#include "aip/planner/planner.hpp"
#include "aip/planner/relations.hpp"
#include "aip/temporal/composition.hpp"
#include "planner/load.hpp"

namespace aip::planner {
namespace {

using temporal::Base;
using temporal::Relation;

using testing::load_file;
using testing::load_text;
using testing::Loaded;

struct Planned {
  std::unique_ptr<Domain> domain;
  World world;
  PlanResult result;
};

Planned plan_problem(const Loaded& l, const std::string& problem) {
  Planned p;
  p.domain = std::make_unique<Domain>(l.model);
  const model::Problem* pr = l.model.problem(problem);
  EXPECT_NE(pr, nullptr) << problem;
  if (!pr) return p;
  p.world = make_world(*p.domain, *pr);
  p.result = make_plan(*p.domain, p.world);
  return p;
}

// The checker, run again on the reported plan with more samples than the planner uses.
void expect_checked(const Planned& p) {
  ASSERT_EQ(p.result.status, PlanResult::Status::found) << p.result.failure << p.result.limit;
  EXPECT_TRUE(p.result.check.ok);
  std::vector<GroundCondition> goals;
  GroundPlan g = ground(*p.domain, p.result.plan, &goals);
  CheckOptions many;
  many.scenarios = 12;
  many.seed = 99;
  CheckResult c = check_plan(*p.domain, p.world.initial, g, goals, many);
  EXPECT_TRUE(c.ok) << c.failure;
}

std::vector<int> steps_called(const Plan& p, const std::string& name) {
  std::vector<int> out;
  for (std::size_t i = 2; i < p.steps.size(); ++i) {
    const PlanStep& s = p.steps[i];
    if ((s.primitive && s.primitive->name == name) || (s.task && s.task->name == name)) out.push_back(static_cast<int>(i));
  }
  return out;
}

Relation rel(const Plan& p, int a, int b) {
  return p.network.get(static_cast<temporal::NodeId>(a), static_cast<temporal::NodeId>(b));
}

bool within(Relation have, Relation allowed) { return (have & ~allowed).is_empty(); }

const Relation before_or_meets = Relation(Base::before) | Base::meets;

const Relation ends_no_earlier = temporal::relations_where([](int, int x2, int, int y2) { return x2 >= y2; });

const char* const things = R"(
primitive act(O? : thing)
primitive use(O? : thing)
primitive set-p(O? : thing)
primitive set-q(O? : thing)
primitive paint(O? : thing)
characteristic thing {
  done : bool = no
  used : bool = no
  p : bool = no
  q : bool = no
  clean : bool = yes
  painted : bool = no
  on act() { main-effects { self.done = yes } }
  on use() { subgoals { self.done = yes }  main-effects { self.used = yes } }
  on set-p() { main-effects { self.p = yes } }
  on set-q() { main-effects { self.q = yes }  side-effects { self.p = no } }
  on paint() { main-effects { self.painted = yes }  side-effects { Other?.clean = no } }
}
object a : thing
object b : thing
object c : thing
)";

TEST(Planner, IndependentGoalsStayUnordered) {
  auto l = load_text(std::string(things) + "problem two { goal { a.used = yes  b.used = yes } }\n");
  Planned p = plan_problem(*l, "two");
  expect_checked(p);
  const Plan& plan = p.result.plan;
  std::vector<int> uses = steps_called(plan, "use"), acts = steps_called(plan, "act");
  ASSERT_EQ(uses.size(), 2U);
  ASSERT_EQ(acts.size(), 2U);
  // Each use after its own act; the two pairs are not ordered against each other.
  Relation r = rel(plan, uses[0], uses[1]);
  EXPECT_TRUE(r.contains(Base::before) && r.contains(Base::after) && r.contains(Base::equal)) << temporal::to_string(r);
}

TEST(Planner, AClobbererIsOrderedBeforeTheStepWhoseEffectItWouldUndo) {
  // set-q undoes p as a side effect: it must end before set-p ends.
  auto l = load_text(std::string(things) + "problem pq { goal { a.p = yes  a.q = yes } }\n");
  Planned p = plan_problem(*l, "pq");
  expect_checked(p);
  const Plan& plan = p.result.plan;
  std::vector<int> sp = steps_called(plan, "set-p"), sq = steps_called(plan, "set-q");
  ASSERT_EQ(sp.size(), 1U);
  ASSERT_EQ(sq.size(), 1U);
  const Relation ends_first = Relation(Base::before) | Base::meets | Base::overlaps | Base::starts | Base::during;
  EXPECT_TRUE(within(rel(plan, sq[0], sp[0]), ends_first)) << temporal::to_string(rel(plan, sq[0], sp[0]));
  EXPECT_TRUE(std::any_of(plan.resolutions.begin(), plan.resolutions.end(),
                          [](const Resolution& r) { return r.kind == Resolution::Kind::demotion; }));
}

TEST(Planner, APossibleClobbererIsSeparatedFromTheProtectedObject) {
  // paint makes some Other? unclean; a.clean must stay: Other? is kept apart from a.
  auto l = load_text(std::string(things) + "problem paint-b { goal { a.clean = yes  b.painted = yes } }\n");
  Planned p = plan_problem(*l, "paint-b");
  expect_checked(p);
  const Plan& plan = p.result.plan;
  EXPECT_TRUE(std::any_of(plan.resolutions.begin(), plan.resolutions.end(),
                          [](const Resolution& r) { return r.kind == Resolution::Kind::separation; }));
  std::vector<int> paints = steps_called(plan, "paint");
  ASSERT_EQ(paints.size(), 1U);
  const PlanStep& s = plan.steps[static_cast<std::size_t>(paints[0])];
  ASSERT_EQ(s.effects.size(), 2U);
  for (const Effect& e : s.effects) {
    if (p.domain->symbols.name(e.fluent.attr) == "clean") {
      EXPECT_NE(to_string(*p.domain, plan, e.fluent.args[0]), "a");
    }
  }
}

TEST(Planner, AGoalNothingCanGiveFailsAndSaysWhich) {
  auto l = load_text(std::string(things) + "problem never { goal { a.used = yes  b.done = no  c.painted = no  a.clean = no } }\n");
  Planned p = plan_problem(*l, "never");
  EXPECT_EQ(p.result.status, PlanResult::Status::no_plan);
  EXPECT_NE(p.result.failure.find("a.clean = no for goal"), std::string::npos) << p.result.failure;
}

TEST(Planner, APromotedClobbererAndTwoWritesOfOneFluentNeverEndingTogether) {
  // vent leaves the valve open, seal closes it: seal may end after vent, never with it.
  auto l = load_file("tests/cli/aipc/explain_conflicting_writes.aip");
  Planned p = plan_problem(*l, "vent-and-seal");
  expect_checked(p);
  const Plan& plan = p.result.plan;
  std::vector<int> vent = steps_called(plan, "vent"), seal = steps_called(plan, "seal");
  ASSERT_EQ(vent.size(), 1U);
  ASSERT_EQ(seal.size(), 1U);
  const Relation r = rel(plan, vent[0], seal[0]);
  EXPECT_TRUE((r & relations::ends_together).is_empty()) << temporal::to_string(r);
  EXPECT_FALSE((r & relations::ends_before_end).is_empty()) << temporal::to_string(r);
  ASSERT_EQ(plan.interferences.size(), 1U);
  EXPECT_EQ(plan.interferences[0].kind, Interference::Kind::ordered);
  EXPECT_EQ(plan.interferences[0].first, vent[0]);
  // seal would close the valve vent needs open: promoted, it ends no earlier than vent ends,
  // and may still start before vent does.
  ASSERT_EQ(plan.resolutions.size(), 1U);
  EXPECT_EQ(plan.resolutions[0].kind, Resolution::Kind::promotion);
  EXPECT_EQ(plan.resolutions[0].threat, seal[0]);
  EXPECT_TRUE(rel(plan, seal[0], vent[0]).contains(Base::contains)) << temporal::to_string(rel(plan, seal[0], vent[0]));
}

TEST(Planner, AConditionNoActionCanGiveFailsAtOnceWhateverElseWasChosen) {
  // fix needs a spare nothing makes (only a box's spare is ever written): a dead end taken up as
  // soon as fix is inserted, rather than after every way of using a, b and c was tried.
  auto l = load_text(R"(
primitive act(O? : thing)
primitive use(O? : thing)
primitive fix(O? : gadget)
primitive stock(O? : box)
characteristic thing {
  done : bool = no
  used : bool = no
  on act() { main-effects { self.done = yes } }
  on use() { subgoals { self.done = yes }  main-effects { self.used = yes  self.done = no } }
}
characteristic gadget {
  fixed : bool = no
  spare : bool = no
  on fix() { subgoals { self.spare = yes }  main-effects { self.fixed = yes } }
}
characteristic box {
  spare : bool = no
  on stock() { main-effects { self.spare = yes } }
}
object a : thing
object b : thing
object c : thing
object g : gadget
object crate : box
problem stuck { goal { a.used = yes  b.used = yes  c.used = yes  a.done = yes  b.done = yes  g.fixed = yes } }
)");
  Planned p = plan_problem(*l, "stuck");
  EXPECT_EQ(p.result.status, PlanResult::Status::no_plan);
  EXPECT_NE(p.result.failure.find("g.spare = yes for fix-1"), std::string::npos) << p.result.failure;
  EXPECT_LT(p.result.stats.nodes, 20U);
}

TEST(Planner, TwoStepsThatUndoEachOtherDoNotCallForWhiteKnightsWithoutEnd) {
  // p1 gives c = no but b = yes, p2 gives b = no but c = yes: no plan has both.
  auto l = load_text(R"(
primitive p1(O? : thing)
primitive p2(O? : thing)
characteristic thing {
  b : bool = yes
  c : bool = yes
  on p1() { main-effects { self.c = no }  side-effects { self.b = yes } }
  on p2() { main-effects { self.c = yes  self.b = no } }
}
object o1 : thing
problem both { goal { o1.c = no  o1.b = no } }
)");
  Planned p = plan_problem(*l, "both");
  EXPECT_EQ(p.result.status, PlanResult::Status::no_plan);
  EXPECT_LT(p.result.stats.nodes, 100U);
}

TEST(Planner, TheNodeLimitStopsTheSearchWithUnknown) {
  auto l = load_file("examples/replace-pcb.aip");
  Domain d(l->model);
  World w = make_world(d, *l->model.problem("replace-board-7"));
  PlannerLimits limits;
  limits.max_nodes = 5;
  PlanResult r = make_plan(d, w, limits);
  EXPECT_EQ(r.status, PlanResult::Status::limit);
  EXPECT_NE(r.limit.find("search-node limit (5)"), std::string::npos) << r.limit;
}

// A task three levels deep: its expansion has 1 + 2 + 4 + 8 = 15 nodes.
constexpr const char* deep_task = R"(
primitive pick(O? : part)
primitive place(O? : part)
characteristic part {
  held : bool = no
  on pick() { subgoals { self.held = no }  main-effects { self.held = yes } }
  on place() { subgoals { self.held = yes }  main-effects { self.held = no } }
}
task level-0(O? : part) { a : pick(O?)  b : place(O?)  a [<, m] b }
task level-1(O? : part) { a : level-0(O?)  b : level-0(O?)  a [<, m] b }
task level-2(O? : part) { a : level-1(O?)  b : level-1(O?)  a [<, m] b }
object part-1 : part
problem deep { perform level-2(part-1) }
problem hold { goal { part-1.held = yes } }
)";

TEST(Planner, ATaskLargerThanTheStepLimitIsALimitThatNamesIt) {
  auto l = load_text(deep_task);
  Domain d(l->model);
  World w = make_world(d, *l->model.problem("deep"));
  PlannerLimits limits;
  limits.max_steps = 10;
  PlanResult r = make_plan(d, w, limits);
  EXPECT_EQ(r.status, PlanResult::Status::limit);
  EXPECT_NE(r.limit.find("exceeds the step limit (10 steps)"), std::string::npos) << r.limit;
  // 17 steps: the 15 of the task, the initial state and the goal.
  limits.max_steps = 17;
  EXPECT_EQ(make_plan(d, w, limits).status, PlanResult::Status::found);
}

TEST(Planner, ARaisedCancelFlagStopsThePlannerAsALimit) {
  // Raised before the start: the perform task's expansion, the first propagation or the first
  // node stops, and the answer is "interrupted", never "no plan".
  auto l = load_text(deep_task);
  Domain d(l->model);
  for (const char* problem : {"deep", "hold"}) {
    World w = make_world(d, *l->model.problem(problem));
    std::atomic<bool> cancel{true};
    PlannerLimits limits;
    limits.cancel = &cancel;
    PlanResult r = make_plan(d, w, limits);
    EXPECT_EQ(r.status, PlanResult::Status::limit) << problem;
    EXPECT_EQ(r.limit, "interrupted") << problem;
    cancel = false;
    EXPECT_EQ(make_plan(d, w, limits).status, PlanResult::Status::found) << problem;
  }
}

TEST(Planner, ReplacingABoardInAPoweredRackPowersItOffFirstAndOnAfter) {
  auto l = load_file("examples/replace-pcb.aip");
  for (const char* problem : {"replace-board-7", "replace-board-7-by-task", "replace-boards-2-and-7"}) {
    SCOPED_TRACE(problem);
    Planned p = plan_problem(*l, problem);
    expect_checked(p);
    const Plan& plan = p.result.plan;
    std::vector<int> off = steps_called(plan, "rotate-ccw"), on = steps_called(plan, "rotate-cw");
    std::vector<int> pulls = steps_called(plan, "pull"), pushes = steps_called(plan, "push");
    ASSERT_FALSE(off.empty());
    ASSERT_FALSE(on.empty());
    ASSERT_FALSE(pulls.empty());
    // Some power-off ends before each pull and push starts; some power-on ends no earlier than
    // each push ends (a primitive's conditions hold while it runs).
    for (int x : pulls) {
      EXPECT_TRUE(std::any_of(off.begin(), off.end(), [&](int o) { return within(rel(plan, o, x), before_or_meets); }));
    }
    for (int x : pushes) {
      EXPECT_TRUE(std::any_of(on.begin(), on.end(), [&](int o) { return within(rel(plan, o, x), ends_no_earlier); }));
    }
  }
}

TEST(Planner, ThePerformedTaskIsTheRootOfTheHierarchy) {
  auto l = load_file("examples/replace-pcb.aip");
  Planned p = plan_problem(*l, "replace-board-7-by-task");
  expect_checked(p);
  const Plan& plan = p.result.plan;
  ASSERT_GT(plan.steps.size(), 2U);
  EXPECT_EQ(plan.steps[2].task, l->model.task("replace-board"));
  EXPECT_EQ(call_text(*p.domain, plan, plan.steps[2]), "replace-board(board-7)");
  // Its leaves are primitives, each under a chain of parents back to it.
  for (std::size_t i = 3; i < plan.steps.size(); ++i) {
    int s = static_cast<int>(i);
    while (plan.steps[static_cast<std::size_t>(s)].parent >= 0) s = plan.steps[static_cast<std::size_t>(s)].parent;
    if (s != 2) {
      EXPECT_GE(plan.steps[static_cast<std::size_t>(s)].reason, 0)
          << plan.steps[i].name << " is neither under the task nor inserted for a reason";
    }
  }
  // A new board may be fetched while the old one is removed (the paper's replace pump).
  std::vector<int> fetch = steps_called(plan, "fetch-new"), remove = steps_called(plan, "remove");
  ASSERT_EQ(fetch.size(), 1U);
  ASSERT_EQ(remove.size(), 1U);
  EXPECT_FALSE(within(rel(plan, fetch[0], remove[0]), before_or_meets));
  EXPECT_FALSE(within(rel(plan, remove[0], fetch[0]), before_or_meets));
  // Releasing the old board threatens holding the new one only while the new one could be the
  // old one: the threat waits for the binding, which makes it moot, so neither release is put
  // after the other and the old board may be let go before the new one is taken (as a
  // one-handed agent must).
  EXPECT_TRUE(plan.resolutions.empty());
  std::vector<int> releases = steps_called(plan, "release"), grasps = steps_called(plan, "grasp");
  ASSERT_EQ(releases.size(), 2U);
  ASSERT_EQ(grasps.size(), 2U);
  const int old_release = call_text(*p.domain, plan, plan.steps[static_cast<std::size_t>(releases[0])]) == "release(board-7)"
                              ? releases[0] : releases[1];
  const int new_grasp = call_text(*p.domain, plan, plan.steps[static_cast<std::size_t>(grasps[0])]) == "grasp(board-7)"
                            ? grasps[1] : grasps[0];
  EXPECT_FALSE((rel(plan, old_release, new_grasp) & before_or_meets).is_empty());
}

TEST(Planner, TheShippedProblemsPlanAndCheck) {
  for (const auto& [file, problem] : std::vector<std::pair<std::string, std::string>>{
           {"examples/replace-pump.aip", "replace-pump-27"},
           {"examples/replace-pump.aip", "replace-pump-27-by-task"},
           {"examples/swap-oru.aip", "swap-mbsu-1"},
           {"examples/swap-oru.aip", "swap-mbsu-1-by-task"},
           {"examples/change-filter.aip", "change-bfe-3"},
           {"examples/change-filter.aip", "change-bfe-3-by-task"},
           {"examples/replace-pcb.aip", "replace-board-7-rack-off"}}) {
    SCOPED_TRACE(file + " " + problem);
    auto l = load_file(file);
    expect_checked(plan_problem(*l, problem));
  }
}

}  // namespace
}  // namespace aip::planner
