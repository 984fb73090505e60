// Translation of plans for agents: the shipped procedures for the shipped agents, the functional
// checks on small made-up procedures, and the two methods against each other on generated
// hierarchies.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <random>

#include <fmt/format.h>

#include "translate/support.hpp"

namespace aip::translate {
namespace {

using testing::translate_shipped;
using testing::translate_text;
using testing::Translated;

TranslateOptions with(Method m) {
  TranslateOptions o;
  o.method = m;
  return o;
}

std::size_t widest_stage(const AgentPlan& r) {
  std::size_t w = 0;
  for (const auto& s : r.stages) w = std::max(w, s.size());
  return w;
}

std::size_t steps_in(const AgentPlan& r) {
  std::size_t n = 0;
  for (const auto& s : r.stages) n += s.size();
  return n;
}

TEST(Translate, TheHeavyPumpIsAcceptedForTheCrewAndRejectedForThePumaOnPayload) {
  auto crew = translate_shipped("examples/replace-pump", "replace-pump-27-by-task", "crew.aip", "crew-expert");
  EXPECT_TRUE(crew->result.accepted) << crew->reasons();
  auto puma = translate_shipped("examples/replace-pump", "replace-pump-27-by-task", "puma-560.aip", "puma-560");
  EXPECT_FALSE(puma->result.accepted);
  EXPECT_TRUE(puma->says("puma-560 cannot grasp(pump-27): O?.mass <= self.payload fails (pump-27.mass = 14 kg, "
                         "puma-560.payload = 2.5 kg)"))
      << puma->reasons();
  // The rejection points at both sides: the object and the agent's capacity.
  const auto& rs = puma->result.rejections;
  const auto it = std::find_if(rs.begin(), rs.end(), [](const Rejection& r) { return r.object_property == "mass"; });
  ASSERT_NE(it, rs.end());
  EXPECT_EQ(it->object->name, "pump-27");
  EXPECT_EQ(it->agent_property, "payload");
  EXPECT_EQ(it->kind, Rejection::Kind::physical);
}

// The greatest distance between the places of the objects that the steps of one stage act on,
// following where the stages before moved them (metres; 0 for stages of one step).
double widest_reach(const Translated& t) {
  const AgentPlan& r = t.result;
  const planner::Domain& d = *t.domain;
  const planner::Symbol location = t.domain->symbols.intern("location");
  planner::State state = t.world.initial;
  double widest = 0;
  for (std::size_t k = 0; k < r.stages.size(); ++k) {
    std::vector<const model::Value*> places;
    for (int s : r.stages[k]) {
      const planner::PlanStep& st = r.plan.steps[static_cast<std::size_t>(s)];
      if (st.args.empty()) continue;
      planner::Term o = st.args[0];
      if (o.is_var()) o = r.plan.values[o.id];
      const auto at = state.get(planner::Fluent{location, {o}});
      if (!at || d.constants.value(*at).kind != model::Value::Kind::object) continue;
      const model::Instance* place = d.constants.value(*at).object;
      places.push_back(&place->values.at("coordinates"));
    }
    for (const model::Value* a : places) {
      for (const model::Value* b : places) {
        double squared = 0;
        for (std::size_t i = 0; i < 3; ++i) squared += std::pow(a->position[i].si - b->position[i].si, 2);
        widest = std::max(widest, std::sqrt(squared));
      }
    }
    for (const StateWrite& w : r.writes[k]) state.set(w.fluent, w.value);
  }
  return widest;
}

TEST(Translate, TheOneArmedRobotIsResequencedAndTwoArmedOnesWorkTwoPlacesOnlyWithinReach) {
  for (const char* problem : {"replace-board-7", "replace-boards-2-and-7"}) {
    auto puma = translate_shipped("examples/replace-pcb", problem, "puma-560.aip", "puma-560");
    ASSERT_TRUE(puma->result.accepted) << problem << "\n" << puma->reasons();
    EXPECT_EQ(widest_stage(puma->result), 1U) << problem;  // one arm: one step at a time
    EXPECT_FALSE(puma->result.pruned.empty()) << problem;  // relations allowing overlap narrowed
    // Two arms: steps at once only at places within the agent's reach of each other (0.72 m for
    // the robot, 0.7 m for a crewmember; the spares bag is 0.78 m from the rack's front). The simulator
    // reaches everywhere and keeps the plan's simultaneous steps.
    for (const auto& [file, agent, reach] : std::vector<std::tuple<std::string, std::string, double>>{
             {"dual-arm-robot.aip", "dual-arm-robot", 0.72}, {"crew.aip", "crew-novice", 0.7}, {"simulator.aip", "simulator", 1000}}) {
      auto two = translate_shipped("examples/replace-pcb", problem, file, agent);
      ASSERT_TRUE(two->result.accepted) << agent << "\n" << two->reasons();
      EXPECT_LE(widest_reach(*two), reach) << problem << " " << agent;
      // The plan's own steps, and the mobile agents' moves to the spares bag that translation inserts.
      const std::size_t moves = two->result.plan.steps.size() - two->planned.plan.steps.size();
      EXPECT_EQ(steps_in(two->result), steps_in(puma->result) + moves);
      for (const auto& stage : two->result.stages) {
        if (stage.size() == 2) {  // on different arms
          EXPECT_NE(two->result.arm[static_cast<std::size_t>(stage[0])], two->result.arm[static_cast<std::size_t>(stage[1])]);
        }
      }
      if (agent == "simulator" && std::string(problem) == "replace-board-7") {
        EXPECT_EQ(widest_stage(two->result), 2U);
        EXPECT_GT(widest_reach(*two), 0.72);  // what the others may not do
        EXPECT_LT(two->result.stages.size(), puma->result.stages.size());
      }
    }
  }
}

TEST(Translate, TheTwoHandedUnitNeedsTwoHandsAndTheTwoBoltsMayBeWorkedAtOnce) {
  auto puma = translate_shipped("examples/swap-oru", "swap-mbsu-1-by-task", "puma-560.aip", "puma-560");
  EXPECT_FALSE(puma->result.accepted);
  EXPECT_TRUE(puma->says("O?.hands-needed <= self.hands fails (mbsu-1.hands-needed = 2, puma-560.hands = 1)")) << puma->reasons();
  auto crew = translate_shipped("examples/swap-oru", "swap-mbsu-1-by-task", "crew.aip", "crew-novice");
  ASSERT_TRUE(crew->result.accepted) << crew->reasons();
  // Grasping the unit takes both arms: nothing else is done in its stage.
  const planner::Plan& p = crew->result.plan;
  for (const auto& stage : crew->result.stages) {
    for (int s : stage) {
      const auto& st = p.steps[static_cast<std::size_t>(s)];
      if (st.primitive && st.primitive->name == "grasp") {
        EXPECT_EQ(stage.size(), 1U);
      }
    }
  }
}

// The filter cover's small screws alone: a problem that needs nothing but them.
const char* const screws = R"(import "examples/change-filter"
problem loosen-bfe-screws {
  goal { bfe-screw-1.fastened = no   bfe-screw-2.fastened = no }
}
)";

TEST(Translate, SmallFastenersAreRejectedForTheGripperAndAcceptedForTheThreeFingeredHand) {
  auto gripper = translate_text(std::string(screws) + "import \"agents/puma-560\"\n", "loosen-bfe-screws", "puma-560");
  EXPECT_FALSE(gripper->result.accepted);
  EXPECT_TRUE(gripper->says("O?.grip-width >= self.min-grip fails (bfe-screw-1.grip-width = 0.005 m, puma-560.min-grip = 0.01 m)"))
      << gripper->reasons();
  auto hand = translate_text(std::string(screws) + "import \"agents/dexterous-robot\"\n", "loosen-bfe-screws", "dexterous-robot");
  EXPECT_TRUE(hand->result.accepted) << hand->reasons();
}

TEST(Translate, TheGoalFormFilterChangeSetsTheCoverDownRatherThanCarryItOutOfReach) {
  // The planner's plan keeps the cover in hand from its removal to its refit; the spares and the
  // trash bag are metres from the cover, beyond a crewmember's reach. Translation sets the cover
  // down at its stowage (`stow-at`, role `stowage`) and takes it up again before it goes back on
  // (docs/translation.md, "Setting a held object down"). Without a stowage that is the rejection.
  auto crew = translate_shipped("examples/change-filter", "change-bfe-3", "crew.aip", "crew-novice");
  ASSERT_TRUE(crew->result.accepted) << crew->reasons();
  const AgentPlan& r = crew->result;
  auto call = [&](int s) { return planner::call_text(*crew->domain, r.plan, r.plan.steps[static_cast<std::size_t>(s)]); };
  auto stage_of = [&](const std::string& text) {
    for (std::size_t k = 0; k < r.stages.size(); ++k) {
      for (int s : r.stages[k]) {
        if (call(s) == text) return static_cast<int>(k);
      }
    }
    return -1;
  };
  const int set_down = stage_of("carry-to(bfe-cover, bfe-cover-park)");
  const int pull = stage_of("pull(bfe-cover, 0.1 m)");
  const int back = stage_of("carry-to(bfe-cover, bfe-cover-front)");
  const int push = stage_of("push(bfe-cover, 0.1 m)");
  ASSERT_GE(set_down, 0);
  ASSERT_GE(back, 0);
  EXPECT_LT(pull, set_down);
  EXPECT_LT(set_down, back);
  EXPECT_LT(back, push);
  // The inserted steps are steps of the agent's plan, named after the plan's own.
  int inserted = 0;
  for (std::size_t s = crew->planned.plan.steps.size(); s < r.plan.steps.size(); ++s) {
    ++inserted;
    EXPECT_NE(r.plan.steps[s].name.find('-'), std::string::npos);
    EXPECT_GE(r.span[s].first, 0) << r.plan.steps[s].name;
  }
  EXPECT_GE(inserted, 4);  // carry there, release, grasp, carry back (and the moves)

  // The same world with no stowage for the cover: nothing to set it down at.
  std::ifstream in(std::string(AIP_SOURCE_DIR) + "/examples/change-filter.aip");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string line = "  stow-at = bfe-cover-park\n";
  const std::size_t at = text.find(line);
  ASSERT_NE(at, std::string::npos);
  text.erase(at, line.size());
  auto none = translate_text(text + "\nimport \"agents/crew.aip\"\n", "change-bfe-3", "crew-novice");
  EXPECT_FALSE(none->result.accepted);
  EXPECT_TRUE(none->says("but crew-novice holds bfe-cover at bfe-cover-front")) << none->reasons();
  auto by_task = translate_shipped("examples/change-filter", "change-bfe-3-by-task", "crew.aip", "crew-novice");
  EXPECT_TRUE(by_task->result.accepted) << by_task->reasons();
}

// Small made-up procedures on light widgets, for the functional checks.
const char* const widgets = R"(import "stdlib/objects"
import "agents/puma-560"
import "agents/dual-arm-robot"
object bench : location { coordinates = (2.0 m, 0.3 m, 1.1 m) }
object w1 : physical-object { location = bench   mass = 0.2 kg   grip-width = 20 mm }
object w2 : physical-object { location = bench   mass = 0.2 kg   grip-width = 20 mm }
)";

TEST(Translate, SimulationCatchesAGraspWithNoHandFree) {
  const std::string text = std::string(widgets) + R"(
task take-both(A? : physical-object, B? : physical-object) {
  first  : grasp(A?)
  second : grasp(B?)
  first [<, m] second
}
problem hold-two { perform take-both(w1, w2) }
)";
  auto one = translate_text(text, "hold-two", "puma-560");
  EXPECT_FALSE(one->result.accepted);
  EXPECT_TRUE(one->says("puma-560 cannot grasp(w2) then: self.holding = nil fails (puma-560.holding = w1 since grasp-")) << one->reasons();
  ASSERT_FALSE(one->result.rejections.empty());
  EXPECT_EQ(one->result.rejections.front().kind, Rejection::Kind::functional);
  EXPECT_GE(one->result.rejections.front().other, 0);  // the step that still holds something
  auto two = translate_text(text, "hold-two", "dual-arm-robot");
  ASSERT_TRUE(two->result.accepted) << two->reasons();
  const auto& st = two->result.stages;
  ASSERT_EQ(st.size(), 2U);
  EXPECT_NE(two->result.arm[static_cast<std::size_t>(st[0][0])], two->result.arm[static_cast<std::size_t>(st[1][0])]);
}

TEST(Translate, SimulationCatchesAReleaseWithNothingHeld) {
  const std::string text = std::string(widgets) + R"(
task let-go(O? : physical-object) { drop : release(O?) }
problem drop-it {
  init { w1.held = yes }
  perform let-go(w1)
}
)";
  for (Method m : {Method::endpoint, Method::closure}) {
    auto t = translate_text(text, "drop-it", "puma-560", with(m));
    EXPECT_FALSE(t->result.accepted);
    EXPECT_TRUE(t->says("puma-560 cannot release(w1) then: self.holding = O? fails (puma-560.holding = nil)")) << t->reasons();
  }
}

TEST(Translate, SimultaneityTheAgentLacksRejectsItAtTheLevelThatAsksForIt) {
  const std::string text = std::string(widgets) + R"(
task turn-both(A? : physical-object, B? : physical-object) {
  one : rotate-cw(A?, 90 deg)
  two : rotate-cw(B?, 90 deg)
  one [=] two
}
problem together { perform turn-both(w1, w2) }
)";
  for (Method m : {Method::endpoint, Method::closure}) {
    auto one = translate_text(text, "together", "puma-560", with(m));
    EXPECT_FALSE(one->result.accepted);
    ASSERT_FALSE(one->result.rejections.empty());
    EXPECT_EQ(one->result.rejections.front().kind, Rejection::Kind::simultaneity);
    EXPECT_TRUE(one->says("puma-560 has 1 arm: the plan needs")) << one->reasons();
    auto two = translate_text(text, "together", "dual-arm-robot", with(m));
    ASSERT_TRUE(two->result.accepted) << two->reasons();
    ASSERT_EQ(two->result.stages.size(), 1U);
    EXPECT_EQ(two->result.stages[0].size(), 2U);
  }
}

TEST(Translate, SpanRelationsAreThoseOfIntervalsInStages) {
  using temporal::Base;
  using temporal::Relation;
  const Relation before = Relation(Base::before) | Base::meets;
  EXPECT_EQ(span_relation({0, 1}, {2, 3}), before);
  EXPECT_EQ(span_relation({2, 3}, {0, 1}), before.converse());
  EXPECT_EQ(span_relation({0, 2}, {1, 3}), Relation(Base::overlaps));
  EXPECT_EQ(span_relation({1, 1}, {0, 2}), Relation(Base::during));
  EXPECT_EQ(span_relation({0, 0}, {0, 0}), ~(before | before.converse()));  // one stage: any overlap
  EXPECT_EQ(span_relation({0, 1}, {0, 2}), Relation(Base::starts) | Base::overlaps | Base::during);
}

// Generated hierarchies: closure enumerates every ordering, endpoint finds one, and it is among
// closure's whenever closure finishes.
std::string generated(std::mt19937& rng) {
  const std::vector<std::string> relations{"<, m", "<, m", "", "", "=", "o", "d", "s, =", ">, mi"};
  auto pick = [&](std::size_t n) { return static_cast<std::size_t>(std::uniform_int_distribution<std::size_t>(0, n - 1)(rng)); };
  std::string text = std::string(widgets) + "object w3 : physical-object { location = bench   mass = 0.2 kg   grip-width = 20 mm }\n";
  text += "task hold(O? : physical-object) {\n  take : grasp(O?)\n  drop : release(O?)\n  take [<, m] drop\n}\n";
  const std::vector<std::string> objects{"w1", "w2", "w3"};
  std::string leaves;
  std::vector<std::string> labels;
  const std::size_t n = 2 + pick(3);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string label = fmt::format("s{}", i);
    labels.push_back(label);
    const std::string& o = objects[pick(objects.size())];
    switch (pick(3)) {
      case 0: leaves += fmt::format("  {} : hold({})\n", label, o); break;
      case 1: leaves += fmt::format("  {} : rotate-cw({}, 90 deg)\n", label, o); break;
      default: leaves += fmt::format("  {} : rotate-ccw({}, 90 deg)\n", label, o); break;
    }
  }
  text += "task root() {\n" + leaves;
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const std::string& r = relations[pick(relations.size())];
    if (!r.empty()) text += fmt::format("  {} [{}] {}\n", labels[i], r, labels[i + 1]);
  }
  return text + "}\nproblem generated { perform root() }\n";
}

TEST(Translate, EndpointsOrderingIsAmongClosuresOnGeneratedHierarchies) {
  std::mt19937 rng(7);
  int compared = 0, accepted = 0;
  for (int round = 0; round < 40; ++round) {
    const std::string text = generated(rng);
    auto l = planner::testing::load_text(text);
    planner::Domain d(l->model);
    const planner::World w = planner::make_world(d, *l->model.problem("generated"));
    const planner::PlanResult plan = planner::make_plan(d, w);
    if (plan.status != planner::PlanResult::Status::found) continue;  // inconsistent relations
    for (const char* agent : {"puma-560", "dual-arm-robot"}) {
      const model::Instance* a = l->model.instance(agent);
      const AgentPlan closure = translate(d, w, plan.plan, *a, with(Method::closure));
      if (closure.limit) continue;
      const AgentPlan endpoint = translate(d, w, plan.plan, *a, with(Method::endpoint));
      ++compared;
      EXPECT_EQ(endpoint.accepted, !closure.orderings.empty()) << agent << "\n" << text;
      if (!endpoint.accepted) continue;
      ++accepted;
      EXPECT_NE(std::find(closure.orderings.begin(), closure.orderings.end(), endpoint.stages), closure.orderings.end())
          << agent << "\n" << text;
      EXPECT_EQ(closure.orderings.front(), closure.stages);
      // Listed as a breadth-first enumeration finds them: by stage count, each once.
      EXPECT_TRUE(std::is_sorted(closure.orderings.begin(), closure.orderings.end(),
                                 [](const Ordering& x, const Ordering& y) { return x.size() < y.size(); }))
          << agent << "\n" << text;
      std::vector<Ordering> unique = closure.orderings;
      std::sort(unique.begin(), unique.end());
      EXPECT_EQ(std::unique(unique.begin(), unique.end()), unique.end()) << agent << "\n" << text;
      EXPECT_EQ(closure.stats.orderings, closure.orderings.size()) << agent << "\n" << text;
    }
  }
  EXPECT_GE(compared, 40);
  EXPECT_GE(accepted, 20);
}

// The writes the schedule was checked by, replayed from the initial state, satisfy every goal
// condition of the plan (as the plan binds it), and name only objects.
void expect_writes_reach_the_goal(const Translated& t, const std::string& what) {
  const AgentPlan& r = t.result;
  ASSERT_EQ(r.writes.size(), r.stages.size()) << what;
  planner::State state = t.world.initial;
  for (const auto& stage : r.writes) {
    for (const StateWrite& w : stage) {
      for (const planner::Term& a : w.fluent.args) EXPECT_FALSE(a.is_var()) << what;
      state.set(w.fluent, w.value);
    }
  }
  const planner::Plan& p = r.plan;
  auto bound = [&](planner::Term x) {
    if (x.is_var() && x.id < p.values.size()) x = p.values[x.id];
    return x;
  };
  for (const planner::Literal& l : p.steps[1].subgoals) {
    if (l.binding) continue;
    planner::Fluent f{l.fluent.attr, {}};
    for (const planner::Term& a : l.fluent.args) f.args.push_back(bound(a));
    const planner::Term want = bound(l.value);
    const std::optional<planner::ConstId> have = state.get(f);
    ASSERT_TRUE(have.has_value()) << what << ": " << planner::to_string(*t.domain, p, l);
    EXPECT_TRUE(planner::satisfies(t.domain->constants, *have, l.op, want.id)) << what << ": " << planner::to_string(*t.domain, p, l);
  }
}

TEST(Translate, EveryShippedAgentOnEveryShippedProblemGetsAVerdictWithAReason) {
  const std::vector<std::pair<std::string, std::string>> agents{{"puma-560.aip", "puma-560"}, {"dual-arm-robot.aip", "dual-arm-robot"},
      {"dexterous-robot.aip", "dexterous-robot"}, {"crew.aip", "crew-novice"}, {"crew.aip", "crew-expert"}, {"simulator.aip", "simulator"}};
  const std::vector<std::string> every{"puma-560", "dual-arm-robot", "dexterous-robot", "crew-novice", "crew-expert", "simulator"};
  // problem → the agents expected to be accepted
  const std::vector<std::tuple<std::string, std::string, std::vector<std::string>>> problems{
      {"examples/replace-pcb", "replace-board-7", every},
      {"examples/replace-pcb", "replace-board-7-by-task", every},
      {"examples/replace-pcb", "replace-board-7-rack-off", every},
      {"examples/replace-pcb", "replace-boards-2-and-7", every},
      {"examples/replace-pump", "replace-pump-27", {"crew-novice", "crew-expert", "simulator"}},
      {"examples/replace-pump", "replace-pump-27-by-task", {"crew-novice", "crew-expert", "simulator"}},
      {"examples/change-filter", "change-bfe-3", {"crew-novice", "crew-expert", "simulator"}},  // the cover set down
      {"examples/change-filter", "change-bfe-3-by-task", {"crew-novice", "crew-expert", "simulator"}},
      {"examples/swap-oru", "swap-mbsu-1", {"crew-novice", "crew-expert", "simulator"}},
      {"examples/swap-oru", "swap-mbsu-1-by-task", {"crew-novice", "crew-expert", "simulator"}}};
  for (const auto& [example, problem, expected] : problems) {
    for (const auto& [file, agent] : agents) {
      auto t = translate_shipped(example, problem, file, agent);
      const bool want = std::find(expected.begin(), expected.end(), agent) != expected.end();
      EXPECT_EQ(t->result.accepted, want) << problem << " " << agent << "\n" << t->reasons();
      if (t->result.accepted) expect_writes_reach_the_goal(*t, problem + " for " + agent);
      if (!want) {
        EXPECT_FALSE(t->result.rejections.empty());
        for (const Rejection& r : t->result.rejections) EXPECT_NE(r.message.find(agent), std::string::npos) << r.message;
      }
    }
  }
}

}  // namespace
}  // namespace aip::translate

namespace aip::translate {
namespace {

// bench/translate_hierarchy.py's `free` family at depth 1: `breadth` holds of objects of their
// own, unrelated, so that a one-armed agent may do them in any order (breadth! orderings).
std::string free_holds(int breadth) {
  std::string text =
      "import \"stdlib/objects\"\nimport \"agents/puma-560\"\n"
      "object bench : location { coordinates = (2.0 m, 0.3 m, 1.1 m) }\n";
  std::string params, args, body;
  for (int i = 0; i < breadth; ++i) {
    text += fmt::format("object w{} : physical-object {{ location = bench  mass = 0.2 kg  grip-width = 20 mm }}\n", i);
    params += fmt::format("{}O{}? : physical-object", i ? ", " : "", i);
    args += fmt::format("{}w{}", i ? ", " : "", i);
    body += fmt::format("  s{} : hold(O{}?)\n", i, i);
  }
  text += "task hold(O? : physical-object) { take : grasp(O?)  drop : release(O?)  take [<, m] drop }\n";
  return text + "task level-1(" + params + ") {\n" + body + "}\nproblem deep { perform level-1(" + args + ") }\n";
}

bool stopped_by(const AgentPlan& r, const std::string& what) {
  return r.limit && std::any_of(r.rejections.begin(), r.rejections.end(), [&](const Rejection& x) {
           return x.kind == Rejection::Kind::limit && x.message.find(what) != std::string::npos;
         });
}

TEST(TranslateBudget, AClosureThatCannotFinishInTimeStopsAtTheTimeLimitAndSaysSo) {
  TranslateOptions o = with(Method::closure);
  o.limits.max_nodes = std::uint64_t{1} << 40U;  // only the clock can stop it: 8! orderings
  o.limits.max_orderings = std::size_t{1} << 40U;
  o.limits.max_frontier = std::size_t{1} << 40U;
  o.limits.timeout = std::chrono::milliseconds{1};
  auto t = translate_text(free_holds(8), "deep", "puma-560", o);
  EXPECT_TRUE(stopped_by(t->result, "the time limit (1 ms) was reached")) << t->reasons();
  EXPECT_LT(t->result.stats.orderings, 40'320U);
  // Whatever it found by then is a complete ordering (the enumeration is depth-first).
  if (t->result.accepted) EXPECT_EQ(t->result.stages.size(), 16U);
  EXPECT_EQ(t->result.accepted, !t->result.orderings.empty());
}

// A depth-first enumeration reaches a complete ordering after as many stages as it has, so a
// node limit far below the breadth-first frontier's size still leaves a schedule, with the
// list marked incomplete; a breadth-first one would have found none.
TEST(TranslateBudget, AClosureStoppedByANodeLimitKeepsTheOrderingsItFound) {
  TranslateOptions o = with(Method::closure);
  o.limits.max_nodes = 100;
  auto t = translate_text(free_holds(8), "deep", "puma-560", o);
  EXPECT_TRUE(stopped_by(t->result, "the search tried 100 partial orderings")) << t->reasons();
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  EXPECT_EQ(t->result.stages.size(), 16U);
  EXPECT_GE(t->result.orderings.size(), 1U);
  EXPECT_LT(t->result.orderings.size(), 40'320U);
  EXPECT_EQ(t->result.orderings.front(), t->result.stages);
}

// The enumeration keeps one partial ordering per stage of the one it builds: a frontier limit
// below the plan's stage count stops it, one above it never binds.
TEST(TranslateBudget, TheFrontierLimitBoundsTheOrderingBeingBuilt) {
  TranslateOptions o = with(Method::closure);
  o.limits.max_frontier = 4;
  auto low = translate_text(free_holds(3), "deep", "puma-560", o);
  EXPECT_TRUE(stopped_by(low->result, "more than 4 partial orderings at once")) << low->reasons();
  o.limits.max_frontier = 7;
  auto high = translate_text(free_holds(3), "deep", "puma-560", o);
  EXPECT_FALSE(high->result.limit) << high->reasons();
  EXPECT_EQ(high->result.orderings.size(), 6U);
}

TEST(TranslateBudget, ARaisedCancelFlagStopsEitherMethodAsInterrupted) {
  const std::atomic<bool> raised{true};
  for (Method m : {Method::endpoint, Method::closure}) {
    TranslateOptions o = with(m);
    o.limits.cancel = &raised;
    auto t = translate_text(free_holds(3), "deep", "puma-560", o);
    EXPECT_FALSE(t->result.accepted) << to_string(m);
    EXPECT_TRUE(stopped_by(t->result, "interrupted")) << to_string(m) << ": " << t->reasons();
  }
}

TEST(TranslateBudget, ALimitNotReachedChangesNothing) {
  const std::atomic<bool> lowered{false};
  for (Method m : {Method::endpoint, Method::closure}) {
    TranslateOptions o = with(m);
    o.limits.cancel = &lowered;
    o.limits.timeout = std::chrono::milliseconds{600'000};
    auto bounded = translate_text(free_holds(3), "deep", "puma-560", o);
    auto free = translate_text(free_holds(3), "deep", "puma-560", with(m));
    EXPECT_TRUE(bounded->result.accepted) << to_string(m) << ": " << bounded->reasons();
    EXPECT_EQ(bounded->result.stages, free->result.stages) << to_string(m);
    EXPECT_EQ(bounded->result.orderings, free->result.orderings) << to_string(m);
  }
}

}  // namespace
}  // namespace aip::translate
