// The validator: a set of ground atoms, changed step by step; its own small code path, so that
// a fault of grounding or search cannot hide behind the same fault here.
#include "aip/pddl/validate.hpp"

#include <algorithm>
#include <set>

#include <fmt/format.h>

namespace aip::pddl {

namespace {

using AtomKey = std::vector<std::uint32_t>;  // predicate, then arguments

AtomKey key_of(const planner::Fluent& f) {
  AtomKey k{f.attr};
  for (const planner::Term& t : f.args) k.push_back(t.id);
  return k;
}

bool holds(const Task& task, const std::set<AtomKey>& state, const planner::Literal& l) {
  if (l.binding) return planner::satisfies(task.constants, l.fluent.args[0].id, l.op, l.value.id);
  const bool present = state.count(key_of(l.fluent)) != 0;
  return l.value.id == task.yes ? present : !present;
}

const Schema* find_schema(const Task& task, const std::string& name) {
  for (const Schema& s : task.schemas) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

std::string step_text(const PlanStep& step) {
  std::string out = "(" + step.action;
  for (const std::string& a : step.args) out += " " + a;
  return out + ")";
}

// The step's arguments as objects of the parameters' types; nullopt after reporting.
std::optional<std::vector<ConstId>> arguments(const Task& task, const Schema& s, const PlanStep& step, std::size_t n,
                                              diag::DiagnosticEngine& diags) {
  if (step.args.size() != s.params.size()) {
    diags.report(diag::DiagId::pddl_plan_arity, step.where, n, s.name, s.params.size(), step.args.size());
    return std::nullopt;
  }
  std::vector<ConstId> args;
  for (std::size_t i = 0; i < step.args.size(); ++i) {
    auto c = task.object(step.args[i]);
    if (!c) {
      diags.report(diag::DiagId::pddl_plan_unknown_object, step.where, n, step.args[i]);
      return std::nullopt;
    }
    const auto& domain = s.params[i].domain;
    if (std::find(domain.begin(), domain.end(), *c) == domain.end()) {
      diags.report(diag::DiagId::pddl_plan_wrong_type, step.where, n, step.args[i], s.params[i].name, s.name);
      return std::nullopt;
    }
    args.push_back(*c);
  }
  return args;
}

}  // namespace

bool validate(const Task& task, const std::vector<PlanStep>& plan, diag::SourceRange plan_end,
              diag::DiagnosticEngine& diags) {
  std::set<AtomKey> state;
  for (const planner::Fluent& f : task.init) state.insert(key_of(f));
  for (std::size_t n = 1; n <= plan.size(); ++n) {
    const PlanStep& step = plan[n - 1];
    const Schema* s = find_schema(task, step.action);
    if (s == nullptr) {
      diags.report(diag::DiagId::pddl_plan_unknown_action, step.where, n, step.action);
      return false;
    }
    auto args = arguments(task, *s, step, n, diags);
    if (!args) return false;
    for (std::size_t i = 0; i < s->precondition.size(); ++i) {
      planner::Literal g = task.ground(s->precondition[i], *args);
      if (holds(task, state, g)) continue;
      diags.report(diag::DiagId::pddl_plan_precondition, step.where, n, step_text(step), task.to_string(g))
          .note(diag::DiagId::note_pddl_precondition, s->pre_where[i]);
      return false;
    }
    // Deletes before adds, both read from the state before the step.
    std::vector<AtomKey> add;
    std::vector<AtomKey> del;
    for (const planner::Effect& e : s->effects) {
      (e.value.id == task.yes ? add : del).push_back(key_of(task.ground(e.fluent, *args)));
    }
    for (const AtomKey& k : del) state.erase(k);
    for (AtomKey& k : add) state.insert(std::move(k));
  }
  for (std::size_t i = 0; i < task.goal.size(); ++i) {
    if (holds(task, state, task.goal[i])) continue;
    diags.report(diag::DiagId::pddl_plan_goal, plan_end, task.to_string(task.goal[i]))
        .note(diag::DiagId::note_pddl_goal, task.goal_where[i]);
    return false;
  }
  return true;
}

}  // namespace aip::pddl
