// Plans in the IPC format, in and out; and loading a task from its two files.
#include <fmt/format.h>

#include "aip/pddl/pddl.hpp"
#include "aip/pddl/sexpr.hpp"

namespace aip::pddl {

std::optional<Task> load_task(const diag::SourceManager& sources, diag::FileId domain, diag::FileId problem,
                              diag::DiagnosticEngine& diags) {
  auto d = parse_domain(sources, domain, diags);
  auto p = parse_problem(sources, problem, diags);
  if (!d || !p) return std::nullopt;
  auto t = build_task(*d, *p, diags);
  if (t) t->problem_where = p->where.valid() ? diag::SourceRange{problem, p->where.begin, p->where.begin + 1} : p->where;
  return t;
}

std::optional<std::vector<PlanStep>> read_plan(const diag::SourceManager& sources, diag::FileId file,
                                               diag::DiagnosticEngine& diags) {
  std::vector<Sexpr> top = read_sexprs(sources, file, diags);
  if (diags.has_errors()) return std::nullopt;
  std::vector<PlanStep> plan;
  for (const Sexpr& e : top) {
    if (e.is_atom()) {
      const bool step_number = !e.text.empty() && e.text.back() == ':';
      const bool duration = !e.text.empty() && e.text.front() == '[' && e.text.back() == ']';
      if (step_number || duration) continue;
      diags.report(diag::DiagId::pddl_plan_expected, e.where, "a step '(action arg …)'", describe(e));
      return std::nullopt;
    }
    PlanStep step;
    step.where = e.where;
    for (std::size_t i = 0; i < e.items.size(); ++i) {
      const Sexpr& x = e.items[i];
      if (!x.is_atom() || x.text[0] == '?' || x.text[0] == ':') {
        diags.report(diag::DiagId::pddl_plan_expected, x.where, i == 0 ? "an action name" : "an object name",
                     describe(x));
        return std::nullopt;
      }
      (i == 0 ? step.action : step.args.emplace_back()) = x.text;
    }
    if (step.action.empty()) {
      diags.report(diag::DiagId::pddl_plan_expected, e.where, "a step '(action arg …)'", describe(e));
      return std::nullopt;
    }
    plan.push_back(std::move(step));
  }
  return plan;
}

std::string write_plan(const std::vector<std::string>& steps) {
  std::string out;
  for (const std::string& s : steps) out += s + "\n";
  out += fmt::format("; cost = {} (unit cost)\n", steps.size());
  return out;
}

}  // namespace aip::pddl
