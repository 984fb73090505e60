// Explaining a dead end by the choices that caused it.
#include "aip/planner/detail/backjump.hpp"

namespace aip::planner::detail {

std::optional<Conflicts> explain_dead_end(const std::vector<Frame>& stack, const PartialPlan& plan, const Library& library,
                                          std::size_t i) {
  const Open& o = plan.open()[i];
  const Bindings& b = plan.bindings();
  if (!o.cases.empty() || o.lit.binding || library.may_be_written(o.lit, b)) return std::nullopt;
  Conflicts c;
  if (auto f = owner(stack, [](const PartialPlan::Mark& m) { return m.open; }, i)) c.add(*f);
  std::set<VarId> chain;
  std::vector<Term> roots;
  auto walk = [&](Term t) {
    if (!t.is_var()) return;
    b.chain(t.id, chain);
    roots.push_back(b.resolve(t));
  };
  for (const Term& t : o.lit.fluent.args) walk(t);
  walk(o.lit.value);
  if (chain.empty() || stack.empty()) return c;
  const Bindings::Mark now = b.mark();
  for (std::size_t j = stack.front().mark.bindings.journal; j < now.journal; ++j) {
    if (chain.count(b.changed(j))) {
      if (auto f = owner(stack, [](const PartialPlan::Mark& m) { return m.bindings.journal; }, j)) c.add(*f);
    }
  }
  const auto& neq = b.separations();
  for (std::size_t j = stack.front().mark.bindings.neq; j < neq.size(); ++j) {
    const Term x = b.resolve(neq[j].first), y = b.resolve(neq[j].second);
    if (std::any_of(roots.begin(), roots.end(), [&](const Term& r) { return r == x || r == y; })) {
      if (auto f = owner(stack, [](const PartialPlan::Mark& m) { return m.bindings.neq; }, j)) c.add(*f);
    }
  }
  return c;
}

}  // namespace aip::planner::detail
