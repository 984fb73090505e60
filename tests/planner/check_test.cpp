// The independent plan checker on hand-made ground plans, and against a direct simulation of
// random sequential plans.
#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "aip/planner/check.hpp"
#include "aip/temporal/composition.hpp"
#include "aip/temporal/path_consistency.hpp"

namespace aip::planner {
namespace {

using temporal::Base;
using temporal::Relation;

struct Fixture {
  model::Model model;
  Domain d{model};
  ConstId yes = d.constants.boolean(true);
  ConstId no = d.constants.boolean(false);
  ConstId x = symbol("x");

  ConstId symbol(const std::string& s) {
    model::Value v;
    v.kind = model::Value::Kind::symbol;
    v.text = s;
    return d.constants.intern(v);
  }
  Fluent fluent(const std::string& attr) { return Fluent{d.symbols.intern(attr), {Term::constant(x)}}; }
  GroundCondition needs(const std::string& attr, ConstId v) {
    return GroundCondition{fluent(attr), Op::eq, v, false, 0, attr + " = " + model::to_string(d.constants.value(v))};
  }
};

GroundPlan two_steps(Fixture& f, Relation a_to_b) {
  GroundPlan p;
  p.steps.push_back({"a", {}, {{f.fluent("p"), f.yes}}});
  p.steps.push_back({"b", {f.needs("p", f.yes)}, {}});
  p.network = temporal::Network(2);
  p.network.set(0, 1, a_to_b);
  return p;
}

TEST(CheckPlan, AnEstablisherBeforeItsConsumerPasses) {
  Fixture f;
  State init;
  init.set(f.fluent("p"), f.no);
  for (Relation r : {Relation(Base::before), Relation(Base::meets), Relation(Base::before) | Base::meets}) {
    CheckResult c = check_plan(f.d, init, two_steps(f, r), {});
    EXPECT_TRUE(c.ok) << temporal::to_string(r) << ": " << c.failure;
    EXPECT_GE(c.orders, 1U);
  }
}

TEST(CheckPlan, AConsumerThatMayStartFirstFails) {
  Fixture f;
  State init;
  init.set(f.fluent("p"), f.no);
  // b overlaps a: b starts before a ends, so p is still no.
  CheckResult c = check_plan(f.d, init, two_steps(f, Relation(Base::overlapped_by)), {});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("b: p = yes does not hold as it starts (the value is no)"), std::string::npos) << c.failure;
  // Either order allowed: some sampled scenario puts b first.
  CheckOptions many;
  many.scenarios = 16;
  CheckResult either = check_plan(f.d, init, two_steps(f, Relation(Base::before) | Base::after), {}, many);
  EXPECT_FALSE(either.ok);
}

TEST(CheckPlan, APrimitiveKeepsItsConditionsWhileItRuns) {
  Fixture f;
  State init;
  init.set(f.fluent("p"), f.yes);
  GroundPlan p;
  p.steps.push_back({"hold", {f.needs("p", f.yes)}, {}, true});
  p.steps.push_back({"undo", {}, {{f.fluent("p"), f.no}}});
  p.network = temporal::Network(2);
  p.network.set(1, 0, Relation(Base::during));  // undo ends while hold runs
  CheckResult c = check_plan(f.d, init, p, {});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("hold: p = yes stops holding while it runs"), std::string::npos) << c.failure;
  p.network.set(1, 0, Relation(Base::finishes));  // ends with it: the condition held throughout
  EXPECT_TRUE(check_plan(f.d, init, p, {}).ok);
  p.steps[0].maintained = false;  // a task's conditions hold as it starts only
  p.network.set(1, 0, Relation(Base::during));
  EXPECT_TRUE(check_plan(f.d, init, p, {}).ok);
}

TEST(CheckPlan, UnknownValuesSatisfyNothing) {
  Fixture f;
  GroundPlan p;
  p.steps.push_back({"b", {f.needs("q", f.yes)}, {}});
  p.network = temporal::Network(1);
  CheckResult c = check_plan(f.d, State{}, p, {});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("unknown"), std::string::npos) << c.failure;
}

TEST(CheckPlan, StepsEndingTogetherMustAgree) {
  Fixture f;
  GroundPlan p;
  p.steps.push_back({"on", {}, {{f.fluent("p"), f.yes}}});
  p.steps.push_back({"off", {}, {{f.fluent("p"), f.no}}});
  p.network = temporal::Network(2);
  p.network.set(0, 1, Relation(Base::equal));
  CheckResult c = check_plan(f.d, State{}, p, {});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("end together"), std::string::npos) << c.failure;
}

TEST(CheckPlan, TheGoalIsCheckedAtTheEnd) {
  Fixture f;
  GroundPlan p;
  p.steps.push_back({"on", {}, {{f.fluent("p"), f.yes}}});
  p.steps.push_back({"off", {}, {{f.fluent("p"), f.no}}});
  p.network = temporal::Network(2);
  p.network.set(0, 1, Relation(Base::before));
  EXPECT_TRUE(check_plan(f.d, State{}, p, {f.needs("p", f.no)}).ok);
  CheckResult c = check_plan(f.d, State{}, p, {f.needs("p", f.yes)});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("the goal p = yes does not hold at the end"), std::string::npos) << c.failure;
}

TEST(CheckPlan, AnInconsistentNetworkIsNoPlan) {
  Fixture f;
  GroundPlan p;
  for (const char* n : {"a", "b", "c"}) p.steps.push_back({n, {}, {}});
  p.network = temporal::Network(3);
  p.network.set(0, 1, Relation(Base::before));
  p.network.set(1, 2, Relation(Base::before));
  p.network.set(2, 0, Relation(Base::before));
  CheckResult c = check_plan(f.d, State{}, p, {});
  EXPECT_FALSE(c.ok);
  EXPECT_NE(c.failure.find("inconsistent"), std::string::npos);
}

// A chain s0 < s1 < … has one linear order of endpoints: the checker must agree exactly with
// running the steps one after the other.
TEST(CheckPlan, AgreesWithDirectSimulationOnSequentialPlans) {
  Fixture f;
  std::mt19937_64 rng(7);
  const std::vector<std::string> attrs = {"p", "q"};
  int passed = 0, failed = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + static_cast<int>(rng() % 4);
    GroundPlan p;
    State init;
    for (const std::string& a : attrs) {
      if (rng() % 3 != 0) init.set(f.fluent(a), rng() % 2 ? f.yes : f.no);
    }
    for (int s = 0; s < n; ++s) {
      GroundStep step{"s" + std::to_string(s), {}, {}};
      if (rng() % 2) step.conditions.push_back(f.needs(attrs[rng() % 2], rng() % 2 ? f.yes : f.no));
      if (rng() % 2) step.effects.push_back({f.fluent(attrs[rng() % 2]), rng() % 2 ? f.yes : f.no});
      p.steps.push_back(step);
    }
    p.network = temporal::Network(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        p.network.set(static_cast<temporal::NodeId>(a), static_cast<temporal::NodeId>(b),
                      Relation(b == a + 1 && rng() % 2 ? Base::meets : Base::before));
      }
    }
    std::vector<GroundCondition> goals;
    if (rng() % 2) goals.push_back(f.needs(attrs[rng() % 2], rng() % 2 ? f.yes : f.no));

    State state = init;
    bool ok = true;
    auto holds = [&](const GroundCondition& c) { return state.get(c.fluent) == std::optional<ConstId>(c.value); };
    for (const GroundStep& s : p.steps) {
      for (const GroundCondition& c : s.conditions) ok = ok && holds(c);
      for (const auto& [fl, v] : s.effects) state.set(fl, v);
    }
    for (const GroundCondition& g : goals) ok = ok && holds(g);

    // A meeting pair shares a point, but the earlier step's end still comes first.
    CheckResult c = check_plan(f.d, init, p, goals);
    EXPECT_EQ(c.ok, ok) << "trial " << trial << ": " << c.failure;
    (ok ? passed : failed) += 1;
  }
  EXPECT_GT(passed, 50);
  EXPECT_GT(failed, 50);
}

// Networks with one base relation per pair (any of the thirteen) over up to three steps: the
// check executes the one order of endpoints the relations fix. The oracle places the endpoints
// on 0..5 every way there is, finds one placement that realises every relation (none: the
// network is inconsistent, no plan) and executes the steps instant by instant: the effects of
// the steps ending there (two different values for one attribute are a conflict), then the
// conditions of those starting there, then the goal at the end.
// The first placement (each endpoint's instant, in the order of a count in base 2n) of the
// endpoints of the network's intervals on 2n instants that realises every label, or nullopt
// (brute force: every assignment of instants to endpoints).
std::optional<std::vector<int>> placement(const temporal::Network& net) {
  const auto n = static_cast<int>(net.size());
  const int points = 2 * n;
  std::vector<int> at(static_cast<std::size_t>(points));
  long all = 1;
  for (int k = 0; k < points; ++k) all *= points;
  for (long code = 0; code < all; ++code) {
    long c = code;
    for (int k = 0; k < points; ++k, c /= points) at[static_cast<std::size_t>(k)] = static_cast<int>(c % points);
    bool ok = true;
    for (int a = 0; a < n && ok; ++a) {
      ok = at[static_cast<std::size_t>(2 * a)] < at[static_cast<std::size_t>(2 * a + 1)];
      for (int b = a + 1; b < n && ok; ++b) {
        const Base base = temporal::relate(at[static_cast<std::size_t>(2 * a)], at[static_cast<std::size_t>(2 * a + 1)],
                                           at[static_cast<std::size_t>(2 * b)], at[static_cast<std::size_t>(2 * b + 1)]);
        ok = net.get(static_cast<temporal::NodeId>(a), static_cast<temporal::NodeId>(b)).contains(base);
      }
    }
    if (ok) return at;
  }
  return std::nullopt;
}

// A convex relation at random: the bases whose endpoints meet one point constraint (<, ≤, =,
// ≥, > or none) per pair of endpoints, drawn at random; never empty.
Relation random_convex(std::mt19937_64& rng) {
  while (true) {
    std::array<unsigned, 4> want{};  // bit 0: <, bit 1: =, bit 2: >
    for (unsigned& w : want) w = std::array<unsigned, 6>{1, 3, 2, 6, 4, 7}[rng() % 6];
    Relation r;
    for (int x1 = 0; x1 < 4; ++x1)
      for (int x2 = x1 + 1; x2 < 4; ++x2)
        for (int y1 = 0; y1 < 4; ++y1)
          for (int y2 = y1 + 1; y2 < 4; ++y2) {
            auto order = [](int p, int q) { return p < q ? 1U : p == q ? 2U : 4U; };
            const std::array<unsigned, 4> have{order(x1, y1), order(x1, y2), order(x2, y1), order(x2, y2)};
            bool in = true;
            for (std::size_t k = 0; k < 4; ++k) in = in && (have[k] & want[k]) != 0;
            if (in) r = r | Relation(temporal::relate(x1, x2, y1, y2));
          }
    if (!r.is_empty()) return r;
  }
}

TEST(CheckPlan, AgreesWithBruteForcePlacementsOnAtomicNetworks) {
  Fixture f;
  std::mt19937_64 rng(23);
  const std::vector<std::string> attrs = {"p", "q"};
  int passed = 0, failed = 0, inconsistent = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 2 + static_cast<int>(rng() % 2);
    GroundPlan p;
    State init;
    for (const std::string& a : attrs) init.set(f.fluent(a), rng() % 2 ? f.yes : f.no);
    for (int s = 0; s < n; ++s) {
      GroundStep step{"s" + std::to_string(s), {}, {}};
      if (rng() % 2) step.conditions.push_back(f.needs(attrs[rng() % 2], rng() % 2 ? f.yes : f.no));
      if (rng() % 3 != 0) step.effects.push_back({f.fluent(attrs[rng() % 2]), rng() % 2 ? f.yes : f.no});
      p.steps.push_back(step);
    }
    p.network = temporal::Network(static_cast<std::size_t>(n));
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        p.network.set(static_cast<temporal::NodeId>(a), static_cast<temporal::NodeId>(b),
                      Relation(static_cast<Base>(rng() % temporal::base_count)));
      }
    }
    // A placement realising every relation.
    const std::optional<std::vector<int>> placed = placement(p.network);
    const int points = 2 * n;
    std::vector<GroundCondition> goals;
    if (rng() % 2) goals.push_back(f.needs(attrs[rng() % 2], rng() % 2 ? f.yes : f.no));
    bool expect = placed.has_value();
    if (placed) {
      State state = init;
      for (int t = 0; t < points && expect; ++t) {
        std::vector<std::pair<Fluent, ConstId>> writes;
        for (int s = 0; s < n; ++s) {
          if ((*placed)[static_cast<std::size_t>(2 * s + 1)] != t) continue;
          for (const auto& [fl, v] : p.steps[static_cast<std::size_t>(s)].effects) {
            for (const auto& [g, w] : writes) expect = expect && !(g == fl && w != v);
            writes.emplace_back(fl, v);
          }
        }
        for (const auto& [fl, v] : writes) state.set(fl, v);
        for (int s = 0; s < n; ++s) {
          if ((*placed)[static_cast<std::size_t>(2 * s)] != t) continue;
          for (const GroundCondition& c : p.steps[static_cast<std::size_t>(s)].conditions) {
            expect = expect && state.get(c.fluent) == std::optional<ConstId>(c.value);
          }
        }
      }
      for (const GroundCondition& g : goals) expect = expect && state.get(g.fluent) == std::optional<ConstId>(g.value);
    } else {
      ++inconsistent;
    }
    CheckResult c = check_plan(f.d, init, p, goals);
    EXPECT_EQ(c.ok, expect) << "trial " << trial << ": " << c.failure;
    (expect ? passed : failed) += 1;
  }
  EXPECT_GT(passed, 30);
  EXPECT_GT(failed, 30);
  EXPECT_GT(inconsistent, 10);
}

// Any labels (convex or not, thirteen bases or one) over three steps that do nothing: the
// plan passes exactly when some placement of the endpoints realises every label, which the
// check finds by ordering the endpoints (convex labels) or by search (the others).
TEST(CheckPlan, FindsAScenarioExactlyWhenSomePlacementRealisesEveryLabel) {
  Fixture f;
  std::mt19937_64 rng(41);
  int consistent = 0, inconsistent = 0;
  for (int trial = 0; trial < 400; ++trial) {
    constexpr int n = 3;
    GroundPlan p;
    for (int s = 0; s < n; ++s) p.steps.push_back({"s" + std::to_string(s), {}, {}});
    p.network = temporal::Network(n);
    for (int a = 0; a < n; ++a) {
      for (int b = a + 1; b < n; ++b) {
        // Labels of one to four bases, so that the sample holds both verdicts.
        Relation r;
        for (std::uint64_t k = 0, m = 1 + rng() % 4; k < m; ++k) r = r | Relation(static_cast<Base>(rng() % temporal::base_count));
        p.network.set(static_cast<temporal::NodeId>(a), static_cast<temporal::NodeId>(b), r);
      }
    }
    const bool realisable = placement(p.network).has_value();
    const CheckResult c = check_plan(f.d, State{}, p, {});
    EXPECT_EQ(c.ok, realisable) << "trial " << trial << ": " << c.failure;
    ++(realisable ? consistent : inconsistent);
  }
  EXPECT_GT(consistent, 40);
  EXPECT_GT(inconsistent, 40);
}

// Convex labels only, as plans have, each network closed by path consistency as the planner's
// is, and eight scenarios: the check orders the endpoints without search, also once it has
// fixed a pair (which can make a cycle of `≤` whose points must be one instant, or a `<`
// within one: no scenario with that base).
TEST(CheckPlan, OrdersConvexNetworksExactlyWhenSomePlacementRealisesEveryLabel) {
  Fixture f;
  std::mt19937_64 rng(77);
  CheckOptions eight;
  eight.scenarios = 8;
  int consistent = 0, inconsistent = 0;
  for (int trial = 0; trial < 300; ++trial) {
    constexpr int n = 3;
    GroundPlan p;
    for (int s = 0; s < n; ++s) p.steps.push_back({"s" + std::to_string(s), {}, {}});
    p.network = temporal::Network(n);
    for (int a = 0; a < n; ++a)
      for (int b = a + 1; b < n; ++b) p.network.set(static_cast<temporal::NodeId>(a), static_cast<temporal::NodeId>(b), random_convex(rng));
    const bool realisable = placement(p.network).has_value();
    if (trial % 2 == 0 && !temporal::enforce_path_consistency(p.network).consistent) {
      EXPECT_FALSE(realisable) << "trial " << trial;
      ++inconsistent;
      continue;
    }
    const CheckResult c = check_plan(f.d, State{}, p, {}, eight);
    EXPECT_EQ(c.ok, realisable) << "trial " << trial << ": " << c.failure;
    ++(realisable ? consistent : inconsistent);
  }
  EXPECT_GT(consistent, 40);
  EXPECT_GT(inconsistent, 40);
}

}  // namespace
}  // namespace aip::planner
