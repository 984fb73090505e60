// A plan of an exported task back in .aip terms: each step's variables bound from its PDDL
// arguments, its conditions and effects ground as the checker takes them, all in one order.
#include <fmt/format.h>

#include "aip/pddl/export.hpp"

namespace aip::pddl {

namespace {

using planner::ConstId;
using planner::Term;

// Binds terms of one scope; false (with `error`) on a variable the step left unbound.
struct Binder {
  const std::vector<std::optional<ConstId>>& values;
  std::string& error;

  std::optional<ConstId> operator()(const Term& t) const {
    if (!t.is_var()) return t.id;
    if (t.id < values.size() && values[t.id]) return values[t.id];
    error = fmt::format("variable {} is not bound by the step", t.id);
    return std::nullopt;
  }

  std::optional<planner::Fluent> fluent(const planner::Fluent& f) const {
    planner::Fluent g{f.attr, {}};
    for (const Term& t : f.args) {
      auto c = (*this)(t);
      if (!c) return std::nullopt;
      g.args.push_back(Term::constant(*c));
    }
    return g;
  }

  std::optional<planner::GroundCondition> condition(const planner::Domain& d, const planner::VarSpace& vs,
                                                    const planner::Literal& l) const {
    auto f = fluent(l.fluent);
    auto v = (*this)(l.value);
    if (!f || !v) return std::nullopt;
    planner::GroundCondition c;
    c.fluent = *f;
    c.op = l.op;
    c.value = *v;
    c.binding = l.binding;
    if (l.binding) c.lhs = f->args.at(0).id;
    c.text = planner::to_string(d, vs, l);
    return c;
  }
};

}  // namespace

std::optional<planner::GroundPlan> map_back(const planner::Domain& d, const planner::World& world, const Exported& e,
                                            const std::vector<PlanStep>& plan,
                                            std::vector<planner::GroundCondition>& goals, std::string& error) {
  planner::GroundPlan g;
  bool goal_bound = false;
  for (const PlanStep& step : plan) {
    const ExportedAction* a = nullptr;
    for (const ExportedAction& x : e.actions) {
      if (x.name == step.action) a = &x;
    }
    if (a == nullptr || a->params.size() != step.args.size()) {
      error = fmt::format("'{}' is not an exported action with {} arguments", step.action, step.args.size());
      return std::nullopt;
    }
    const std::size_t nvars = a->primitive != nullptr ? a->expansion.vars.vars.size() : world.vars.vars.size();
    std::vector<std::optional<ConstId>> values(nvars);
    for (std::size_t i = 0; i < step.args.size(); ++i) {
      auto c = e.constants.find(step.args[i]);
      if (c == e.constants.end() && step.args[i] != "aip-none") {
        error = fmt::format("'{}' is not an exported constant", step.args[i]);
        return std::nullopt;
      }
      if (a->params[i] && c != e.constants.end()) values[*a->params[i]] = c->second;
    }
    Binder bind{values, error};
    if (a->primitive == nullptr) {  // the goal action: its arguments bind the goal's variables
      for (const planner::Literal& l : world.goals) {
        auto c = bind.condition(d, world.vars, l);
        if (!c) return std::nullopt;
        goals.push_back(*c);
      }
      goal_bound = true;
      continue;
    }
    const planner::ExpansionNode& n = a->expansion.nodes[0];
    planner::GroundStep s;
    s.name = "(" + step.action;
    for (const std::string& arg : step.args) s.name += " " + arg;
    s.name += ")";
    s.maintained = true;
    for (const auto* list : {&n.subgoals, &n.preconditions}) {
      for (const planner::Literal& l : *list) {
        auto c = bind.condition(d, a->expansion.vars, l);
        if (!c) return std::nullopt;
        s.conditions.push_back(*c);
      }
    }
    for (const planner::Effect& x : n.effects) {
      auto f = bind.fluent(x.fluent);
      auto v = bind(x.value);
      if (!f || !v) return std::nullopt;
      s.effects.emplace_back(*f, *v);
    }
    g.steps.push_back(std::move(s));
  }
  if (!goal_bound) {
    std::vector<std::optional<ConstId>> none;
    Binder bind{none, error};
    for (const planner::Literal& l : world.goals) {
      auto c = bind.condition(d, world.vars, l);
      if (!c) return std::nullopt;
      goals.push_back(*c);
    }
  }
  g.network = temporal::Network(g.steps.size());
  for (std::size_t i = 0; i < g.steps.size(); ++i) {
    for (std::size_t j = i + 1; j < g.steps.size(); ++j) {
      g.network.set(static_cast<temporal::NodeId>(i), static_cast<temporal::NodeId>(j), temporal::Base::before);
    }
  }
  return g;
}

}  // namespace aip::pddl
