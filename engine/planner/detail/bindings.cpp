// The codesignation store: union-find over the plan's variables, values, restrictions and
// separations, journalled for backtracking.
#include "aip/planner/detail/bindings.hpp"

#include <algorithm>

#include "aip/planner/world.hpp"

namespace aip::planner::detail {

void Bindings::reset(const VarSpace& vars) {
  vars_ = vars;
  parent_.resize(vars_.vars.size());
  for (std::size_t v = 0; v < parent_.size(); ++v) parent_[v] = static_cast<VarId>(v);
  value_.assign(vars_.vars.size(), std::nullopt);
  restriction_.resize(vars_.vars.size());
  for (std::size_t v = 0; v < vars_.vars.size(); ++v) restriction_[v] = vars_.vars[v].restriction;
  neq_.clear();
  journal_.clear();
  ++changes_;
}

VarId Bindings::fresh(const VarInfo& info) {
  vars_.vars.push_back(info);
  const auto v = static_cast<VarId>(parent_.size());
  parent_.push_back(v);
  value_.push_back(std::nullopt);
  restriction_.push_back(info.restriction);
  return v;
}

VarId Bindings::root(VarId v) const {
  while (parent_[v] != v) v = parent_[v];
  return v;
}

Term Bindings::resolve(Term t) const {
  if (!t.is_var()) return t;
  const VarId r = root(t.id);
  return value_[r] ? Term::constant(*value_[r]) : Term::var(r);
}

bool Bindings::violates_neq() const {
  return std::any_of(neq_.begin(), neq_.end(), [&](const auto& p) { return resolve(p.first) == resolve(p.second); });
}

bool Bindings::unify(Term a, Term b) {
  a = resolve(a), b = resolve(b);
  if (a == b) return true;
  if (!a.is_var() && !b.is_var()) return false;
  if (!a.is_var()) std::swap(a, b);  // a is a variable
  ++changes_;
  if (!b.is_var()) {
    if (!has_characteristic(d_, b.id, restriction_[a.id]) && restriction_[a.id]) return false;
    journal_.push_back({Undo::value, a.id, 0, value_[a.id], nullptr});
    value_[a.id] = b.id;
  } else {
    const model::Characteristic* ra = restriction_[a.id];
    const model::Characteristic* rb = restriction_[b.id];
    journal_.push_back({Undo::parent, a.id, parent_[a.id], {}, nullptr});
    parent_[a.id] = b.id;
    if (ra && (!rb || ra->derives_from(rb))) {
      journal_.push_back({Undo::restriction, b.id, 0, {}, rb});
      restriction_[b.id] = ra;
    }
  }
  return !violates_neq();
}

bool Bindings::unify_fluents(const Fluent& a, const Fluent& b) {
  if (a.attr != b.attr || a.args.size() != b.args.size()) return false;
  for (std::size_t i = 0; i < a.args.size(); ++i) {
    if (!unify(a.args[i], b.args[i])) return false;
  }
  return true;
}

bool Bindings::keep_apart(Term a, Term b) {
  if (resolve(a) == resolve(b)) return false;
  neq_.emplace_back(a, b);
  ++changes_;
  return true;
}

bool Bindings::establish_value(Term v, Op op, Term want) {
  if (op == Op::eq) return unify(v, want);
  return necessarily_satisfies(v, op, want);
}

bool Bindings::possibly_equal(Term a, Term b) const {
  a = resolve(a), b = resolve(b);
  if (a == b) return true;
  if (!a.is_var() && !b.is_var()) return false;
  if (!a.is_var()) std::swap(a, b);
  if (!b.is_var() && restriction_[a.id] && !has_characteristic(d_, b.id, restriction_[a.id])) return false;
  return std::none_of(neq_.begin(), neq_.end(), [&](const auto& p) {
    Term x = resolve(p.first), y = resolve(p.second);
    return (x == a && y == b) || (x == b && y == a);
  });
}

bool Bindings::possibly_same(const Fluent& f, const Fluent& g) const {
  if (f.attr != g.attr || f.args.size() != g.args.size()) return false;
  for (std::size_t i = 0; i < f.args.size(); ++i) {
    if (!possibly_equal(f.args[i], g.args[i])) return false;
  }
  return true;
}

bool Bindings::necessarily_same(const Fluent& f, const Fluent& g) const {
  if (f.attr != g.attr || f.args.size() != g.args.size()) return false;
  for (std::size_t i = 0; i < f.args.size(); ++i) {
    if (!(resolve(f.args[i]) == resolve(g.args[i]))) return false;
  }
  return true;
}

bool Bindings::possibly_satisfies(Term v, Op op, Term want) const {
  return op == Op::eq ? possibly_equal(v, want) : necessarily_satisfies(v, op, want);
}

bool Bindings::necessarily_satisfies(Term v, Op op, Term want) const {
  v = resolve(v), want = resolve(want);
  if (op == Op::eq) return v == want;
  return !v.is_var() && !want.is_var() && satisfies(d_.constants, v.id, op, want.id);
}

void Bindings::rollback(const Mark& m) {
  if (journal_.size() > m.journal || neq_.size() > m.neq || vars_.vars.size() > m.vars) ++changes_;
  while (journal_.size() > m.journal) {
    const Entry& e = journal_.back();
    switch (e.kind) {
      case Undo::parent: parent_[e.index] = e.old; break;
      case Undo::value: value_[e.index] = e.old_value; break;
      case Undo::restriction: restriction_[e.index] = e.old_restriction; break;
    }
    journal_.pop_back();
  }
  neq_.resize(m.neq);
  vars_.vars.resize(m.vars);
  parent_.resize(m.vars);
  value_.resize(m.vars);
  restriction_.resize(m.vars);
}

void Bindings::chain(VarId v, std::set<VarId>& into) const {
  while (parent_[v] != v) into.insert(v), v = parent_[v];
  into.insert(v);
}

}  // namespace aip::planner::detail
