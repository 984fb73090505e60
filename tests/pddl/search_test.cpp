// The state-space search: plans for small tasks (checked by the validator), proofs of
// unsolvability, limits, and a property test against breadth-first search on random tasks.
#include <gtest/gtest.h>

#include <random>

#include <fmt/format.h>

#include "random_tasks.hpp"
#include "support.hpp"

namespace aip::pddl {
namespace {

using statespace::HeuristicKind;
using statespace::Outcome;

using testing::hall_problem;
const char* const kDomain = testing::kHallDomain;

TEST(PddlSearch, FindsValidPlansWithEitherHeuristic) {
  for (HeuristicKind h : {HeuristicKind::ff, HeuristicKind::add}) {
    auto l = testing::load_text(kDomain, hall_problem("(door r1 r2) (door r2 r3) (door r3 r4) (door r4 r3) (door r3 r2) (door r2 r1)",
                                 "(and (lit r4) (lit r1) (at r2))"));
    ASSERT_TRUE(l->task) << l->listing();
    statespace::GroundTask g;
    statespace::SearchOptions o;
    o.heuristic = h;
    auto r = testing::solve(*l->task, g, o);
    ASSERT_EQ(r.outcome, Outcome::plan);
    EXPECT_TRUE(testing::plan_is_valid(*l, g, r)) << l->listing();
  }
}

TEST(PddlSearch, ProvesUnsolvable) {
  // r4 is reachable with deletes ignored only through a one-way door from which r1 is lost.
  auto relaxed = testing::load_text(kDomain, hall_problem("(door r1 r2)", "(lit r3)"));
  ASSERT_TRUE(relaxed->task);
  statespace::GroundTask g;
  EXPECT_EQ(testing::solve(*relaxed->task, g).outcome, Outcome::unsolvable);
  EXPECT_TRUE(g.goal_unreachable);
  // Reachable relaxed, not really: being in r1 and r3 at once.
  auto real = testing::load_text(kDomain, hall_problem("(door r1 r2) (door r2 r3) (door r3 r2) (door r2 r1)",
                                                       "(and (at r1) (at r3))"));
  ASSERT_TRUE(real->task);
  auto r = testing::solve(*real->task, g);
  EXPECT_EQ(r.outcome, Outcome::unsolvable);
  EXPECT_FALSE(g.goal_unreachable);
  EXPECT_EQ(r.stats.states, 3U * 8U);  // each room with each set of lit rooms: all of them searched
}

TEST(PddlSearch, NodeLimitIsReported) {
  auto l = testing::load_text(kDomain, hall_problem("(door r1 r2) (door r2 r3) (door r3 r4)", "(lit r4)"));
  ASSERT_TRUE(l->task);
  statespace::GroundTask g;
  statespace::SearchOptions o;
  o.limits.max_nodes = 1;
  auto r = testing::solve(*l->task, g, o);
  EXPECT_EQ(r.outcome, Outcome::limit);
  EXPECT_EQ(r.limit, statespace::Limit::nodes);
}

TEST(PddlSearch, TimeLimitStopsPromptly) {
  // 16 switches, and a goal that wants switch 0 on and off at once: reachable with deletes
  // ignored, so every one of the 65,536 states would be searched without the limit.
  std::string objects;
  std::string init;
  for (int i = 0; i < 16; ++i) {
    objects += fmt::format(" s{}", i);
    init += fmt::format(" (off s{})", i);
  }
  auto l = testing::load_text(
      "(define (domain switches) (:predicates (on ?s) (off ?s))"
      " (:action up :parameters (?s) :precondition (off ?s) :effect (and (on ?s) (not (off ?s))))"
      " (:action down :parameters (?s) :precondition (on ?s) :effect (and (off ?s) (not (on ?s)))))",
      "(define (problem p) (:domain switches) (:objects" + objects + ") (:init" + init +
          ") (:goal (and (on s0) (off s0))))");
  ASSERT_TRUE(l->task) << l->listing();
  statespace::GroundTask g;
  statespace::SearchOptions o;
  o.limits.timeout = std::chrono::milliseconds(20);
  const auto start = std::chrono::steady_clock::now();
  auto r = testing::solve(*l->task, g, o);
  const auto elapsed = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(r.outcome, Outcome::limit);
  EXPECT_EQ(r.limit, statespace::Limit::time);
  EXPECT_LT(elapsed, std::chrono::milliseconds(500));
}

TEST(PddlSearch, SmallSuiteTasksGiveValidPlans) {
  const auto dir = testing::suite_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/pddl is absent: the benchmark suite is not beside the repository";
  for (const char* t : {"gripper/p01", "blocks/p04", "logistics/p01", "depots/p01", "satellite/p01", "miconic/p11",
                        "zenotravel/p03", "pipesworld/p01"}) {
    const std::filesystem::path task(t);
    auto l = testing::load_files(dir / task.parent_path() / "domain.pddl", dir / (std::string(t) + ".pddl"));
    ASSERT_TRUE(l->task) << t << "\n" << l->listing();
    statespace::GroundTask g;
    auto r = testing::solve(*l->task, g);
    ASSERT_EQ(r.outcome, Outcome::plan) << t;
    EXPECT_TRUE(testing::plan_is_valid(*l, g, r)) << t << "\n" << l->listing();
  }
}

// --- random tasks against breadth-first search (random_tasks.hpp) ------------------------------

using testing::pddl_of;
using testing::random_task;
using testing::RandomTask;
using testing::solvable_by_bfs;

TEST(PddlSearchProperty, AgreesWithBreadthFirstSearchOnRandomTasks) {
  std::mt19937 rng(20261217);
  int solvable = 0;
  for (int round = 0; round < 400; ++round) {
    RandomTask t = random_task(rng);
    auto [domain, problem] = pddl_of(t);
    auto l = testing::load_text(domain, problem);
    ASSERT_TRUE(l->task) << domain << "\n" << problem << "\n" << l->listing();
    for (HeuristicKind h : {HeuristicKind::ff, HeuristicKind::add}) {
      statespace::GroundTask g;
      statespace::SearchOptions o;
      o.heuristic = h;
      auto r = testing::solve(*l->task, g, o);
      const bool expected = solvable_by_bfs(t);
      ASSERT_NE(r.outcome, Outcome::limit);
      ASSERT_EQ(r.outcome == Outcome::plan, expected) << domain << "\n" << problem;
      if (r.outcome == Outcome::plan) {
        EXPECT_TRUE(testing::plan_is_valid(*l, g, r)) << domain << "\n" << problem << "\n" << l->listing();
        solvable += h == HeuristicKind::ff ? 1 : 0;
      }
    }
  }
  // Both answers occur often enough for the comparison to mean something.
  EXPECT_GT(solvable, 40);
  EXPECT_LT(solvable, 360);
}

}  // namespace
}  // namespace aip::pddl
