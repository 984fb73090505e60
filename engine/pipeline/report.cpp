// The diagnostics of a failed plan or a rejected translation.
#include "aip/pipeline/report.hpp"

#include <fmt/format.h>

#include "aip/codegen/trace.hpp"

namespace aip::pipeline {

namespace {

// Where an instance's property gets its value: the instance's own line, or the default's.
diag::SourceRange value_where(const model::Instance& i, const std::string& property) {
  if (auto it = i.value_where.find(property); it != i.value_where.end()) return it->second;
  if (const model::Property* p = i.find_property(property)) return p->where;
  return i.where;
}

void note_value(diag::DiagnosticEngine::Builder& b, const model::Instance& i, const std::string& property) {
  auto v = i.values.find(property);
  b.note(diag::DiagId::note_value_here, value_where(i, property), i.name, property,
         v == i.values.end() ? "unknown" : model::to_string(v->second));
}

// The steps `step` is part of, each where its parent calls it, up to the procedure's own line:
// the problem's `perform`, or the problem whose goal the planner inserted the top step for.
void note_chain(diag::DiagnosticEngine::Builder& b, const planner::Domain& d, const planner::Plan& p,
                const model::Problem& problem, int step) {
  auto text = [&](int s) {
    const planner::PlanStep& st = p.steps[static_cast<std::size_t>(s)];
    return fmt::format("{} = {}", st.name, planner::call_text(d, p, st));
  };
  int top = step;
  // The parent chain is a tree's; the guard only bounds a malformed plan.
  for (int guard = 0; p.steps[static_cast<std::size_t>(top)].parent >= 0 && guard < 100'000; ++guard) {
    top = p.steps[static_cast<std::size_t>(top)].parent;
    if (p.steps[static_cast<std::size_t>(top)].parent >= 0) b.note(diag::DiagId::note_called_from, codegen::origin(p, top), text(top));
  }
  const bool performed = problem.perform && p.steps[static_cast<std::size_t>(top)].reason < 0;
  if (performed) {
    b.note(diag::DiagId::note_step_from, problem.perform->where, text(top));
  } else {
    // The planner inserted `top` for a condition: nothing calls it, so the chain ends at the goal.
    b.note(diag::DiagId::note_planned_for, problem.where, text(top), problem.name);
  }
}

}  // namespace

void report_plan_failure(diag::DiagnosticEngine& diags, const Planned& planned) {
  const planner::PlanResult& r = planned.result;
  const model::Problem& problem = *planned.problem;
  if (r.status == planner::PlanResult::Status::limit) {
    // A partial plan with nothing open is no measure of how near it came: then the limit alone.
    auto b = r.open > 0 ? diags.report(diag::DiagId::plan_limit, problem.where, problem.name, r.limit, r.open)
                        : diags.report(diag::DiagId::plan_limit_no_partial, problem.where, problem.name, r.limit);
    if (!r.failure.empty()) b.note(diag::DiagId::note_nearest_failure, r.failure_where, r.failure);
  } else if (r.status == planner::PlanResult::Status::no_plan) {
    // At the condition that could not be achieved when the planner knows it (a goal condition,
    // or the subgoal of a step), with a note at the problem; else at the problem.
    if (!r.failure_where.valid()) {
      diags.report(diag::DiagId::plan_none, problem.where, problem.name, r.failure);
      return;
    }
    diags.report(diag::DiagId::plan_none, r.failure_where, problem.name, r.failure)
        .note(diag::DiagId::note_while_planning, problem.where, problem.name);
  }
}

void report_unchecked(diag::DiagnosticEngine& diags, const Translation& translation) {
  for (const std::string& what : translation.plan.unchecked) {
    diags.report(diag::DiagId::translate_unchecked, translation.plan.agent->where, translation.planned->problem->name,
                 translation.plan.agent->name, what);
  }
}

void report_rejection(diag::DiagnosticEngine& diags, const planner::Domain& domain, const Translation& translation) {
  const translate::AgentPlan& r = translation.plan;
  const model::Problem& problem = *translation.planned->problem;
  const planner::Plan& p = r.plan;
  for (const translate::Rejection& x : r.rejections) {
    if (x.kind == translate::Rejection::Kind::limit) {
      // An accepted closure that stopped early has a valid schedule: the list is what is short.
      diags.report(r.accepted ? diag::DiagId::translate_incomplete : diag::DiagId::translate_limit, problem.where, problem.name,
                   r.agent->name, x.message);
      continue;
    }
    const diag::SourceRange at = x.step >= 0 ? codegen::origin(p, x.step) : problem.where;
    auto b = diags.report(diag::DiagId::translate_rejected, at, x.message);
    if (x.object && !x.object_property.empty()) note_value(b, *x.object, x.object_property);
    if (!x.agent_property.empty()) note_value(b, *r.agent, x.agent_property);
    if (x.condition) b.note(diag::DiagId::note_agent_condition, x.condition->where);
    if (x.other >= 0) {
      const planner::PlanStep& other = p.steps[static_cast<std::size_t>(x.other)];
      b.note(diag::DiagId::note_other_step, codegen::origin(p, x.other),
             fmt::format("{} {}", other.name, planner::call_text(domain, p, other)));
    }
    if (x.step >= 0) note_chain(b, domain, p, problem, x.step);
  }
}

}  // namespace aip::pipeline
