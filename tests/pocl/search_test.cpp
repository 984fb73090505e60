// The partial-order search: plans for small tasks (checked by the validator), their partial
// order, proofs of unsolvability where the space of partial plans is finite, limits, and a
// property test against breadth-first search over states on random tasks.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "aip/pocl/search.hpp"
#include "../pddl/random_tasks.hpp"
#include "../pddl/support.hpp"

namespace aip::pocl {
namespace {

namespace pt = pddl::testing;

const char* const kHall = pt::kHallDomain;

std::string hall(const std::string& doors, const std::string& goal) { return pt::hall_problem(doors, goal); }

const std::string kBothWays = "(door r1 r2) (door r2 r3) (door r3 r4) (door r4 r3) (door r3 r2) (door r2 r1)";

TEST(PoclSearch, FindsValidPlansWithEitherFlawOrderAndWeight) {
  for (FlawOrder f : {FlawOrder::most_cost, FlawOrder::least_cost}) {
    for (std::int64_t w : {1, 5}) {
      auto l = pt::load_text(kHall, hall(kBothWays, "(and (lit r4) (lit r1) (at r2))"));
      ASSERT_TRUE(l->task) << l->listing();
      const statespace::GroundTask g = pt::ground(*l->task);
      Options o;
      o.flaws = f;
      o.weight = w;
      Result r = search(g, o);
      ASSERT_EQ(r.outcome, Outcome::plan);
      EXPECT_TRUE(pt::plan_is_valid(*l, g, r.plan)) << l->listing();
      if (w == 1) EXPECT_EQ(r.plan.size(), 7U);  // light r1, three moves, light r4, two moves back
    }
  }
}

TEST(PoclSearch, ThePartialOrderLeavesIndependentStepsUnordered) {
  // Two switches, each with its own lamp: the two halves of the plan need no order between them.
  auto l = pt::load_text(
      "(define (domain lamps) (:predicates (on ?s) (lit ?s))"
      " (:action flip :parameters (?s) :effect (on ?s))"
      " (:action shine :parameters (?s) :precondition (on ?s) :effect (lit ?s)))",
      "(define (problem p) (:domain lamps) (:objects a b) (:init) (:goal (and (lit a) (lit b))))");
  ASSERT_TRUE(l->task) << l->listing();
  const statespace::GroundTask g = pt::ground(*l->task);
  Result r = search(g, Options{});
  ASSERT_EQ(r.outcome, Outcome::plan);
  ASSERT_EQ(r.plan.size(), 4U);
  EXPECT_TRUE(pt::plan_is_valid(*l, g, r.plan));
  // Each flip before its own shine, nothing else: two pairs of the six.
  ASSERT_EQ(r.order.size(), 2U);
  for (auto [a, b] : r.order) {
    EXPECT_LT(a, b);
    EXPECT_EQ(g.actions[r.plan[a]].args, g.actions[r.plan[b]].args);
  }
}

TEST(PoclSearch, HandlesNegativePreconditionsAndGoals) {
  auto l = pt::load_text(
      "(define (domain d) (:requirements :strips :negative-preconditions)"
      " (:predicates (open) (locked) (inside))"
      " (:action unlock :precondition (locked) :effect (not (locked)))"
      " (:action open :precondition (not (locked)) :effect (open))"
      " (:action enter :precondition (open) :effect (and (inside) (not (open)))))",
      "(define (problem p) (:domain d) (:init (locked)) (:goal (and (inside) (not (open)) (not (locked)))))");
  ASSERT_TRUE(l->task) << l->listing();
  const statespace::GroundTask g = pt::ground(*l->task);
  Result r = search(g, Options{});
  ASSERT_EQ(r.outcome, Outcome::plan);
  EXPECT_EQ(r.plan.size(), 3U);
  EXPECT_TRUE(pt::plan_is_valid(*l, g, r.plan)) << l->listing();
}

TEST(PoclSearch, ProvesUnsolvableWhenThePlanSpaceIsFinite) {
  // One ticket, two rides that each use it up: no action makes a ticket, so every partial plan
  // ends in a threat that no ordering resolves.
  auto l = pt::load_text(
      "(define (domain fair) (:predicates (ticket) (rode ?r))"
      " (:action ride :parameters (?r) :precondition (ticket) :effect (and (rode ?r) (not (ticket)))))",
      "(define (problem p) (:domain fair) (:objects wheel coaster) (:init (ticket))"
      " (:goal (and (rode wheel) (rode coaster))))");
  ASSERT_TRUE(l->task) << l->listing();
  const statespace::GroundTask g = pt::ground(*l->task);
  Result r = search(g, Options{});
  EXPECT_EQ(r.outcome, Outcome::unsolvable);
  EXPECT_GT(r.stats.dead + r.stats.expanded, 2U);
  // The goal beyond reach even with deletes ignored: proven at once.
  auto far = pt::load_text(kHall, hall("(door r1 r2)", "(lit r3)"));
  ASSERT_TRUE(far->task);
  const statespace::GroundTask g2 = pt::ground(*far->task);
  EXPECT_EQ(search(g2, Options{}).outcome, Outcome::unsolvable);
}

TEST(PoclSearch, LimitsAreReported) {
  auto l = pt::load_text(kHall, hall(kBothWays, "(and (at r1) (at r3))"));  // never both at once
  ASSERT_TRUE(l->task);
  const statespace::GroundTask g = pt::ground(*l->task);
  Options o;
  o.limits.max_nodes = 500;
  Result r = search(g, o);
  EXPECT_EQ(r.outcome, Outcome::limit);
  EXPECT_EQ(r.limit, Limit::nodes);
  o.limits.max_nodes = 10'000'000;
  o.limits.max_states = 200;
  r = search(g, o);
  EXPECT_EQ(r.limit, Limit::memory);
  o.limits.max_states = 20'000'000;
  o.limits.timeout = std::chrono::milliseconds(20);
  const auto start = std::chrono::steady_clock::now();
  r = search(g, o);
  EXPECT_EQ(r.limit, Limit::time);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(500));
}

TEST(PoclSearch, SmallSuiteTasksGiveValidPlans) {
  const auto dir = pt::suite_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/pddl is absent: the benchmark suite is not beside the repository";
  for (const char* t : {"gripper/p01", "logistics/p01", "miconic/p11", "rovers/p01"}) {
    const std::filesystem::path task(t);
    auto l = pt::load_files(dir / task.parent_path() / "domain.pddl", dir / (std::string(t) + ".pddl"));
    ASSERT_TRUE(l->task) << t << "\n" << l->listing();
    const statespace::GroundTask g = pt::ground(*l->task);
    Options o;
    o.limits.timeout = std::chrono::seconds(20);
    Result r = search(g, o);
    ASSERT_EQ(r.outcome, Outcome::plan) << t;
    EXPECT_TRUE(pt::plan_is_valid(*l, g, r.plan)) << t << "\n" << l->listing();
  }
}

// A plan exactly when breadth-first search over states finds one; "unsolvable" never for a
// solvable task. Where the space of partial plans is infinite (a step can always be added), an
// unsolvable task ends at the node limit, which is counted, not hidden.
TEST(PoclSearchProperty, AgreesWithBreadthFirstSearchOnRandomTasks) {
  std::mt19937 rng(20261218);
  int solvable = 0;
  int proven = 0;
  int undecided = 0;
  for (int round = 0; round < 400; ++round) {
    pt::RandomTask t = pt::random_task(rng);
    auto [domain, problem] = pt::pddl_of(t);
    auto l = pt::load_text(domain, problem);
    ASSERT_TRUE(l->task) << domain << "\n" << problem << "\n" << l->listing();
    const statespace::GroundTask g = pt::ground(*l->task);
    Options o;
    o.limits.max_nodes = 2000;
    Result r = search(g, o);
    const bool expected = pt::solvable_by_bfs(t);
    if (expected) {
      ASSERT_EQ(r.outcome, Outcome::plan) << domain << "\n" << problem;
      EXPECT_TRUE(pt::plan_is_valid(*l, g, r.plan)) << domain << "\n" << problem << "\n" << l->listing();
      ++solvable;
    } else {
      ASSERT_NE(r.outcome, Outcome::plan) << domain << "\n" << problem;
      (r.outcome == Outcome::unsolvable ? proven : undecided) += 1;
    }
  }
  EXPECT_GT(solvable, 40);
  EXPECT_LT(solvable, 360);
  EXPECT_GT(proven, 0);
  RecordProperty("unsolvable_proven", proven);
  RecordProperty("unsolvable_at_node_limit", undecided);
  std::cout << fmt::format("random tasks: {} solvable, {} unsolvable proven, {} unsolvable at the node limit\n",
                           solvable, proven, undecided);
}

}  // namespace
}  // namespace aip::pocl
