// Quantified conditions in the planner and the checker: a plan for every member of a range, a
// checker that reads the condition itself, and the stdlib's interlocks on the shipped problems.
#include <gtest/gtest.h>

#include "aip/planner/planner.hpp"
#include "aip/planner/relations.hpp"
#include "planner/load.hpp"

namespace aip::planner {
namespace {

constexpr const char* valves =
    "primitive open-up(O? : valve)\n"
    "primitive switch-on(O? : pump)\n"
    "characteristic loop\n"
    "characteristic valve { open : bool = no  on open-up() { main-effects { self.open = yes } } }\n"
    "characteristic pump {\n"
    "  running : bool = no  loop : loop = nil\n"
    "  on switch-on() {\n"
    "    preconditions { self.loop = L? }\n"
    "    subgoals { forall V? : valve where V?.parent = L? { V?.open = yes } }\n"
    "    main-effects { self.running = yes }\n"
    "  }\n"
    "}\n"
    "object loop-1 : loop { parts = {valve-a, valve-b, valve-c} }\n"
    "object loop-2 : loop { parts = {valve-d} }\n"
    "object valve-a : valve { parent = loop-1  open = yes }\n"
    "object valve-b : valve { parent = loop-1 }\n"
    "object valve-c : valve { parent = loop-1 }\n"
    "object valve-d : valve { parent = loop-2 }\n"
    "object pump-1 : pump { loop = loop-1 }\n"
    "problem open-loop-1 { goal { forall V? : valve where V?.parent = loop-1 { V?.open = yes } } }\n"
    "problem run-pump { goal { pump-1.running = yes } }\n";

struct Planned {
  std::unique_ptr<testing::Loaded> loaded;
  std::unique_ptr<Domain> domain;
  World world;
  PlanResult result;
};

Planned plan_of(std::unique_ptr<testing::Loaded> l, const std::string& problem) {
  Planned p;
  p.loaded = std::move(l);
  p.domain = std::make_unique<Domain>(p.loaded->model);
  const model::Problem* pr = p.loaded->model.problem(problem);
  EXPECT_NE(pr, nullptr) << problem;
  if (!pr) return p;
  p.world = make_world(*p.domain, *pr);
  p.result = make_plan(*p.domain, p.world);
  return p;
}

// The steps that are primitive `name` applied to `object`.
std::vector<int> steps_on(const Planned& p, const std::string& name, const std::string& object) {
  std::vector<int> out;
  const Plan& plan = p.result.plan;
  for (std::size_t i = 2; i < plan.steps.size(); ++i) {
    const PlanStep& s = plan.steps[i];
    if (!s.primitive || s.primitive->name != name || s.args.empty()) continue;
    if (to_string(*p.domain, plan, s.args[0]) == object) out.push_back(static_cast<int>(i));
  }
  return out;
}

bool ends_before_start(const Plan& p, int a, int b) {
  const temporal::Relation r = p.network.get(static_cast<temporal::NodeId>(a), static_cast<temporal::NodeId>(b));
  return !r.is_empty() && (r & ~relations::ends_before_start).is_empty();
}

TEST(Quantified, TheGoalIsPlannedForEveryMemberOfItsRangeOnly) {
  Planned p = plan_of(testing::load_text(valves), "open-loop-1");
  ASSERT_EQ(p.result.status, PlanResult::Status::found) << p.result.failure;
  EXPECT_TRUE(p.result.check.ok) << p.result.check.failure;
  EXPECT_EQ(steps_on(p, "open-up", "valve-a").size(), 0U);  // open already
  EXPECT_EQ(steps_on(p, "open-up", "valve-b").size(), 1U);
  EXPECT_EQ(steps_on(p, "open-up", "valve-c").size(), 1U);
  EXPECT_EQ(steps_on(p, "open-up", "valve-d").size(), 0U);  // another loop's
  EXPECT_EQ(p.result.plan.steps.size(), 4U);
}

TEST(Quantified, ASubgoalOverTheScopesVariableOrdersItsMembersFirst) {
  Planned p = plan_of(testing::load_text(valves), "run-pump");
  ASSERT_EQ(p.result.status, PlanResult::Status::found) << p.result.failure;
  EXPECT_TRUE(p.result.check.ok) << p.result.check.failure;
  const std::vector<int> on = steps_on(p, "switch-on", "pump-1");
  ASSERT_EQ(on.size(), 1U);
  for (const char* v : {"valve-b", "valve-c"}) {
    const std::vector<int> open = steps_on(p, "open-up", v);
    ASSERT_EQ(open.size(), 1U) << v;
    EXPECT_TRUE(ends_before_start(p.result.plan, open[0], on[0])) << v;
  }
  EXPECT_TRUE(steps_on(p, "open-up", "valve-d").empty());
}

TEST(Quantified, TheCheckerRejectsAStepWhoseQuantifiedConditionFails) {
  Planned p = plan_of(testing::load_text(valves), "run-pump");
  ASSERT_EQ(p.result.status, PlanResult::Status::found) << p.result.failure;
  std::vector<GroundCondition> goals;
  GroundPlan g = ground(*p.domain, p.result.plan, &goals);
  ASSERT_TRUE(check_plan(*p.domain, p.world.initial, g, goals).ok);
  // valve-c opened after the pump started: every plain condition and goal still holds.
  const int on = steps_on(p, "switch-on", "pump-1").at(0), open = steps_on(p, "open-up", "valve-c").at(0);
  g.network.set(static_cast<temporal::NodeId>(on), static_cast<temporal::NodeId>(open), temporal::Relation(temporal::Base::before));
  const CheckResult c = check_plan(*p.domain, p.world.initial, g, goals);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("for valve-c, V?.open = yes is false"), std::string::npos) << c.failure;
}

TEST(Quantified, TheCheckerRejectsAPlanWhoseQuantifiedGoalFails) {
  Planned p = plan_of(testing::load_text(valves), "open-loop-1");
  ASSERT_EQ(p.result.status, PlanResult::Status::found) << p.result.failure;
  std::vector<GroundCondition> goals;
  GroundPlan g = ground(*p.domain, p.result.plan, &goals);
  EXPECT_TRUE(goals.empty());  // the goal is the quantified condition alone
  ASSERT_EQ(g.goal_quantified.size(), 1U);
  g.steps[static_cast<std::size_t>(steps_on(p, "open-up", "valve-b").at(0))].effects.clear();
  const CheckResult c = check_plan(*p.domain, p.world.initial, g, goals);
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("for valve-b"), std::string::npos) << c.failure;
}

// The stdlib's interlocks on the shipped goal problems: power comes on only after every
// fastener of the unit now mounted is in and (pump) both of the loop's valves are open.
void expect_power_last(const std::string& file, const std::string& problem, const std::string& power_switch,
                       const std::vector<std::pair<std::string, std::string>>& before) {
  Planned p = plan_of(testing::load_file(file), problem);
  ASSERT_EQ(p.result.status, PlanResult::Status::found) << p.result.failure;
  EXPECT_TRUE(p.result.check.ok) << p.result.check.failure;
  const std::vector<int> on = steps_on(p, "rotate-cw", power_switch);
  ASSERT_EQ(on.size(), 1U);
  for (const auto& [primitive, object] : before) {
    const std::vector<int> steps = steps_on(p, primitive, object);
    ASSERT_FALSE(steps.empty()) << primitive << " " << object;
    for (int s : steps) EXPECT_TRUE(ends_before_start(p.result.plan, s, on[0])) << primitive << " " << object;
  }
}

TEST(Quantified, SwapMbsuPowersUpOnlyOnceTheSpareIsBolted) {
  expect_power_last("examples/swap-oru.aip", "swap-mbsu-1", "channel-1-switch",
                    {{"rotate-cw", "mbsu-2-bolt-a"}, {"rotate-cw", "mbsu-2-bolt-b"}});
}

TEST(Quantified, ReplacePumpStartsOnlyOnceBoltedAndBothValvesOpen) {
  expect_power_last("examples/replace-pump.aip", "replace-pump-27", "ltl-pump-switch",
                    {{"rotate-cw", "pump-28-bolt"}, {"rotate-ccw", "ltl-inlet-valve"}, {"rotate-ccw", "ltl-outlet-valve"}});
}

}  // namespace
}  // namespace aip::planner
