// The refinements of a partial plan: each copies the plan and repairs one flaw, recording the
// threats the repair creates (a new step against every link, a new link against every step).
#include "aip/pocl/detail/plan.hpp"

namespace aip::pocl::detail {

Refiner::Refiner(const statespace::GroundTask& task)
    : task_(task), achievers_(achievers(task)), initially_(task.atoms.size(), false) {
  for (AtomId p : task.init) initially_[p] = true;
}

PartialPlan Refiner::initial() const {
  PartialPlan p;
  p.actions.assign(2, 0);
  p.order.grow();
  p.order.grow();
  p.order.add(start_step, end_step);
  for (AtomId g : task_.goal) p.open.push_back({end_step, g, false});
  for (AtomId g : task_.goal_not) p.open.push_back({end_step, g, true});
  return p;
}

bool Refiner::supports(const PartialPlan& p, StepId s, const OpenCondition& c) const {
  if (s == end_step) return false;
  if (s == start_step) return initially_[c.atom] != c.negated;
  const statespace::GroundAction& a = task_.actions[p.actions[s]];
  return c.negated ? deletes(a, c.atom) : adds(a, c.atom);
}

bool Refiner::clobbers(const PartialPlan& p, StepId s, const Link& l) const {
  if (s == start_step || s == end_step) return false;
  const statespace::GroundAction& a = task_.actions[p.actions[s]];
  return l.negated ? adds(a, l.atom) : deletes(a, l.atom);
}

bool Refiner::threatens(const PartialPlan& p, StepId s, const Link& l) const {
  return s != l.from && s != l.to && !p.order.before(s, l.from) && !p.order.before(l.to, s) && clobbers(p, s, l);
}

bool Refiner::live(const PartialPlan& p, const Threat& t) const {
  const Link& l = p.links[t.link];
  return !p.order.before(t.step, l.from) && !p.order.before(l.to, t.step);
}

void Refiner::link(PartialPlan& p, StepId from, const OpenCondition& c) const {
  const Link l{from, c.step, c.atom, c.negated};
  p.order.add(from, c.step);
  const auto index = static_cast<std::uint32_t>(p.links.size());
  p.links.push_back(l);
  for (StepId s = 2; s < p.actions.size(); ++s) {
    if (threatens(p, s, l)) p.threats.push_back({index, s});
  }
}

StepId Refiner::add_step(PartialPlan& p, ActionId a) const {
  const auto s = static_cast<StepId>(p.actions.size());
  p.actions.push_back(a);
  p.order.grow();
  p.order.add(start_step, s);
  p.order.add(s, end_step);
  for (AtomId q : task_.actions[a].pre) p.open.push_back({s, q, false});
  for (AtomId q : task_.actions[a].pre_not) p.open.push_back({s, q, true});
  for (std::uint32_t i = 0; i < p.links.size(); ++i) {
    if (threatens(p, s, p.links[i])) p.threats.push_back({i, s});
  }
  return s;
}

void Refiner::resolve(const PartialPlan& p, const Threat& t, std::vector<PartialPlan>& out) const {
  const Link& l = p.links[t.link];
  // Demotion (before the producer), then promotion (after the consumer); Order::add refuses a
  // cycle, and nothing goes before the start or after the end.
  for (auto [a, b] : {std::pair{t.step, l.from}, std::pair{l.to, t.step}}) {
    if (!p.order.may_precede(a, b)) continue;
    PartialPlan q = p;
    q.order.add(a, b);
    out.push_back(std::move(q));
  }
}

std::size_t Refiner::reusable(const PartialPlan& p, const OpenCondition& c) const {
  std::size_t n = 0;
  for (StepId s = 0; s < p.actions.size(); ++s) {
    if (s != end_step && p.order.may_precede(s, c.step) && supports(p, s, c)) ++n;
  }
  return n;
}

void Refiner::support(const PartialPlan& p, std::size_t i, std::vector<PartialPlan>& out) const {
  const OpenCondition c = p.open[i];
  auto without = [&] {
    PartialPlan q = p;
    q.open.erase(q.open.begin() + static_cast<std::ptrdiff_t>(i));
    return q;
  };
  for (StepId s = 0; s < p.actions.size(); ++s) {
    if (s == end_step || !p.order.may_precede(s, c.step) || !supports(p, s, c)) continue;
    PartialPlan q = without();
    link(q, s, c);
    out.push_back(std::move(q));
  }
  for (ActionId a : achievers_of(c.atom, c.negated)) {
    PartialPlan q = without();
    const StepId s = add_step(q, a);
    link(q, s, c);
    out.push_back(std::move(q));
  }
}

}  // namespace aip::pocl::detail
