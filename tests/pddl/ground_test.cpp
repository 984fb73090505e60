// Grounding: only reachable atoms and actions are instantiated, static facts are folded away,
// types, equality and negative static preconditions prune bindings.
#include <gtest/gtest.h>

#include "support.hpp"

namespace aip::pddl {
namespace {

const char* kDomain = R"(
(define (domain tiny)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types room ball)
  (:predicates (at-robby ?r - room) (connected ?a ?b - room) (at ?b - ball ?r - room) (holding ?b - ball)
               (locked ?r - room))
  (:action move :parameters (?from ?to - room)
    :precondition (and (at-robby ?from) (connected ?from ?to) (not (= ?from ?to)) (not (locked ?to)))
    :effect (and (at-robby ?to) (not (at-robby ?from))))
  (:action pick :parameters (?b - ball ?r - room)
    :precondition (and (at ?b ?r) (at-robby ?r))
    :effect (and (holding ?b) (not (at ?b ?r)))))
)";

const char* kProblem = R"(
(define (problem tiny-1) (:domain tiny)
  (:objects r1 r2 r3 r4 - room b1 - ball)
  (:init (at-robby r1) (connected r1 r1) (connected r1 r2) (connected r2 r3) (connected r2 r4) (locked r4)
         (at b1 r3))
  (:goal (holding b1)))
)";

TEST(PddlGround, OnlyReachableAtomsAndActions) {
  auto l = testing::load_text(kDomain, kProblem);
  ASSERT_TRUE(l->task) << l->listing();
  auto g = statespace::ground(*l->task, std::chrono::steady_clock::time_point::max(), 1000);
  ASSERT_EQ(g.stopped, statespace::Limit::none);
  const statespace::GroundTask& t = g.task;
  // move r1→r2 and r2→r3 (r1→r1 is an equality, r2→r4 is locked), pick b1 in r3.
  std::vector<std::string> names;
  for (statespace::ActionId a = 0; a < t.actions.size(); ++a) names.push_back(t.name(*l->task, a));
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (std::vector<std::string>{"(move r1 r2)", "(move r2 r3)", "(pick b1 r3)"}));
  // at-robby r1..r3, at b1 r3, holding b1: connected and locked are static.
  EXPECT_EQ(t.atoms.size(), 5U);
  EXPECT_EQ(t.static_facts, 5U);
  EXPECT_EQ(t.init.size(), 2U);
  ASSERT_EQ(t.goal.size(), 1U);
  EXPECT_FALSE(t.goal_unreachable);
  for (const auto& a : t.actions) EXPECT_TRUE(a.pre_not.empty());  // the negations were static
}

TEST(PddlGround, UnreachableGoalIsFound) {
  std::string problem = kProblem;
  problem.replace(problem.find("(at b1 r3)"), 10, "(at b1 r4)");
  auto l = testing::load_text(kDomain, problem);
  ASSERT_TRUE(l->task) << l->listing();
  auto g = statespace::ground(*l->task, std::chrono::steady_clock::time_point::max(), 1000);
  EXPECT_TRUE(g.task.goal_unreachable);
  EXPECT_EQ(g.task.actions.size(), 2U);
}

TEST(PddlGround, ActionLimitStopsGrounding) {
  auto l = testing::load_text(kDomain, kProblem);
  ASSERT_TRUE(l->task);
  auto g = statespace::ground(*l->task, std::chrono::steady_clock::time_point::max(), 1);
  EXPECT_EQ(g.stopped, statespace::Limit::memory);
}

}  // namespace
}  // namespace aip::pddl
