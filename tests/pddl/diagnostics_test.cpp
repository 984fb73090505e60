// PDDL diagnostics: each syntax error and each feature outside the fragment is one error, at
// its position in the text.
#include <gtest/gtest.h>

#include "support.hpp"

namespace aip::pddl {
namespace {

const char* kProblem = "(define (problem x1) (:domain x) (:objects o) (:init (p o)) (:goal (p o)))";

struct Case {
  const char* name;
  std::string domain;
  std::string message;  // a part of the one error's message
  std::uint32_t line;
  std::uint32_t column;
};

std::string domain_with(const std::string& action_body, const std::string& extra = "") {
  return "(define (domain x) (:predicates (p ?a) (q ?a))" + extra + "\n(:action a :parameters (?v)\n" + action_body +
         "))";
}

std::vector<Case> cases() {
  const std::string frag = "is outside the PDDL fragment aip reads";
  return {
      {"unclosed", "(define (domain x)\n  (:predicates (p ?a)\n", "this '(' is not closed", 2, 3},
      {"extra_close", "(define (domain x)))", "unexpected ')'", 1, 20},
      {"not_define", "(domain x)", "expected '(define …)', found '(domain …)'", 1, 1},
      {"bad_section", "(define (domain x) (:fluff))", "expected a domain section", 1, 21},
      {"bad_typed_list", "(define (domain x) (:predicates (p ?a -)))", "expected a type after '-'", 1, 40},
      {"bad_keyword", domain_with(":pre (p ?v)"), "expected ':parameters', ':precondition' or ':effect', found ':pre'", 3, 1},
      {"when", domain_with(":effect (when (p ?v) (q ?v))"), "'when' " + frag + " (STRIPS with typing, negative preconditions and equality): conditional effects", 3, 10},
      {"forall_effect", domain_with(":effect (forall (?w) (q ?w))"), "'forall' " + frag, 3, 10},
      {"exists", domain_with(":precondition (exists (?w) (q ?w))"), "'exists' " + frag, 3, 16},
      {"or", domain_with(":precondition (or (p ?v) (q ?v))"), "disjunctive conditions", 3, 16},
      {"not_and", domain_with(":precondition (not (and (p ?v) (q ?v)))"), "negations of compound conditions", 3, 21},
      {"increase", domain_with(":effect (increase (total-cost) 1)"), "'increase' " + frag, 3, 10},
      {"compare", domain_with(":precondition (< (fuel ?v) 3)"), "numeric fluents", 3, 16},
      {"functions", "(define (domain x) (:functions (fuel ?a)))", "':functions' " + frag, 1, 21},
      {"durative", "(define (domain x) (:durative-action a))", "durative actions", 1, 21},
      {"derived", "(define (domain x) (:derived (p ?a) (q ?a)))", "derived predicates", 1, 21},
      {"function_term", domain_with(":precondition (p (f ?v))"), "function terms", 3, 19},
      {"timed", domain_with(":precondition (at start (p ?v))"), "timed conditions", 3, 16},
  };
}

TEST(PddlDiagnostics, OneErrorAtItsPosition) {
  for (const Case& c : cases()) {
    auto l = testing::load_text(c.domain, kProblem);
    EXPECT_FALSE(l->task) << c.name;
    ASSERT_EQ(l->diags.error_count(), 1U) << c.name << "\n" << l->listing();
    const diag::Diagnostic& d = l->diags.diagnostics().front();
    EXPECT_NE(d.message.find(c.message), std::string::npos) << c.name << ": " << d.message;
    auto pos = l->sources.position(d.range);
    EXPECT_EQ(pos.line, c.line) << c.name << "\n" << l->listing();
    EXPECT_EQ(pos.column, c.column) << c.name << "\n" << l->listing();
  }
}

TEST(PddlDiagnostics, AtAsAPredicateIsNotTemporal) {
  auto l = testing::load_text(
      "(define (domain x) (:predicates (at ?a ?b)) (:action a :parameters (?v ?w) :precondition (at ?v ?w) "
      ":effect (not (at ?v ?w))))",
      "(define (problem x1) (:domain x) (:objects o) (:init (at o o)) (:goal (not (at o o))))");
  EXPECT_TRUE(l->task) << l->listing();
}

TEST(PddlDiagnostics, ProblemErrors) {
  const std::string domain = "(define (domain x) (:predicates (p ?a)))";
  auto l = testing::load_text(domain, "(define (problem x1) (:domain x) (:init (= (fuel) 3)) (:goal (p o)))");
  ASSERT_EQ(l->diags.error_count(), 1U) << l->listing();
  EXPECT_NE(l->diags.diagnostics()[0].message.find("numeric fluents"), std::string::npos);
  auto m = testing::load_text(domain, "(define (problem x1) (:domain x) (:objects o) (:init (p o)))");
  ASSERT_EQ(m->diags.error_count(), 1U) << m->listing();
  EXPECT_NE(m->diags.diagnostics()[0].message.find("expected '(:goal …)'"), std::string::npos);
  auto w = testing::load_text(domain, "(define (problem x1) (:domain other) (:objects o) (:init) (:goal (p o)))");
  EXPECT_TRUE(w->task);
  ASSERT_EQ(w->diags.diagnostics().size(), 1U);
  EXPECT_EQ(w->diags.diagnostics()[0].severity, diag::Severity::warning);
}

}  // namespace
}  // namespace aip::pddl
