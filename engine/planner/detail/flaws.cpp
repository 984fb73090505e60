// Flaw selection, and the dispatch of alternatives and repairs to the kinds of flaw.
#include "aip/planner/detail/flaws.hpp"

#include <optional>

namespace aip::planner::detail {

std::string_view to_string(Choice::Kind k) {
  switch (k) {
    case Choice::Kind::reuse: return "reuse";
    case Choice::Kind::initial: return "initial";
    case Choice::Kind::insert: return "insert";
    case Choice::Kind::demote: return "demote";
    case Choice::Kind::promote: return "promote";
    case Choice::Kind::separate: return "separate";
    case Choice::Kind::codesignate: return "codesignate";
    case Choice::Kind::white_knight: return "white knight";
    case Choice::Kind::bind: return "bind";
    case Choice::Kind::ends_first: return "end first";
    case Choice::Kind::disjunct: return "case";
    case Choice::Kind::insertions: return "insertions";
    case Choice::Kind::more: return "more";
  }
  return "?";
}

// Threats first (they only narrow), then binding constraints, then the open condition with
// the fewest ways to achieve it (least-cost flaw repair: a forced or impossible choice is
// made before any free one, so an early binding does not pick among objects blindly), the
// newest of equals, which finishes the work around one step before starting another.
// A threat that exists only because variables may still name the same object waits until
// the open conditions are worked on (delayed separable threats): their bindings usually
// make it moot, and resolving it early would order steps for a clash that never happens
// (`release(board-7)` put after `release(New?)` while New? could still be board-7).
Flaw Flaws::select() {
  const Bindings& b = plan_.bindings();
  std::optional<std::size_t> separable;
  const Pending& threats = plan_.pending_threats();
  for (std::size_t i = threats.next(0); i < plan_.threats().size(); i = threats.next(i + 1)) {
    const int e = plan_.threat_effect(plan_.threats()[i]);
    if (e < 0) {
      plan_.set_threat_done(i);  // no longer possible: orders and bindings only narrow
      continue;
    }
    const Threat& th = plan_.threats()[i];
    const Fluent& written = plan_.step(th.step).effects[static_cast<std::size_t>(e)].fluent;
    if (!b.necessarily_same(written, plan_.link(th.link).condition.fluent)) {
      if (!separable) separable = i;
      continue;
    }
    return {Flaw::Kind::threat, i};
  }
  std::optional<std::size_t> best;
  std::size_t best_count = ~std::size_t{0};
  const Pending& pending = plan_.pending_open();
  for (std::size_t i = pending.previous(plan_.open().size()); i < plan_.open().size(); i = pending.previous(i)) {
    const Open& o = plan_.open()[i];
    if (o.lit.binding && o.cases.empty()) return {Flaw::Kind::open, i};
    // A quantified condition's member is decided once the plain conditions are (which of its
    // cases is cheapest depends on the steps they bring), unless at most one of its cases can
    // hold with the step's other conditions: then it is forced, or a dead end, now.
    const std::size_t n = o.cases.empty() ? count_alternatives(i, best_count) : open_cases(o);
    if (n < best_count) {
      best = i, best_count = n;
      if (n == 0) break;
    }
  }
  if (best && best_count != deferred) return {Flaw::Kind::open, *best};
  if (separable) return {Flaw::Kind::threat, *separable};
  // Clashes once every condition that can be worked on is: the links and threat resolutions
  // decide most of them, and an order chosen before them is a guess.
  const Pending& clashes = plan_.pending_clashes();
  for (std::size_t i = clashes.next(0); i < plan_.clashes().size(); i = clashes.next(i + 1)) {
    if (plan_.clash_effects(plan_.clashes()[i]).first < 0) {
      plan_.set_clash_done(i);  // no longer possible
      continue;
    }
    return {Flaw::Kind::clash, i};
  }
  if (best) return {Flaw::Kind::open, *best};
  return {};
}

std::size_t Flaws::open_cases(const Open& o) const {
  std::size_t possible = 0;
  for (const std::vector<Literal>& c : o.cases) possible += contradicts(o.step, c) ? 0 : 1;
  return possible <= 1 ? possible : deferred - 1;
}

std::vector<Choice> Flaws::alternatives(const Flaw& f) {
  switch (f.kind) {
    case Flaw::Kind::open: return alternatives_open(f.index);
    case Flaw::Kind::threat: return alternatives_threat(plan_.threats()[f.index]);
    case Flaw::Kind::clash: return alternatives_clash(plan_.clashes()[f.index]);
    case Flaw::Kind::none: break;
  }
  return {};
}

bool Flaws::apply(const Flaw& f, const Choice& c) {
  switch (f.kind) {
    case Flaw::Kind::open: return apply_open(f.index, c);
    case Flaw::Kind::threat: return apply_threat(f.index, c);
    case Flaw::Kind::clash: return apply_clash(f.index, c);
    case Flaw::Kind::none: break;
  }
  return false;
}

}  // namespace aip::planner::detail
