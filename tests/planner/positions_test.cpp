// Positions the plan keeps: each step expanded from a subtask points at it.
#include <gtest/gtest.h>

#include <algorithm>

#include "aip/planner/planner.hpp"
#include "planner/load.hpp"

namespace aip::planner {
namespace {

using testing::load_file;
using testing::load_text;
using testing::Loaded;

PlanResult plan(const Loaded& l, const std::string& problem) {
  Domain d(l.model);
  const model::Problem* pr = l.model.problem(problem);
  EXPECT_NE(pr, nullptr) << problem;
  if (!pr) return {};
  World w = make_world(d, *pr);
  return make_plan(d, w);
}

// A box is taken only with its lid open, which only opening it gives: take alone cannot be
// inserted for the goal, the task that opens the lid first can.
const char* const fetch = R"(
primitive open-lid(O? : box)
primitive take(O? : box)
characteristic box {
  lid : bool = no
  got : bool = no
  on open-lid() { main-effects { self.lid = yes } }
  on take() { preconditions { self.lid = yes }  main-effects { self.got = yes } }
}
task fetch(B? : box) { o : open-lid(B?)   t : take(B?)   o [<] t }
object b : box
problem get { goal { b.got = yes } }
problem get-by-task { perform fetch(b) }
)";

// Every step with a parent instantiates one of the parent task's subtasks; the others none.
int expect_subtasks(const Plan& plan) {
  int with = 0;
  for (const PlanStep& s : plan.steps) {
    SCOPED_TRACE(s.name);
    if (s.parent < 0) {
      EXPECT_EQ(s.subtask, nullptr);  // init, goal, inserted for a condition, performed
      continue;
    }
    ++with;
    if (!s.subtask) {
      ADD_FAILURE() << "no subtask";
      continue;
    }
    EXPECT_EQ(s.subtask->label, s.label);
    EXPECT_EQ(s.subtask->task, s.task);
    EXPECT_EQ(s.subtask->primitive, s.primitive);
    EXPECT_TRUE(s.subtask->where.valid());
    const model::Task* parent = plan.steps[static_cast<std::size_t>(s.parent)].task;
    if (!parent) {
      ADD_FAILURE() << "the parent is no task";
      continue;
    }
    EXPECT_TRUE(std::any_of(parent->subtasks.begin(), parent->subtasks.end(),
                            [&](const model::Subtask& x) { return &x == s.subtask; }));
  }
  return with;
}

TEST(PlanStepSubtask, TheStepsOfATaskInsertedForAGoalPointAtItsSubtasks) {
  auto l = load_text(fetch);
  for (const char* problem : {"get", "get-by-task"}) {
    SCOPED_TRACE(problem);
    const PlanResult r = plan(*l, problem);
    ASSERT_EQ(r.status, PlanResult::Status::found) << r.failure;
    EXPECT_EQ(expect_subtasks(r.plan), 2);
    const model::Task& task = l->model.tasks.front();
    for (const PlanStep& s : r.plan.steps) {
      if (s.primitive && s.primitive->name == "open-lid") EXPECT_EQ(s.subtask, &task.subtasks[0]);
      if (s.primitive && s.primitive->name == "take") EXPECT_EQ(s.subtask, &task.subtasks[1]);
    }
  }
}

TEST(PlanStepSubtask, EveryStepUnderATaskOfAShippedProcedurePointsAtItsSubtask) {
  auto l = load_file("examples/replace-pcb.aip");
  const PlanResult r = plan(*l, "replace-board-7-by-task");
  ASSERT_EQ(r.status, PlanResult::Status::found) << r.failure;
  EXPECT_GT(expect_subtasks(r.plan), 5);
}

}  // namespace
}  // namespace aip::planner
