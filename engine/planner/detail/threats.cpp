// Threats (a step that could defeat a causal link) and clashes (two steps that could write
// different values to one fluent at one instant): the ways of resolving them (promotion,
// demotion, separation, codesignation, a white knight; ordering the ends), and applying one.
// Finding them is the partial plan's (partial_plan.cpp), which lists only the possible ones.
#include <algorithm>

#include "aip/planner/detail/flaws.hpp"
#include "aip/planner/relations.hpp"

namespace aip::planner::detail {

using relations::ends_before_end;

std::vector<Choice> Flaws::alternatives_threat(const Threat& th) {
  const Bindings& b = plan_.bindings();
  std::vector<Choice> out;
  const CausalLink& k = plan_.link(th.link);
  const Effect& x = plan_.step(th.step).effects[static_cast<std::size_t>(plan_.threat_effect(th))];
  // Promotion first: it keeps the threat after the consumer and the most parallelism.
  out.push_back(Choice{Choice::Kind::promote, 0, -1, {}, 0, nullptr, 0, {}, {}});
  if (k.producer != init_step) out.push_back(Choice{Choice::Kind::demote, 0, -1, {}, 0, nullptr, 0, {}, {}});
  for (std::size_t i = 0; i < x.fluent.args.size(); ++i) {
    if (!(b.resolve(x.fluent.args[i]) == b.resolve(k.condition.fluent.args[i]))) {
      out.push_back(Choice{Choice::Kind::separate, 0, -1, {}, 0, nullptr, 0, x.fluent.args[i], k.condition.fluent.args[i]});
    }
  }
  if (k.condition.op == Op::eq && b.possibly_equal(x.value, k.condition.value)) {
    out.push_back(Choice{Choice::Kind::codesignate, 0, -1, {}, 0, nullptr, 0, x.value, k.condition.value});
  }
  // Not against a link that already gives a condition a white knight reopened: two clobberers
  // undoing each other's work would otherwise call for white knights without end.
  if (!k.rescue) out.push_back(Choice{Choice::Kind::white_knight, 0, -1, {}, 0, nullptr, 0, {}, {}});
  return out;
}

bool Flaws::apply_threat(std::size_t i, const Choice& c) {
  const Threat th = plan_.threats()[i];
  plan_.set_threat_done(i);
  const CausalLink k = plan_.link(th.link);
  Bindings& b = plan_.bindings();
  std::vector<temporal::Edge> changed;
  Resolution r{Resolution::Kind::promotion, th.step, th.link};
  switch (c.kind) {
    case Choice::Kind::promote: plan_.constrain(th.step, k.consumer, plan_.protected_until(k.consumer), changed); break;
    case Choice::Kind::demote:
      r.kind = Resolution::Kind::demotion;
      plan_.constrain(th.step, k.producer, ends_before_end, changed);
      break;
    case Choice::Kind::separate:
      r.kind = Resolution::Kind::separation;
      if (!b.keep_apart(c.a, c.b)) return false;
      break;
    case Choice::Kind::codesignate:
      r.kind = Resolution::Kind::codesignation;
      if (!b.unify(c.a, c.b)) return false;
      break;
    case Choice::Kind::white_knight: {
      r.kind = Resolution::Kind::white_knight;
      plan_.deactivate_link(th.link);
      std::vector<int> after;
      for (const Open& o : plan_.open()) {
        if (o.step == k.consumer && o.done && o.lit.fluent == k.condition.fluent && o.lit.value == k.condition.value) after = o.after;
      }
      after.push_back(th.step);
      plan_.add_open(k.consumer, k.condition, is_precondition(k), std::move(after));
      break;
    }
    default: return false;
  }
  if (!plan_.propagate(changed)) return false;
  plan_.add_resolution(r);
  return true;
}

bool Flaws::is_precondition(const CausalLink& k) const {
  const PlanStep& c = plan_.step(k.consumer);
  return std::any_of(c.preconditions.begin(), c.preconditions.end(), [&](const Literal& l) {
    return l.fluent == k.condition.fluent && l.value == k.condition.value && l.op == k.condition.op;
  });
}

// Effects hold from a step's end, so only steps that may end together clash.
// Either ends first (the older step first: it was planned as the earlier), or the fluents
// are kept apart, or the values made one.
std::vector<Choice> Flaws::alternatives_clash(const Clash& c) const {
  const Bindings& b = plan_.bindings();
  std::vector<Choice> out;
  const auto [i, j] = plan_.clash_effects(c);
  const Effect& x = plan_.step(c.a).effects[static_cast<std::size_t>(i)];
  const Effect& y = plan_.step(c.b).effects[static_cast<std::size_t>(j)];
  Choice first{Choice::Kind::ends_first, 0, -1, {}, 0, nullptr, 0, {}, {}, c.a, c.b};
  out.push_back(first);
  std::swap(first.first, first.second);
  out.push_back(first);
  for (std::size_t k = 0; k < x.fluent.args.size(); ++k) {
    if (!(b.resolve(x.fluent.args[k]) == b.resolve(y.fluent.args[k]))) {
      out.push_back(Choice{Choice::Kind::separate, 0, -1, {}, 0, nullptr, 0, x.fluent.args[k], y.fluent.args[k], 0, 0});
    }
  }
  if (b.possibly_equal(x.value, y.value)) {
    out.push_back(Choice{Choice::Kind::codesignate, 0, -1, {}, 0, nullptr, 0, x.value, y.value, 0, 0});
  }
  return out;
}

bool Flaws::apply_clash(std::size_t i, const Choice& ch) {
  const Clash c = plan_.clashes()[i];
  const auto [ei, ej] = plan_.clash_effects(c);
  plan_.set_clash_done(i);
  Bindings& b = plan_.bindings();
  Interference r{Interference::Kind::ordered, c.a, c.b, ei, ej};
  std::vector<temporal::Edge> changed;
  switch (ch.kind) {
    case Choice::Kind::ends_first:
      plan_.constrain(ch.first, ch.second, ends_before_end, changed);
      if (ch.first != c.a) r.first = c.b, r.second = c.a, std::swap(r.first_effect, r.second_effect);
      break;
    case Choice::Kind::separate:
      r.kind = Interference::Kind::separation;
      if (!b.keep_apart(ch.a, ch.b)) return false;
      break;
    case Choice::Kind::codesignate:
      r.kind = Interference::Kind::codesignation;
      if (!b.unify(ch.a, ch.b)) return false;
      break;
    default: return false;
  }
  if (!plan_.propagate(changed)) return false;
  plan_.add_interference(r);
  return true;
}

}  // namespace aip::planner::detail
