// The partial plan's index of the steps writing a fluent, against a scan of every step: through
// random insertions of steps on known and unknown parts, bindings, separations and rollbacks,
// `visit_writers` hands over every effect the bindings let write the fluent, newest step first
// and a step's effects in order, each once, and none whose part was another one when its step
// was added.
#include <gtest/gtest.h>

#include <map>
#include <optional>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "aip/planner/detail/partial_plan.hpp"
#include "aip/planner/expansion.hpp"
#include "aip/planner/world.hpp"
#include "planner/load.hpp"

namespace aip::planner::detail {
namespace {

constexpr const char* domain_text = R"(
primitive pick(O? : part)
primitive place(O? : part)
primitive swap(A? : part, B? : part)
characteristic part {
  held : bool = no
  on pick() { subgoals { self.held = no }  main-effects { self.held = yes } }
  on place() { subgoals { self.held = yes }  main-effects { self.held = no } }
  on swap(B?) { main-effects { self.held = yes } }
}
object part-1 : part
object part-2 : part
object part-3 : part
problem reach { goal { part-1.held = yes } }
)";

TEST(Writers, VisitsEveryEffectThatMayWriteAFluentInOrderAndNoOther) {
  auto l = testing::load_text(domain_text);
  ASSERT_FALSE(l->diags.has_errors());
  Domain d(l->model);
  const World world = make_world(d, *l->model.problem("reach"));
  std::vector<ConstId> parts;
  for (const char* name : {"part-1", "part-2", "part-3"}) parts.push_back(d.constants.object(l->model.instance(name)));
  const std::vector<const model::Primitive*> primitives{l->model.primitive("pick"), l->model.primitive("place"),
                                                        l->model.primitive("swap")};
  const Symbol held = d.symbols.intern("held");
  std::mt19937 rng(12);
  int visited = 0, left_out = 0;
  for (int round = 0; round < 40; ++round) {
    PartialPlan plan(d);
    plan.start(world);
    // The object each step's effects stood for when it was added (-1: none yet), by step.
    std::map<int, std::vector<std::int64_t>> placed;
    std::vector<std::pair<PartialPlan::Mark, std::size_t>> marks;
    for (int action = 0; action < 60; ++action) {
      const unsigned what = rng() % 10;
      Bindings& b = plan.bindings();
      std::vector<Term> vars;
      for (const PlanStep& s : plan.steps())
        for (const Term& t : s.args)
          if (b.resolve(t).is_var()) vars.push_back(t);
      if (what < 4) {
        const model::Primitive* p = primitives[rng() % primitives.size()];
        std::vector<std::optional<ConstId>> args;
        for (std::size_t a = 0; a < p->params.size(); ++a) {
          args.push_back(rng() % 2 == 0 ? std::optional<ConstId>(parts[rng() % parts.size()]) : std::nullopt);
        }
        const Expansion e = expand_primitive(d, *p, args);
        ASSERT_TRUE(e.error.empty()) << e.error;
        std::vector<temporal::Edge> changed;
        const int step = plan.add_expansion(e, -1, 10'000, changed);
        ASSERT_GE(step, 0);
        ASSERT_TRUE(plan.propagate(changed));
        std::vector<std::int64_t>& objects = placed[step];
        for (const Effect& x : plan.step(step).effects) {
          const Term t = b.resolve(x.fluent.args.at(0));
          objects.push_back(t.is_var() ? -1 : std::int64_t{t.id});
        }
      } else if (what < 6 && !vars.empty()) {
        const Term v = vars[rng() % vars.size()];
        const Bindings::Mark before = b.mark();
        const Term other = rng() % 2 == 0 ? Term::constant(parts[rng() % parts.size()]) : vars[rng() % vars.size()];
        if (!b.unify(v, other)) b.rollback(before);
      } else if (what < 7 && !vars.empty()) {
        (void)b.keep_apart(vars[rng() % vars.size()], Term::constant(parts[rng() % parts.size()]));
      } else if (what < 9) {
        marks.emplace_back(plan.mark(), plan.steps().size());
      } else if (!marks.empty()) {
        const std::size_t k = rng() % marks.size();
        plan.rollback(marks[k].first);
        for (auto it = placed.lower_bound(static_cast<int>(marks[k].second)); it != placed.end();) it = placed.erase(it);
        marks.resize(k);
      }
      // Ask for the fluent of every part, and of every variable part.
      std::vector<Term> asked;
      for (ConstId c : parts) asked.push_back(Term::constant(c));
      for (const PlanStep& s : plan.steps())
        for (const Term& t : s.args) asked.push_back(t);
      for (const Term& t : asked) {
        const Fluent f{held, {t}};
        std::vector<std::pair<int, int>> got;
        plan.visit_writers(f, [&](const PartialPlan::EffectAt& w) {
          got.emplace_back(w.step, w.effect);
          return true;
        });
        const Term object = b.resolve(t);
        std::set<std::pair<int, int>> seen;
        for (std::size_t k = 0; k < got.size(); ++k) {
          EXPECT_TRUE(seen.insert(got[k]).second) << "visited twice";
          if (k > 0) {
            const bool newer_first = got[k].first < got[k - 1].first;
            const bool in_order = got[k].first == got[k - 1].first && got[k].second > got[k - 1].second;
            EXPECT_TRUE(newer_first || in_order) << "out of order at " << k;
          }
          const auto [s, e] = got[k];
          EXPECT_EQ(plan.step(s).effects[static_cast<std::size_t>(e)].fluent.attr, held);
          const std::int64_t was = placed.at(s)[static_cast<std::size_t>(e)];
          EXPECT_TRUE(object.is_var() || was < 0 || was == std::int64_t{object.id}) << "an effect on another part";
        }
        for (int s = static_cast<int>(plan.steps().size()) - 1; s >= 0; --s) {
          const std::vector<Effect>& effects = plan.step(s).effects;
          for (std::size_t e = 0; e < effects.size(); ++e) {
            if (effects[e].fluent.attr != held) continue;
            const bool may = b.possibly_same(effects[e].fluent, f);
            const bool there = seen.count({s, static_cast<int>(e)}) != 0;
            if (may) EXPECT_TRUE(there) << "step " << s << " effect " << e << " may write it but was left out";
            visited += there ? 1 : 0;
            left_out += there ? 0 : 1;
          }
        }
      }
    }
  }
  EXPECT_GT(visited, 1000);
  EXPECT_GT(left_out, 1000);  // the index leaves effects out, not only the bindings
}

}  // namespace
}  // namespace aip::planner::detail
