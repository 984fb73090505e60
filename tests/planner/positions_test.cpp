// Positions the plan keeps: each step expanded from a subtask points at it, and a failure
// points at the condition that could not be achieved.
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

// The text a range covers.
std::string text_at(const Loaded& l, const diag::SourceRange& r) {
  if (!r.valid()) return "(no range)";
  return l.sources.file(r.file).text().substr(r.begin, r.end - r.begin);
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

TEST(PlanFailure, AnUnachievableGoalPointsAtTheGoalConditionsOwnLine) {
  auto l = load_text(R"(primitive act(O? : thing)
characteristic thing {
  done : bool = no
  sealed : bool = no
  on act() { main-effects { self.done = yes } }
}
object a : thing
problem seal-a {
  goal {
    a.done = yes
    a.sealed = yes
  }
}
)");
  const PlanResult r = plan(*l, "seal-a");
  EXPECT_EQ(r.status, PlanResult::Status::no_plan);
  EXPECT_EQ(r.failure, "no step can achieve a.sealed = yes for goal");
  ASSERT_TRUE(r.failure_where.valid());
  EXPECT_EQ(l->sources.position(r.failure_where).line, 11U);
  EXPECT_EQ(text_at(*l, r.failure_where), "a.sealed = yes");
  EXPECT_EQ(r.failure_step, -1);
}

TEST(PlanFailure, AStepsSubgoalNothingGivesPointsAtItAndAtTheStep) {
  auto l = load_text(R"(primitive fix(O? : gadget)
characteristic gadget {
  fixed : bool = no
  spare : bool = no
  on fix() {
    subgoals { self.spare = yes }
    main-effects { self.fixed = yes }
  }
}
object g : gadget
problem mend { goal { g.fixed = yes } }
)");
  const PlanResult r = plan(*l, "mend");
  EXPECT_EQ(r.status, PlanResult::Status::no_plan);
  EXPECT_NE(r.failure.find("g.spare = yes for fix-1"), std::string::npos) << r.failure;
  ASSERT_TRUE(r.failure_where.valid());
  EXPECT_EQ(l->sources.position(r.failure_where).line, 6U);
  EXPECT_EQ(text_at(*l, r.failure_where), "self.spare = yes");
  ASSERT_GE(r.failure_step, 2);
  ASSERT_LT(static_cast<std::size_t>(r.failure_step), r.plan.steps.size());
  EXPECT_EQ(r.plan.steps[static_cast<std::size_t>(r.failure_step)].name, "fix-1");
}

TEST(PlanFailure, AConditionOfAPerformedTasksStepPointsIntoTheModel) {
  auto l = load_file("tests/cli/aipc/model_sample.aip");
  const PlanResult r = plan(*l, "swap-board-7");
  EXPECT_EQ(r.status, PlanResult::Status::no_plan);
  EXPECT_NE(r.failure.find("power-status = off for push-1"), std::string::npos) << r.failure;
  ASSERT_TRUE(r.failure_where.valid()) << r.failure;
  EXPECT_EQ(text_at(*l, r.failure_where), "P-Obj?.power-status = off");
  ASSERT_GE(r.failure_step, 2);
  EXPECT_EQ(r.plan.steps[static_cast<std::size_t>(r.failure_step)].name, "push-1");
}

TEST(PlanFailure, AnArgumentReadNothingGivesPointsAtTheArgument) {
  // a's destination is unknown and no action writes one: the read of `O?.dest` in the call
  // is the condition that fails, written at the argument.
  auto l = load_text(R"(primitive go(O? : thing, P? : spot)
characteristic spot { }
characteristic thing {
  dest : spot
  moved : bool = no
  on go(P?) { main-effects { self.moved = yes } }
}
task move(O? : thing) {
  g : go(O?,
         O?.dest)
}
object s1 : spot
object a : thing
problem m { perform move(a) }
)");
  const PlanResult r = plan(*l, "m");
  EXPECT_EQ(r.status, PlanResult::Status::no_plan);
  ASSERT_TRUE(r.failure_where.valid()) << r.failure;
  EXPECT_EQ(l->sources.position(r.failure_where).line, 10U) << r.failure;
  EXPECT_EQ(text_at(*l, r.failure_where), "O?.dest");
  ASSERT_GE(r.failure_step, 2);
  EXPECT_EQ(r.plan.steps[static_cast<std::size_t>(r.failure_step)].name, "go-1");
}

}  // namespace
}  // namespace aip::planner
