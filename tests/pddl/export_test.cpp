// The export of .aip problems to PDDL: for every shipped problem with a goal, the exported task
// parses, the state-space search finds a plan, and that plan, mapped back to .aip steps, is
// accepted by the .aip checker.
#include <gtest/gtest.h>

#include "aip/pddl/export.hpp"
#include "aip/pddl/lift.hpp"
#include "aip/pipeline/compilation.hpp"
#include "support.hpp"

namespace aip::pddl {
namespace {

struct Shipped {
  const char* file;
  const char* problem;
};

class RoundTrip : public ::testing::TestWithParam<Shipped> {};

TEST_P(RoundTrip, ExportSolveMapBackCheck) {
  const Shipped s = GetParam();
  pipeline::Options o;
  o.sema.include_dirs = {AIP_SOURCE_DIR};
  pipeline::Compilation c(o);
  ASSERT_TRUE(c.load({std::string(AIP_SOURCE_DIR) + "/examples/" + s.file}));
  const model::Problem* problem = c.problem(s.problem);
  ASSERT_NE(problem, nullptr);
  planner::Domain& d = c.domain();
  planner::World world = planner::make_world(d, *problem);
  Exported e = export_problem(d, world, s.problem);

  auto l = testing::load_text(e.domain, e.problem);
  ASSERT_TRUE(l->task) << l->listing() << e.domain << e.problem;
  statespace::GroundTask g;
  statespace::SearchOptions so;
  so.limits.timeout = std::chrono::seconds(60);
  auto r = testing::solve(*l->task, g, so);
  ASSERT_EQ(r.outcome, statespace::Outcome::plan) << e.domain << e.problem;
  EXPECT_TRUE(testing::plan_is_valid(*l, g, r)) << l->listing();

  std::vector<PlanStep> steps;
  for (statespace::ActionId a : r.plan) {
    const statespace::GroundAction& ga = g.actions[a];
    PlanStep st;
    st.action = l->task->schemas[ga.schema].name;
    for (planner::ConstId arg : ga.args) st.args.push_back(l->task->name(arg));
    steps.push_back(st);
  }
  std::vector<planner::GroundCondition> goals;
  std::string error;
  auto plan = map_back(d, world, e, steps, goals, error);
  ASSERT_TRUE(plan) << error;
  EXPECT_FALSE(plan->steps.empty());
  ASSERT_FALSE(goals.empty());
  planner::CheckResult check = planner::check_plan(d, world.initial, *plan, goals);
  EXPECT_TRUE(check.ok) << check.failure;
  // Lifted into a partial order, the plan is still accepted, in every scenario the checker tries.
  planner::GroundPlan partial = *plan;
  Lifted lifted = lift(*plan);
  partial.network = lifted.network;
  const std::size_t n = plan->steps.size();
  EXPECT_LE(lifted.ordered, n * (n - 1) / 2);
  planner::CheckOptions thorough;
  thorough.scenarios = 16;
  planner::CheckResult pc = planner::check_plan(d, world.initial, partial, goals, thorough);
  EXPECT_TRUE(pc.ok) << pc.failure;
  if (std::string(s.problem) == "replace-boards-2-and-7") {
    EXPECT_LT(lifted.ordered, n * (n - 1) / 2);  // the two boards' grasps and carries need no order
  }
  // The checker is not a formality: the plan without its last step fails it.
  planner::GroundPlan shorter = *plan;
  shorter.steps.pop_back();
  shorter.network = temporal::Network(shorter.steps.size());
  for (std::size_t i = 0; i < shorter.steps.size(); ++i) {
    for (std::size_t j = i + 1; j < shorter.steps.size(); ++j) {
      shorter.network.set(static_cast<temporal::NodeId>(i), static_cast<temporal::NodeId>(j), temporal::Base::before);
    }
  }
  EXPECT_FALSE(planner::check_plan(d, world.initial, shorter, goals).ok);
}

INSTANTIATE_TEST_SUITE_P(ShippedGoalProblems, RoundTrip,
                         ::testing::Values(Shipped{"replace-pcb.aip", "replace-board-7"},
                                           Shipped{"replace-pcb.aip", "replace-board-7-rack-off"},
                                           Shipped{"replace-pcb.aip", "replace-boards-2-and-7"},
                                           Shipped{"replace-pump.aip", "replace-pump-27"},
                                           Shipped{"change-filter.aip", "change-bfe-3"},
                                           Shipped{"swap-oru.aip", "swap-mbsu-1"}),
                         [](const auto& info) {
                           std::string n = info.param.problem;
                           for (char& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

}  // namespace
}  // namespace aip::pddl
