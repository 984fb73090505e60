// Physical validation of one agent against a plan's objects.
#include "aip/translate/physical.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <set>

#include <fmt/format.h>

namespace aip::translate {

using planner::ConstId;
using planner::Literal;
using planner::Term;

namespace {

// The attributes some constraint's effect writes: conditions on them are functional.
std::set<std::string> written_attributes(const model::Model& m) {
  std::set<std::string> out;
  for (const model::Characteristic& c : m.characteristics) {
    for (const model::Constraint& k : c.constraints) {
      for (const auto* block : {&k.conditions.main_effects, &k.conditions.side_effects}) {
        for (const model::Condition& e : *block) {
          if (!e.lhs.attrs.empty()) out.insert(e.lhs.attrs.back());
        }
      }
    }
  }
  return out;
}

bool reads_written(const model::Path& p, const std::set<std::string>& written) {
  return std::any_of(p.attrs.begin(), p.attrs.end(), [&](const std::string& a) { return written.count(a) > 0; });
}

// The object a path starts from, when it is one (for the rejection's note).
const model::Instance* root_object(const planner::Domain& d, const model::Path& p, const std::map<std::string, Term>& names) {
  if (p.root.kind == model::Term::Kind::object) return p.root.object;
  if (p.root.kind != model::Term::Kind::variable) return nullptr;
  auto it = names.find(p.root.variable);
  if (it == names.end() || it->second.is_var()) return nullptr;
  const model::Value& v = d.constants.value(it->second.id);
  return v.kind == model::Value::Kind::object ? v.object : nullptr;
}

// `pump-27.mass`: the path with its root as bound.
std::string bound_path(const planner::Domain& d, const model::Path& p, const std::map<std::string, Term>& names) {
  std::string root;
  if (const model::Instance* x = root_object(d, p, names)) root = x->name;
  else if (p.root.kind == model::Term::Kind::self) root = d.constants.value(names.at("self").id).object->name;
  else return model::to_string(p);
  for (const std::string& a : p.attrs) root += "." + a;
  return root;
}

// A property's value before the plan: the world's initial state, or (for the agent, which the
// planner's world leaves out) the instance's own values.
std::optional<ConstId> initial_value(planner::Domain& d, const planner::World& world, const planner::Fluent& f) {
  if (auto v = world.initial.get(f)) return v;
  if (f.args.size() != 1) return std::nullopt;
  const model::Value& x = d.constants.value(f.args[0].id);
  if (x.kind != model::Value::Kind::object || !x.object) return std::nullopt;
  auto it = x.object->values.find(d.symbols.name(f.attr));
  if (it == x.object->values.end() || it->second.kind == model::Value::Kind::unknown) return std::nullopt;
  return d.constants.intern(it->second);
}

}  // namespace

std::vector<Rejection> physical_rejections(planner::Domain& d, const planner::World& world, const planner::Plan& plan,
                                           const model::Instance& agent) {
  std::vector<Rejection> out;
  const std::set<std::string> written = written_attributes(d.model);
  const ConstId self = d.constants.object(&agent);
  for (std::size_t i = 2; i < plan.steps.size(); ++i) {
    const planner::PlanStep& s = plan.steps[i];
    if (!s.primitive) continue;
    const std::string call = planner::call_text(d, plan, s);
    if (std::find(agent.can.begin(), agent.can.end(), s.primitive) == agent.can.end()) {
      out.push_back({static_cast<int>(i), fmt::format("{} cannot {}: it does not perform {}", agent.name, call, s.primitive->name),
                     nullptr, nullptr});
      continue;
    }
    std::vector<Term> args;
    for (const Term& t : s.args) args.push_back(t.is_var() && t.id < plan.values.size() ? plan.values[t.id] : t);
    for (const model::Characteristic* c : agent.linearization) {
      for (const model::Constraint& k : c->constraints) {
        if (k.primitive != s.primitive) continue;
        std::map<std::string, Term> names{{"self", Term::constant(self)}};
        for (std::size_t p = 0; p < k.params.size() && p < args.size(); ++p) names[k.params[p]] = args[p];
        for (const model::Condition& cond : k.conditions.preconditions) {
          if (reads_written(cond.lhs, written) || reads_written(cond.rhs, written)) continue;  // functional
          planner::VarSpace vars;
          std::map<std::string, Term> scope = names;
          std::vector<Literal> lits = planner::compile_conditions(d, vars, scope, {cond}, Term::constant(self));
          // Reads come first: evaluate them on the initial state (these properties never
          // change), then the comparison.
          std::vector<std::optional<ConstId>> value(vars.vars.size());
          auto val = [&](Term t) -> std::optional<ConstId> { return t.is_var() ? value[t.id] : std::optional<ConstId>(t.id); };
          bool unknown = false, holds = true;
          std::string shown;
          for (const Literal& l : lits) {
            if (l.binding) {
              auto a = val(l.fluent.args.at(0)), b = val(l.value);
              if (!a || !b) { unknown = true; break; }
              holds = planner::satisfies(d.constants, *a, l.op, *b);
              shown = fmt::format("{} = {}, {} = {}", bound_path(d, cond.lhs, names), model::to_string(d.constants.value(*a)),
                                  bound_path(d, cond.rhs, names), model::to_string(d.constants.value(*b)));
              continue;
            }
            planner::Fluent f = l.fluent;
            bool ground = true;
            for (Term& t : f.args) {
              if (auto v = val(t)) t = Term::constant(*v);
              else ground = false;
            }
            const std::optional<ConstId> got = ground ? initial_value(d, world, f) : std::nullopt;
            if (!got) { unknown = true; break; }
            if (l.value.is_var() && !value[l.value.id]) {
              value[l.value.id] = *got;  // a read
              continue;
            }
            const std::optional<ConstId> want = val(l.value);
            if (!want) { unknown = true; break; }
            holds = planner::satisfies(d.constants, *got, l.op, *want);
            shown = fmt::format("{} = {}", bound_path(d, cond.lhs, names), model::to_string(d.constants.value(*got)));
            if (!cond.rhs.attrs.empty()) {
              shown += fmt::format(", {} = {}", bound_path(d, cond.rhs, names), model::to_string(d.constants.value(*want)));
            }
          }
          if (unknown || holds) continue;  // an unknown value is the object model's gap, not a rejection
          out.push_back({static_cast<int>(i),
                         fmt::format("{} cannot {}: {} fails ({})", agent.name, call, model::to_string(cond), shown),
                         &cond, root_object(d, cond.lhs, names)});
        }
      }
    }
  }
  return out;
}

}  // namespace aip::translate
