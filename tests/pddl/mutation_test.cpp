// The reader on damaged text: suite-like domains and problems with characters deleted,
// duplicated or replaced at random never crash it; it either reads them or reports errors at
// positions inside the text, and a failed read gives no task.
#include <gtest/gtest.h>

#include <random>

#include "support.hpp"

namespace aip::pddl {
namespace {

const char* kDomain = R"((define (domain logistics)
  (:requirements :strips :typing :equality :negative-preconditions)
  (:types truck airplane - vehicle package vehicle - physobj airport location - place city place physobj - object)
  (:constants hub - airport)
  (:predicates (in-city ?loc - place ?city - city) (at ?obj - physobj ?loc - place) (in ?pkg - package ?veh - vehicle))
  (:action load-truck :parameters (?pkg - package ?truck - truck ?loc - place)
    :precondition (and (at ?truck ?loc) (at ?pkg ?loc) (not (in ?pkg ?truck)))
    :effect (and (not (at ?pkg ?loc)) (in ?pkg ?truck)))
  (:action drive-truck :parameters (?truck - truck ?from ?to - place ?city - city)
    :precondition (and (at ?truck ?from) (in-city ?from ?city) (in-city ?to ?city) (not (= ?from ?to)))
    :effect (and (not (at ?truck ?from)) (at ?truck ?to))))
)";

const char* kProblem = R"((define (problem log-1) (:domain logistics)
  (:objects t1 - truck p1 p2 - package c1 - city l1 l2 - location)
  (:init (in-city l1 c1) (in-city l2 c1) (in-city hub c1) (at t1 l1) (at p1 l1) (at p2 l2))
  (:goal (and (at p1 l2) (at p2 hub))))
)";

std::string mutate(std::string s, std::mt19937& rng) {
  const char alphabet[] = "()?-: ;\nabc=";
  const std::size_t edits = 1 + rng() % 4;
  for (std::size_t e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = rng() % s.size();
    switch (rng() % 3) {
      case 0: s.erase(at, 1 + rng() % 3); break;
      case 1: s.insert(at, 1, alphabet[rng() % (sizeof alphabet - 1)]); break;
      default: s[at] = alphabet[rng() % (sizeof alphabet - 1)]; break;
    }
  }
  return s;
}

TEST(PddlMutation, DamagedTextIsReadOrReportedNeverCrashes) {
  std::mt19937 rng(16);
  int read = 0;
  int refused = 0;
  for (int round = 0; round < 1500; ++round) {
    const bool damage_domain = round % 2 == 0;
    const std::string domain = damage_domain ? mutate(kDomain, rng) : kDomain;
    const std::string problem = damage_domain ? kProblem : mutate(kProblem, rng);
    auto l = testing::load_text(domain, problem);
    for (const diag::Diagnostic& d : l->diags.diagnostics()) {
      ASSERT_TRUE(d.range.valid()) << d.message;
      const std::size_t size = l->sources.file(d.range.file).text().size();
      ASSERT_LE(d.range.begin, size) << d.message;
      ASSERT_LE(d.range.end, size) << d.message;
    }
    if (l->task) {
      EXPECT_FALSE(l->diags.has_errors()) << l->listing();
      // What was read is planned and checked like any task.
      statespace::GroundTask g;
      statespace::SearchOptions o;
      o.limits.max_nodes = 10'000;
      auto r = testing::solve(*l->task, g, o);
      if (r.outcome == statespace::Outcome::plan) EXPECT_TRUE(testing::plan_is_valid(*l, g, r)) << l->listing();
      ++read;
    } else {
      EXPECT_TRUE(l->diags.has_errors());
      ++refused;
    }
  }
  EXPECT_GT(read, 50);
  EXPECT_GT(refused, 500);
}

}  // namespace
}  // namespace aip::pddl
