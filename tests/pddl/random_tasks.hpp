// Tiny random STRIPS tasks (two objects, five predicates, negative preconditions), their PDDL
// text, and breadth-first search over their 256 states: the reference the searches are compared to.
#pragma once

#include <deque>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace aip::pddl::testing {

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

inline int atom_of(const Lit& l, int x) {
  if (l.pred >= 3) return 6 + (l.pred - 3);
  return 2 * l.pred + (l.arg < 0 ? x : l.arg);
}

inline std::string text_of(const Lit& l) {
  std::string atom = l.pred >= 3 ? fmt::format("(q{})", l.pred - 3)
                                 : fmt::format("(p{} {})", l.pred, l.arg < 0 ? "?x" : fmt::format("o{}", l.arg));
  return l.positive ? atom : "(not " + atom + ")";
}

inline Lit random_lit(std::mt19937& rng, bool ground, bool may_negate) {
  Lit l;
  l.pred = static_cast<int>(rng() % 5);
  l.arg = ground ? static_cast<int>(rng() % 2) : static_cast<int>(rng() % 3) - 1;
  l.positive = !may_negate || rng() % 4 != 0;
  return l;
}

inline RandomTask random_task(std::mt19937& rng) {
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

inline std::pair<std::string, std::string> pddl_of(const RandomTask& t) {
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
inline bool solvable_by_bfs(const RandomTask& t) {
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

}  // namespace aip::pddl::testing
