// The PDDL reader: small texts, typing with hierarchies and `either`, untyped domains,
// constants, equality, and every domain and problem of the shared benchmark suite.
#include <gtest/gtest.h>

#include "aip/pddl/sexpr.hpp"
#include "support.hpp"

namespace aip::pddl {
namespace {

using testing::load_files;
using testing::load_text;

const char* kTyped = R"(
(define (domain Move)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types truck plane - vehicle vehicle place - object airport - place)
  (:constants hub - airport)
  (:predicates (at ?v - (either vehicle) ?p - place) (open ?p - place) (busy ?x - (either truck plane)))
  ; a comment
  (:action Drive
    :parameters (?t - truck ?from ?to - place)
    :precondition (and (at ?t ?from) (not (= ?from ?to)) (not (busy ?t)))
    :effect (and (at ?t ?to) (not (at ?t ?from)))))
)";

const char* kTypedProblem = R"(
(define (problem move-1) (:domain move)
  (:objects t1 - truck p1 - plane home work - place)
  (:init (at t1 home) (open hub))
  (:goal (and (at t1 hub))))
)";

TEST(PddlParse, SexprsKeepRangesAndLowercase) {
  diag::SourceManager sources;
  diag::DiagnosticEngine diags;
  auto f = sources.add("x.pddl", "(A (b ?C) ; note\n :k)");
  auto top = read_sexprs(sources, f, diags);
  ASSERT_EQ(top.size(), 1U);
  ASSERT_TRUE(top[0].is_list());
  EXPECT_EQ(top[0].items[0].text, "a");
  EXPECT_EQ(top[0].items[1].items[1].text, "?c");
  EXPECT_EQ(top[0].items[2].text, ":k");
  EXPECT_EQ(top[0].where.begin, 0U);
  EXPECT_EQ(top[0].where.end, 21U);
  EXPECT_EQ(sources.position(top[0].items[2].where).line, 2U);
  EXPECT_EQ(sources.position(top[0].items[2].where).column, 2U);
}

TEST(PddlParse, TypedDomainWithHierarchyEitherAndConstants) {
  auto l = load_text(kTyped, kTypedProblem);
  ASSERT_TRUE(l->task) << l->listing();
  const Task& t = *l->task;
  EXPECT_EQ(t.domain_name, "move");
  ASSERT_EQ(t.objects.size(), 5U);  // hub, then t1 p1 home work
  EXPECT_EQ(t.name(t.objects[0]), "hub");
  ASSERT_EQ(t.schemas.size(), 1U);
  const Schema& drive = t.schemas[0];
  EXPECT_EQ(drive.name, "drive");
  ASSERT_EQ(drive.params.size(), 3U);
  EXPECT_EQ(drive.params[0].domain.size(), 1U);  // t1
  EXPECT_EQ(drive.params[1].domain.size(), 3U);  // hub (an airport is a place), home, work
  ASSERT_EQ(drive.precondition.size(), 3U);
  EXPECT_FALSE(drive.precondition[0].binding);
  EXPECT_EQ(drive.precondition[0].value.id, t.yes);
  EXPECT_TRUE(drive.precondition[1].binding);
  EXPECT_EQ(drive.precondition[1].op, planner::Op::ne);
  EXPECT_EQ(drive.precondition[2].value.id, t.no);
  ASSERT_EQ(drive.effects.size(), 2U);
  EXPECT_EQ(drive.effects[0].value.id, t.no);  // deletes first
  EXPECT_EQ(drive.effects[1].value.id, t.yes);
  EXPECT_EQ(t.to_string(t.init[0]), "(at t1 home)");
  ASSERT_EQ(t.goal.size(), 1U);
  EXPECT_EQ(t.to_string(t.goal[0]), "(at t1 hub)");
}

TEST(PddlParse, UntypedDomainReadsTypesAsPredicates) {
  auto l = load_text(R"((define (domain g) (:predicates (room ?r) (at ?b ?r))
      (:action move :parameters (?a ?b) :precondition (and (room ?a) (room ?b)) :effect (at ?a ?b))))",
                     "(define (problem g1) (:domain g) (:objects r1 r2) (:init (room r1) (room r2)) (:goal (at r1 r2)))");
  ASSERT_TRUE(l->task) << l->listing();
  EXPECT_EQ(l->task->schemas[0].params[0].domain.size(), 2U);
}

TEST(PddlParse, MissingRequirementsAreAccepted) {
  // Typing, equality and negation used with only :strips declared, as in miconic.
  auto l = load_text(R"((define (domain m) (:requirements :strips) (:types floor)
      (:predicates (lift-at ?f - floor))
      (:action go :parameters (?a ?b - floor) :precondition (and (lift-at ?a) (not (= ?a ?b)))
               :effect (and (lift-at ?b) (not (lift-at ?a))))))",
                     "(define (problem m1) (:domain m) (:objects f1 f2 - floor) (:init (lift-at f1)) (:goal (lift-at f2)))");
  ASSERT_TRUE(l->task) << l->listing();
  EXPECT_TRUE(l->diags.diagnostics().empty()) << l->listing();
}

TEST(PddlParse, SemanticErrorsAreReportedAtTheirText) {
  auto l = load_text(R"((define (domain e) (:predicates (p ?x))
      (:action a :parameters (?x - thing) :precondition (q ?x) :effect (p ?y))))",
                     "(define (problem e1) (:domain e) (:objects o) (:init (p o o)) (:goal (p nobody)))");
  EXPECT_FALSE(l->task);
  const std::string text = l->listing();
  EXPECT_NE(text.find("unknown type 'thing'"), std::string::npos) << text;
  EXPECT_NE(text.find("unknown predicate 'q'"), std::string::npos) << text;
  EXPECT_NE(text.find("'?y' is not a parameter of this action"), std::string::npos) << text;
  EXPECT_NE(text.find("'p' takes 1 arguments, not 2"), std::string::npos) << text;
  EXPECT_NE(text.find("'nobody' is not declared as an object"), std::string::npos) << text;
}

TEST(PddlParse, EverySuiteTaskParses) {
  const auto dir = testing::suite_dir();
  if (dir.empty()) GTEST_SKIP() << "../shared/pddl is absent: the benchmark suite is not beside the repository";
  std::size_t tasks = 0;
  for (const auto& domain_dir : std::filesystem::directory_iterator(dir)) {
    if (!domain_dir.is_directory()) continue;
    for (const auto& f : std::filesystem::directory_iterator(domain_dir.path())) {
      if (f.path().filename() == "domain.pddl" || f.path().extension() != ".pddl") continue;
      auto l = load_files(domain_dir.path() / "domain.pddl", f.path());
      EXPECT_TRUE(l->task) << f.path() << "\n" << l->listing();
      EXPECT_FALSE(l->diags.has_errors()) << l->listing();
      if (l->task) EXPECT_FALSE(l->task->schemas.empty());
      ++tasks;
    }
  }
  EXPECT_EQ(tasks, 44U);
}

}  // namespace
}  // namespace aip::pddl
