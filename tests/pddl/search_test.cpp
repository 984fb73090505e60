// The state-space search: plans for small tasks (checked by the validator), proofs of
// unsolvability, limits, and a property test against breadth-first search on random tasks.
#include <gtest/gtest.h>

#include <deque>
#include <random>
#include <set>

#include <fmt/format.h>

#include "support.hpp"

namespace aip::pddl {
namespace {

using statespace::HeuristicKind;
using statespace::Outcome;

const char* kDomain = R"(
(define (domain hall)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at ?r - room) (door ?a ?b - room) (lit ?r - room))
  (:action go :parameters (?a ?b - room) :precondition (and (at ?a) (door ?a ?b)) :effect (and (at ?b) (not (at ?a))))
  (:action light :parameters (?r - room) :precondition (at ?r) :effect (lit ?r)))
)";

std::string hall_problem(const std::string& doors, const std::string& goal) {
  return "(define (problem h) (:domain hall) (:objects r1 r2 r3 r4 - room) (:init (at r1) " + doors + ") (:goal " +
         goal + "))";
}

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

// --- random tasks against breadth-first search ---------------------------------------------------

// Atoms 0..5 are p0..p2 of o0 and o1 (p{i}(o{j}) is 2i+j); 6 and 7 are the nullary q0, q1.
// A term of a schema is either its parameter ?x (-1) or an object.
struct Lit {
  int pred;   // 0..2 unary, 3..4 nullary
  int arg;    // -1: ?x, else the object; ignored for nullary
  bool positive;
};

struct RandomSchema {
  std::vector<Lit> pre;
  std::vector<Lit> add;
  std::vector<Lit> del;
};

struct RandomTask {
  std::vector<RandomSchema> schemas;
  std::vector<int> init;  // atoms
  std::vector<Lit> goal;  // ground (arg >= 0)
};

int atom_of(const Lit& l, int x) {
  if (l.pred >= 3) return 6 + (l.pred - 3);
  return 2 * l.pred + (l.arg < 0 ? x : l.arg);
}

std::string text_of(const Lit& l) {
  std::string atom = l.pred >= 3 ? fmt::format("(q{})", l.pred - 3)
                                 : fmt::format("(p{} {})", l.pred, l.arg < 0 ? "?x" : fmt::format("o{}", l.arg));
  return l.positive ? atom : "(not " + atom + ")";
}

Lit random_lit(std::mt19937& rng, bool ground, bool may_negate) {
  Lit l;
  l.pred = static_cast<int>(rng() % 5);
  l.arg = ground ? static_cast<int>(rng() % 2) : static_cast<int>(rng() % 3) - 1;
  l.positive = !may_negate || rng() % 4 != 0;
  return l;
}

RandomTask random_task(std::mt19937& rng) {
  RandomTask t;
  const std::size_t n = 2 + rng() % 3;
  for (std::size_t s = 0; s < n; ++s) {
    RandomSchema sc;
    for (std::size_t i = 0, k = 1 + rng() % 2; i < k; ++i) sc.pre.push_back(random_lit(rng, false, true));
    for (std::size_t i = 0, k = 1 + rng() % 2; i < k; ++i) sc.add.push_back(random_lit(rng, false, false));
    for (std::size_t i = 0, k = rng() % 3; i < k; ++i) sc.del.push_back(random_lit(rng, false, false));
    t.schemas.push_back(sc);
  }
  for (int a = 0; a < 8; ++a) {
    if (rng() % 3 == 0) t.init.push_back(a);
  }
  for (std::size_t i = 0, k = 1 + rng() % 3; i < k; ++i) t.goal.push_back(random_lit(rng, true, true));
  return t;
}

std::pair<std::string, std::string> pddl_of(const RandomTask& t) {
  std::string d = "(define (domain r) (:requirements :strips :negative-preconditions)\n"
                  "(:constants o0 o1) (:predicates (p0 ?a) (p1 ?a) (p2 ?a) (q0) (q1))\n";
  for (std::size_t s = 0; s < t.schemas.size(); ++s) {
    d += fmt::format("(:action a{} :parameters (?x) :precondition (and", s);
    for (const Lit& l : t.schemas[s].pre) d += " " + text_of(l);
    d += ") :effect (and";
    for (const Lit& l : t.schemas[s].add) d += " " + text_of(l);
    for (Lit l : t.schemas[s].del) {
      l.positive = false;
      d += " " + text_of(l);
    }
    d += "))\n";
  }
  d += ")";
  std::string p = "(define (problem r1) (:domain r) (:init";
  const char* names[8] = {"(p0 o0)", "(p0 o1)", "(p1 o0)", "(p1 o1)", "(p2 o0)", "(p2 o1)", "(q0)", "(q1)"};
  for (int a : t.init) p += std::string(" ") + names[a];
  p += ") (:goal (and";
  for (const Lit& l : t.goal) p += " " + text_of(l);
  return {d, p + ")))"};
}

// Breadth-first search over the 256 states, from the task's own definition.
bool solvable_by_bfs(const RandomTask& t) {
  auto holds = [](unsigned s, const Lit& l, int x) { return (((s >> atom_of(l, x)) & 1U) != 0) == l.positive; };
  unsigned init = 0;
  for (int a : t.init) init |= 1U << a;
  std::set<unsigned> seen{init};
  std::deque<unsigned> queue{init};
  while (!queue.empty()) {
    unsigned s = queue.front();
    queue.pop_front();
    bool goal = true;
    for (const Lit& l : t.goal) goal = goal && holds(s, l, 0);
    if (goal) return true;
    for (const RandomSchema& sc : t.schemas) {
      for (int x = 0; x < 2; ++x) {
        bool ok = true;
        for (const Lit& l : sc.pre) ok = ok && holds(s, l, x);
        if (!ok) continue;
        unsigned next = s;
        for (const Lit& l : sc.del) next &= ~(1U << atom_of(l, x));
        for (const Lit& l : sc.add) next |= 1U << atom_of(l, x);
        if (seen.insert(next).second) queue.push_back(next);
      }
    }
  }
  return false;
}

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
