// Quantified conditions for the planner: a `forall` compiled, for every object of its
// characteristic, to the ways it can hold for that object (its body, or its range failing).
#include "aip/planner/expansion.hpp"

namespace aip::planner {

namespace {

Op negated(Op op) {
  switch (op) {
    case Op::eq: return Op::ne;
    case Op::ne: return Op::eq;
    case Op::lt: return Op::ge;
    case Op::le: return Op::gt;
    case Op::gt: return Op::le;
    case Op::ge: return Op::lt;
  }
  return Op::ne;
}

// A compiled condition is its reads (`attr(t) = v`, a derived variable v), in order, then its
// comparison, last. It fails exactly when one of its reads gives nil (a path through nothing
// has no value) or when every read succeeds and the comparison is false; each is one case.
void failures(const std::vector<Literal>& compiled, const ConstId nil, std::vector<std::vector<Literal>>& into) {
  if (compiled.empty()) return;
  for (std::size_t r = 0; r + 1 < compiled.size(); ++r) {
    std::vector<Literal> c(compiled.begin(), compiled.begin() + static_cast<std::ptrdiff_t>(r + 1));
    c.back().value = Term::constant(nil);
    into.push_back(std::move(c));
  }
  std::vector<Literal> c = compiled;
  c.back().op = negated(c.back().op);
  into.push_back(std::move(c));
}

}  // namespace

Quantified compile_forall(Domain& d, VarSpace& vars, const std::map<std::string, Term>& names, std::optional<Term> self,
                          const model::Forall& f) {
  Quantified q;
  q.origin = &f;
  q.self = self;
  for (const auto& [name, term] : names) q.outer.emplace_back(name, term);
  if (!f.over) return q;
  const ConstId nil = d.constants.nil();
  const Term none = self ? *self : Term{};
  for (const model::Instance& inst : d.model.instances) {
    if (!inst.has(f.over)) continue;
    QuantifiedMember m;
    m.object = &inst;
    std::map<std::string, Term> scope = names;
    scope[f.var] = Term::constant(d.constants.object(&inst));
    m.cases.push_back(compile_conditions(d, vars, scope, f.body, none));
    for (const model::Condition& r : f.range) {
      std::map<std::string, Term> again = scope;
      failures(compile_condition(d, vars, again, r, none), nil, m.cases);
    }
    q.members.push_back(std::move(m));
  }
  return q;
}

}  // namespace aip::planner
