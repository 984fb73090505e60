// The validator against good plans and plans broken in each way it names.
#include <gtest/gtest.h>

#include "support.hpp"

namespace aip::pddl {
namespace {

const char* kDomain = R"(
(define (domain lamp)
  (:requirements :strips :typing :negative-preconditions)
  (:types lamp room)
  (:predicates (on ?l - lamp) (in ?l - lamp ?r - room) (broken ?l - lamp))
  (:action switch-on :parameters (?l - lamp) :precondition (and (not (on ?l)) (not (broken ?l))) :effect (on ?l))
  (:action switch-off :parameters (?l - lamp) :precondition (on ?l) :effect (not (on ?l)))
  (:action toggle :parameters (?l - lamp) :precondition () :effect (and (not (on ?l)) (on ?l))))
)";

const char* kProblem = R"(
(define (problem lamp-1) (:domain lamp)
  (:objects a b - lamp kitchen - room)
  (:init (in a kitchen) (broken b))
  (:goal (and (on a) (not (on b)))))
)";

struct Checked {
  bool valid = false;
  std::string listing;
};

Checked check(const std::string& plan_text) {
  auto l = testing::load_text(kDomain, kProblem);
  EXPECT_TRUE(l->task) << l->listing();
  auto f = l->sources.add("plan.txt", plan_text);
  auto steps = read_plan(l->sources, f, l->diags);
  Checked r;
  if (steps) r.valid = validate(*l->task, *steps, {f, 0, 1}, l->diags);
  r.listing = l->listing();
  return r;
}

TEST(PddlValidate, GoodPlans) {
  EXPECT_TRUE(check("(switch-on a)\n; cost = 1 (unit cost)\n").valid);
  EXPECT_TRUE(check("0: (SWITCH-ON a) [1]\n1: (switch-off a)\n2: (switch-on a)\n").valid);
  // Deletes come before adds: toggle leaves the lamp on.
  EXPECT_TRUE(check("(toggle a)\n").valid);
}

TEST(PddlValidate, NamesTheFirstFailingStepAndCondition) {
  Checked r = check("(switch-on a)\n(switch-on a)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.listing.find("plan.txt:2:1: error: step 2: (switch-on a) is not applicable: its precondition (not (on a)) does not hold"),
            std::string::npos)
      << r.listing;
  EXPECT_NE(r.listing.find("note: the precondition is written here"), std::string::npos) << r.listing;
}

TEST(PddlValidate, GoalNotReached) {
  Checked r = check("(switch-on a)\n(switch-off a)\n");
  EXPECT_FALSE(r.valid);
  EXPECT_NE(r.listing.find("the plan does not reach the goal: (on a) does not hold"), std::string::npos) << r.listing;
  Checked neg = check("(switch-on a)\n(toggle b)\n");
  EXPECT_NE(neg.listing.find("(not (on b)) does not hold"), std::string::npos) << neg.listing;
}

TEST(PddlValidate, BadSteps) {
  EXPECT_NE(check("(fly a)\n").listing.find("step 1: the domain has no action 'fly'"), std::string::npos);
  EXPECT_NE(check("(switch-on a b)\n").listing.find("'switch-on' takes 1 arguments, not 2"), std::string::npos);
  EXPECT_NE(check("(switch-on c)\n").listing.find("the problem has no object 'c'"), std::string::npos);
  EXPECT_NE(check("(switch-on kitchen)\n").listing.find("'kitchen' is not of the type of parameter ?l"),
            std::string::npos);
  EXPECT_NE(check("(switch-on ?x)\n").listing.find("expected an object name"), std::string::npos);
  EXPECT_NE(check("(switch-on a\n").listing.find("this '(' is not closed"), std::string::npos);
}

}  // namespace
}  // namespace aip::pddl
