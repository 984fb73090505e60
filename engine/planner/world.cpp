// Making a problem's world: its objects, the initial state and the goal as literals.
#include "aip/planner/world.hpp"

#include <fmt/format.h>

namespace aip::planner {

bool has_characteristic(const Domain& d, ConstId object, const model::Characteristic* c) {
  if (!c) return true;
  const model::Value& v = d.constants.value(object);
  return v.kind == model::Value::Kind::object && v.object && v.object->has(c);
}

std::optional<ConstId> path_value(Domain& d, const State& state, ConstId root, const std::vector<std::string>& attrs) {
  ConstId at = root;
  for (const std::string& attr : attrs) {
    std::optional<ConstId> next = state.get(Fluent{d.symbols.intern(attr), {Term::constant(at)}});
    if (!next) return std::nullopt;
    at = *next;
  }
  return at;
}

namespace {

// The value of a ground path in `state`: nullopt where some step of it is unknown.
std::optional<ConstId> evaluate(Domain& d, const State& state, const model::Path& p) {
  switch (p.root.kind) {
    case model::Term::Kind::object: return path_value(d, state, d.constants.object(p.root.object), p.attrs);
    case model::Term::Kind::value: return path_value(d, state, d.constants.intern(p.root.value), p.attrs);
    default: return std::nullopt;  // variables and self have no value in a world
  }
}

}  // namespace

World make_world(Domain& d, const model::Problem& problem, std::vector<std::string>* unresolved) {
  World w;
  w.problem = &problem;
  for (const model::Instance& inst : d.model.instances) {
    if (!inst.problem.empty() && inst.problem != problem.name) continue;
    w.objects.push_back(&inst);
    const ConstId self = d.constants.object(&inst);
    for (const auto& [attr, value] : inst.values) {
      if (value.kind == model::Value::Kind::unknown) continue;
      w.initial.set(Fluent{d.symbols.intern(attr), {Term::constant(self)}}, d.constants.intern(value));
    }
  }
  // init assigns, in order, over the defaults and the instances' values; a chain on its left is
  // read in the state as it stands.
  for (const model::Condition& c : problem.init) {
    if (c.lhs.attrs.empty()) continue;
    model::Path owner{c.lhs.root, {c.lhs.attrs.begin(), c.lhs.attrs.end() - 1}, c.lhs.where};
    std::optional<ConstId> object = evaluate(d, w.initial, owner);
    std::optional<ConstId> value = evaluate(d, w.initial, c.rhs);
    if (!object || !value) {
      if (unresolved) unresolved->push_back(model::to_string(c));
      continue;
    }
    w.initial.set(Fluent{d.symbols.intern(c.lhs.attrs.back()), {Term::constant(*object)}}, *value);
  }
  std::map<std::string, Term> names;
  w.goals = compile_conditions(d, w.vars, names, problem.goal);
  for (const model::Forall& f : problem.goal_foralls) w.goal_quantified.push_back(compile_forall(d, w.vars, names, std::nullopt, f));
  if (problem.perform) w.perform = &*problem.perform;
  return w;
}

}  // namespace aip::planner
