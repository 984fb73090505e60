// The agent's constraints on one plan step, with the step's arguments bound.
#include "aip/translate/detail/step_constraints.hpp"

namespace aip::translate::detail {

using planner::ConstId;
using planner::Term;

std::vector<Term> bound_args(const planner::Plan& plan, const planner::PlanStep& s) {
  std::vector<Term> out;
  for (const Term& t : s.args) out.push_back(t.is_var() && t.id < plan.values.size() ? plan.values[t.id] : t);
  return out;
}

std::vector<StepConstraint> step_constraints(const model::Instance& agent, const model::Primitive* primitive,
                                             const std::vector<Term>& args) {
  std::vector<StepConstraint> out;
  for (const model::Characteristic* c : agent.linearization) {
    for (const model::Constraint& k : c->constraints) {
      if (k.primitive != primitive) continue;
      StepConstraint& sc = out.emplace_back();
      sc.constraint = &k;
      for (std::size_t p = 0; p < k.params.size() && p < args.size(); ++p) {
        if (!args[p].is_var()) sc.params[k.params[p]] = args[p].id;
      }
    }
  }
  return out;
}

std::optional<ConstId> path_root(planner::Domain& d, const model::Path& p, ConstId self, const StepConstraint& k) {
  switch (p.root.kind) {
    case model::Term::Kind::self: return self;
    case model::Term::Kind::object: return d.constants.object(p.root.object);
    case model::Term::Kind::value: return d.constants.intern(p.root.value);
    case model::Term::Kind::variable: {
      auto it = k.params.find(p.root.variable);
      if (it == k.params.end()) return std::nullopt;
      return it->second;
    }
  }
  return std::nullopt;
}

}  // namespace aip::translate::detail
