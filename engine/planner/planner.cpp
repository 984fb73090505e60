// The planner's entry point and the plan's printing and grounding. The search itself is in
// detail/: a partial plan refined in place and journalled (partial_plan, bindings), the
// operator library (library), the flaws and their repairs (flaws, open_conditions, threats),
// and the loop with backjumping (search, backjump, search_text).
#include "aip/planner/planner.hpp"

#include "aip/planner/detail/search.hpp"

namespace aip::planner {

std::string_view to_string(Resolution::Kind k) {
  switch (k) {
    case Resolution::Kind::demotion: return "demotion";
    case Resolution::Kind::promotion: return "promotion";
    case Resolution::Kind::separation: return "separation";
    case Resolution::Kind::codesignation: return "codesignation";
    case Resolution::Kind::white_knight: return "white knight";
  }
  return "?";
}

std::string_view to_string(Interference::Kind k) {
  switch (k) {
    case Interference::Kind::ordered: return "ordered";
    case Interference::Kind::separation: return "separation";
    case Interference::Kind::codesignation: return "codesignation";
  }
  return "?";
}

PlanResult make_plan(Domain& d, const World& world, const PlannerOptions& options) {
  return detail::Search(d, world, options).run();
}

PlanResult make_plan(Domain& d, const World& world, const PlannerLimits& limits) {
  return make_plan(d, world, PlannerOptions{limits, nullptr});
}

Term bound(const Plan& p, Term t) { return t.is_var() && t.id < p.values.size() ? p.values[t.id] : t; }

namespace {

Fluent bound(const Plan& p, Fluent f) {
  for (Term& t : f.args) t = bound(p, t);
  return f;
}

}  // namespace

std::string to_string(const Domain& d, const Plan& p, const Term& t) { return to_string(d, p.vars, bound(p, t)); }

std::string to_string(const Domain& d, const Plan& p, const Literal& l) {
  Literal b = l;
  b.fluent = bound(p, b.fluent);
  b.value = bound(p, b.value);
  return to_string(d, p.vars, b);
}

std::string to_string(const Domain& d, const Plan& p, const Effect& e) {
  Effect b = e;
  b.fluent = bound(p, b.fluent);
  b.value = bound(p, b.value);
  return to_string(d, p.vars, b);
}

std::string call_text(const Domain& d, const Plan& p, const PlanStep& s) {
  std::string out = s.task ? s.task->name : s.primitive ? s.primitive->name : s.name;
  out += "(";
  for (std::size_t i = 0; i < s.args.size(); ++i) out += (i ? ", " : "") + to_string(d, p, s.args[i]);
  return out + ")";
}

GroundPlan ground(const Domain& d, const Plan& p, std::vector<GroundCondition>* goals) {
  auto condition = [&](const Literal& l) {
    GroundCondition c;
    c.fluent = bound(p, l.fluent);
    c.op = l.op;
    c.value = bound(p, l.value).id;
    c.binding = l.binding;
    if (l.binding) c.lhs = bound(p, l.fluent.args.at(0)).id;
    c.text = to_string(d, p, l);
    return c;
  };
  auto quantified = [&](const Quantified& q) {
    GroundForall f;
    f.forall = q.origin;
    for (const auto& [name, t] : q.outer) {
      const Term b = bound(p, t);
      if (!b.is_var()) f.names[name] = b.id;
    }
    if (q.self) {
      const Term b = bound(p, *q.self);
      if (!b.is_var()) f.self = b.id;
    }
    f.text = q.origin ? model::to_string(*q.origin) : std::string("forall");
    return f;
  };
  GroundPlan g;
  g.network = p.network;
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const PlanStep& s = p.steps[i];
    GroundStep gs;
    gs.name = i < 2 ? s.name : s.name + " " + call_text(d, p, s);
    gs.maintained = s.primitive != nullptr;
    if (i != 1) {  // the goal's conditions are checked at the end, after every effect
      for (const Literal& l : s.subgoals) gs.conditions.push_back(condition(l));
      for (const Literal& l : s.preconditions) gs.conditions.push_back(condition(l));
      for (const Quantified& q : s.quantified) gs.quantified.push_back(quantified(q));
    }
    for (const Effect& x : s.effects) gs.effects.emplace_back(bound(p, x.fluent), bound(p, x.value).id);
    g.steps.push_back(std::move(gs));
  }
  if (goals) {
    for (const Literal& l : p.steps.at(1).subgoals) goals->push_back(condition(l));
  }
  for (const Quantified& q : p.steps.at(1).quantified) g.goal_quantified.push_back(quantified(q));
  return g;
}

}  // namespace aip::planner
