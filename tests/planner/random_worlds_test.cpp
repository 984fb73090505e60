// The planner against brute force on random small worlds. Each world is generated as a
// description (objects with boolean attributes, actions with conditions and effects), written
// out as .aip text and analysed like any procedure; a breadth-first search over every reachable
// state of the description (sets of actions run together included) decides whether the goal can
// be reached. Then:
//  - every plan the planner reports passes the independent checker and reaches the goal;
//  - the planner finds a plan whenever the forward search does, and reports none only when
//    the forward search finds none (in worlds where both mean the same: subgoals only and main
//    effects only; a precondition is never subgoaled and a side effect never sought, so there
//    the planner may rightly find less).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <deque>
#include <random>
#include <set>
#include <sstream>

#include "aip/planner/planner.hpp"
#include "planner/load.hpp"

namespace aip::planner {
namespace {

constexpr int attributes = 3;  // a, b, c on every object
const char* const attr_names[attributes] = {"a", "b", "c"};

struct Fact {
  int object = 0, attr = 0;
  bool value = false;
  bool operator==(const Fact&) const = default;
};

struct Action {
  int object = 0;  // its patient
  int primitive = 0;
  std::vector<Fact> subgoals, preconditions, main_effects, side_effects;
};

/// `forall X? : thing where X?.range = … { X?.body = … }`: a quantified goal (object unused).
struct QuantifiedGoal {
  Fact range, body;
};

struct Description {
  int objects = 0, primitives = 0;
  std::vector<bool> initial;  // [object * attributes + attr]
  std::vector<Action> actions;
  std::vector<Fact> goal;
  std::vector<QuantifiedGoal> goal_quantified;
};

int bit(const Fact& f) { return f.object * attributes + f.attr; }

std::string object_name(int i) { return "o" + std::to_string(i + 1); }
std::string primitive_name(int k) { return "p" + std::to_string(k + 1); }

std::string fact_text(const Fact& f, int self) {
  return (f.object == self ? std::string("self") : object_name(f.object)) + "." + attr_names[f.attr] + " = " +
         (f.value ? "yes" : "no");
}

// `simple`: subgoals and main effects only. `quantified`: a quantified goal as well, whose range
// and body change as the plan runs.
Description generate(std::mt19937& rng, bool simple, bool quantified = false) {
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
  auto chance = [&](int percent) { return pick(100) < percent; };
  Description d;
  d.objects = 2 + pick(2);
  d.primitives = 2 + pick(2);
  for (int i = 0; i < d.objects * attributes; ++i) d.initial.push_back(chance(40));
  auto random_fact = [&](int self) {
    Fact f{chance(70) ? self : pick(d.objects), pick(attributes), chance(50)};
    return f;
  };
  auto add_unique = [](std::vector<Fact>& into, const Fact& f) {
    if (std::none_of(into.begin(), into.end(), [&](const Fact& g) { return g.object == f.object && g.attr == f.attr; })) {
      into.push_back(f);
    }
  };
  for (int o = 0; o < d.objects; ++o) {
    for (int p = 0; p < d.primitives; ++p) {
      if (!chance(70)) continue;
      Action a{o, p, {}, {}, {}, {}};
      const int conditions = pick(3);
      for (int i = 0; i < conditions; ++i) add_unique(!simple && chance(30) ? a.preconditions : a.subgoals, random_fact(o));
      std::vector<Fact> effects;
      const int count = 1 + pick(2);
      for (int i = 0; i < count; ++i) add_unique(effects, random_fact(o));
      for (std::size_t i = 0; i < effects.size(); ++i) {
        (i > 0 && !simple && chance(50) ? a.side_effects : a.main_effects).push_back(effects[i]);
      }
      d.actions.push_back(std::move(a));
    }
  }
  const int goals = 1 + pick(3);
  for (int i = 0; i < goals; ++i) add_unique(d.goal, Fact{pick(d.objects), pick(attributes), chance(50)});
  if (quantified) {
    const int range = pick(attributes);
    d.goal_quantified.push_back({Fact{0, range, chance(50)}, Fact{0, (range + 1 + pick(attributes - 1)) % attributes, chance(50)}});
    if (chance(50)) d.goal.pop_back();  // often the quantified goal alone, or nearly
  }
  return d;
}

std::string to_aip(const Description& d) {
  std::ostringstream out;
  for (int p = 0; p < d.primitives; ++p) out << "primitive " << primitive_name(p) << "(O? : thing)\n";
  out << "characteristic thing {\n  a : bool = no\n  b : bool = no\n  c : bool = no\n}\n";
  for (int o = 0; o < d.objects; ++o) {
    out << "characteristic kind-" << o + 1 << " : thing {\n";
    for (const Action& a : d.actions) {
      if (a.object != o) continue;
      out << "  on " << primitive_name(a.primitive) << "() {\n";
      auto block = [&](const char* name, const std::vector<Fact>& facts) {
        if (facts.empty()) return;
        out << "    " << name << " {";
        for (const Fact& f : facts) out << " " << fact_text(f, o);
        out << " }\n";
      };
      block("subgoals", a.subgoals);
      block("preconditions", a.preconditions);
      block("main-effects", a.main_effects);
      block("side-effects", a.side_effects);
      out << "  }\n";
    }
    out << "}\n";
  }
  for (int o = 0; o < d.objects; ++o) {
    out << "object " << object_name(o) << " : kind-" << o + 1 << " {";
    for (int k = 0; k < attributes; ++k) out << " " << attr_names[k] << " = " << (d.initial[static_cast<std::size_t>(o * attributes + k)] ? "yes" : "no");
    out << " }\n";
  }
  out << "problem reach {\n  goal {";
  for (const Fact& f : d.goal) out << " " << object_name(f.object) << "." << attr_names[f.attr] << " = " << (f.value ? "yes" : "no");
  for (const QuantifiedGoal& q : d.goal_quantified) {
    out << " forall X? : thing where X?." << attr_names[q.range.attr] << " = " << (q.range.value ? "yes" : "no") << " { X?."
        << attr_names[q.body.attr] << " = " << (q.body.value ? "yes" : "no") << " }";
  }
  out << " }\n}\n";
  return out.str();
}

bool holds(unsigned state, const Fact& f) { return (((state >> bit(f)) & 1U) != 0) == f.value; }

bool goal_holds(const Description& d, unsigned state) {
  if (!std::all_of(d.goal.begin(), d.goal.end(), [&](const Fact& f) { return holds(state, f); })) return false;
  for (const QuantifiedGoal& q : d.goal_quantified) {
    for (int o = 0; o < d.objects; ++o) {
      Fact range = q.range, body = q.body;
      range.object = body.object = o;
      if (holds(state, range) && !holds(state, body)) return false;
    }
  }
  return true;
}

bool applicable(unsigned state, const Action& a) {
  auto ok = [&](const std::vector<Fact>& fs) { return std::all_of(fs.begin(), fs.end(), [&](const Fact& f) { return holds(state, f); }); };
  return ok(a.subgoals) && ok(a.preconditions);
}

// Breadth-first over every reachable state: the fewest rounds that reach the goal, or -1. A
// round is a set of actions run together: all start in the state, all end at one instant, their
// effects (which must agree) applied together. This is every schedule a temporal plan can have:
// state changes only as steps end, and a step's conditions, which hold from its start until its
// end, hold in the state just before the instant it ends; grouping steps by the instant they end
// gives the rounds. (Two actions that each undo the other's condition can run as one round and
// in no sequence.)
int forward_search(const Description& d) {
  unsigned start = 0;
  for (std::size_t i = 0; i < d.initial.size(); ++i) start |= d.initial[i] ? 1U << i : 0U;
  std::vector<int> depth(1U << (d.objects * attributes), -1);
  std::deque<unsigned> queue{start};
  depth[start] = 0;
  while (!queue.empty()) {
    const unsigned s = queue.front();
    queue.pop_front();
    if (goal_holds(d, s)) return depth[s];
    std::vector<const Action*> ready;
    for (const Action& a : d.actions) {
      if (applicable(s, a)) ready.push_back(&a);
    }
    for (unsigned subset = 1; subset < (1U << ready.size()); ++subset) {
      unsigned set = 0, cleared = 0;  // bits the round sets and clears
      for (std::size_t i = 0; i < ready.size(); ++i) {
        if (((subset >> i) & 1U) == 0) continue;
        for (const auto* effects : {&ready[i]->main_effects, &ready[i]->side_effects}) {
          for (const Fact& f : *effects) (f.value ? set : cleared) |= 1U << bit(f);
        }
      }
      if ((set & cleared) != 0) continue;  // effects that disagree
      const unsigned t = (s | set) & ~cleared;
      if (depth[t] >= 0) continue;
      depth[t] = depth[s] + 1;
      queue.push_back(t);
    }
  }
  return -1;
}

struct Outcome {
  PlanResult result;
  std::string text;
  bool loaded = false;
  bool checked = true;
  std::string check_failure;
};

Outcome plan(const Description& d) {
  Outcome out;
  out.text = to_aip(d);
  auto l = testing::load_text(out.text);
  if (l->diags.has_errors()) return out;
  Domain domain(l->model);
  const model::Problem* problem = l->model.problem("reach");
  EXPECT_NE(problem, nullptr);
  if (!problem) return out;
  World world = make_world(domain, *problem);
  out.loaded = true;
  PlannerLimits limits;
  limits.max_nodes = 50'000;
  out.result = make_plan(domain, world, limits);
  if (out.result.status == PlanResult::Status::found) {
    std::vector<GroundCondition> goals;
    GroundPlan g = ground(domain, out.result.plan, &goals);
    CheckOptions many;
    many.scenarios = 8;
    many.seed = 7;
    CheckResult c = check_plan(domain, world.initial, g, goals, many);
    out.checked = c.ok;
    out.check_failure = c.failure;
  }
  return out;
}

void run_worlds(bool simple, std::uint32_t seed, int count, bool quantified = false) {
  std::mt19937 rng(seed);
  int reachable = 0, found = 0, none = 0, limits = 0;
  for (int i = 0; i < count; ++i) {
    const Description d = generate(rng, simple, quantified);
    const int shortest = forward_search(d);
    const Outcome o = plan(d);
    SCOPED_TRACE("world " + std::to_string(i) + ":\n" + o.text);
    ASSERT_TRUE(o.loaded);
    const PlanResult::Status status = o.result.status;
    reachable += shortest >= 0 ? 1 : 0;
    if (status == PlanResult::Status::limit) {
      // Where a precondition can be given only by a step inserted for another reason, the
      // search may not prove that none will be: a limit, allowed there and rare. So where the
      // cases of a quantified goal's members fail only in combination (docs/planner.md).
      ASSERT_TRUE(!simple || quantified) << o.result.limit;
      EXPECT_EQ(shortest, -1) << "the forward search reaches the goal in " << shortest << " steps";
      ++limits;
      continue;
    }
    if (status == PlanResult::Status::found) {
      ++found;
      EXPECT_TRUE(o.checked) << o.check_failure;
      EXPECT_GE(shortest, 0) << "a plan was found where the forward search reaches no goal state";
      EXPECT_GE(static_cast<int>(o.result.plan.steps.size()) - 2, shortest) << "fewer steps than the fewest rounds";
    } else {
      ++none;
      if (simple) {
        EXPECT_EQ(shortest, -1) << "the forward search reaches the goal in " << shortest << " steps: " << o.result.failure;
      }
    }
  }
  // The generator gives both kinds of world: a check that they are not all alike.
  EXPECT_GT(found, count / 10);
  EXPECT_GT(none, 0);
  EXPECT_LT(reachable, count);
  EXPECT_LE(limits, count / 100);
}

// AIP_RANDOM_WORLDS=N in the environment runs N worlds per test instead of 300, for a longer
// search for counterexamples.
int world_count() {
  const char* n = std::getenv("AIP_RANDOM_WORLDS");
  return n ? std::max(1, std::atoi(n)) : 300;
}

TEST(RandomWorlds, SubgoalsAndMainEffectsOnlyPlannerAgreesWithForwardSearch) { run_worlds(true, 2026, world_count()); }

TEST(RandomWorlds, PreconditionsAndSideEffectsEveryPlanFoundChecks) { run_worlds(false, 1990, world_count()); }

// A quantified goal over every object: the planner finds a plan exactly when the forward search
// reaches a state where it holds, and the checker reads it on its own.
TEST(RandomWorlds, QuantifiedGoalsPlannerAgreesWithForwardSearch) { run_worlds(true, 14, world_count(), true); }

// A choice point keeps only some of its alternatives listed and lists the rest again when it
// reaches them: with one kept, every alternative past the first is listed again from the
// plan as it was, and the search must be the same one, refinement for refinement.
TEST(RandomWorlds, ListingChoicesAgainGivesTheSameSearch) {
  std::mt19937 rng(8);
  int backtracked = 0;
  for (int i = 0; i < world_count(); ++i) {
    const Description d = generate(rng, i % 2 == 0, false);
    const std::string text = to_aip(d);
    SCOPED_TRACE("world " + std::to_string(i) + ":\n" + text);
    auto l = testing::load_text(text);
    ASSERT_FALSE(l->diags.has_errors());
    Domain domain(l->model);
    const World world = make_world(domain, *l->model.problem("reach"));
    auto run = [&](std::size_t listed) {
      PlannerOptions o;
      o.limits.max_nodes = 20'000;
      o.choices_listed = listed;
      return make_plan(domain, world, o);
    };
    const PlanResult all = run(1'000'000), one = run(1);
    EXPECT_EQ(one.status, all.status);
    EXPECT_EQ(one.stats.nodes, all.stats.nodes);
    EXPECT_EQ(one.stats.backtracks, all.stats.backtracks);
    EXPECT_EQ(one.failure, all.failure);
    ASSERT_EQ(one.plan.steps.size(), all.plan.steps.size());
    for (std::size_t s = 0; s < all.plan.steps.size(); ++s) EXPECT_EQ(one.plan.steps[s].name, all.plan.steps[s].name);
    backtracked += all.stats.backtracks > 0 ? 1 : 0;
  }
  EXPECT_GT(backtracked, world_count() / 20);  // the sample goes back over choices
}

}  // namespace
}  // namespace aip::planner
