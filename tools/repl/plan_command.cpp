// `plan [FILE.aip] PROBLEM`: plans a problem and loads the plan's network, its steps as nodes.
#include "aip/pipeline/compilation.hpp"
#include "commands.hpp"

namespace aip::repl {

void run_plan(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 1, 2)) return;
  // `plan PROBLEM` plans from the .aip file loaded last.
  const bool named_file = inv.args.size() == 2;
  const Word& name = inv.args[named_file ? 1 : 0];
  if (!named_file && name.text.ends_with(".aip")) {
    s.report(diag::DiagId::repl_plan_which_problem, name.range);
    return;
  }
  if (!named_file && s.last_aip.empty()) {
    s.report(diag::DiagId::repl_plan_no_file, name.range);
    return;
  }
  const std::string path = named_file ? inv.args[0].text : s.last_aip;
  pipeline::Compilation c(s.compilation_options(), s.sources().files());
  const bool loaded = c.load({path});
  s.report(c.diagnostics().diagnostics());
  if (!loaded) {
    s.report(diag::DiagId::repl_nothing_planned, inv.line, path);
    return;
  }
  s.last_aip = path;
  const model::Problem* problem = c.model().problem(name.text);
  if (!problem) {
    s.report(diag::DiagId::repl_plan_unknown_problem, name.range, path, name.text);
    return;
  }
  const planner::PlanResult& r = c.plan(*problem).result;
  if (r.status == planner::PlanResult::Status::limit) {  // stopped by a limit: not shown to have no plan
    s.report(diag::DiagId::plan_limit_no_partial, name.range, name.text, r.limit);
    return;
  }
  if (r.status != planner::PlanResult::Status::found) {
    s.report(diag::DiagId::plan_none, name.range, name.text, r.failure);
    return;
  }
  // The plan's relations between its steps (the initial state and the goal left out) become
  // assertions, so that every query answers from the plan's own network.
  const planner::Plan& p = r.plan;
  temporal::AssertionNetwork merged = s.network();
  std::vector<temporal::NodeId> id(p.steps.size());
  for (std::size_t i = 2; i < p.steps.size(); ++i) id[i] = merged.node(p.steps[i].name);
  std::size_t relations = 0;
  for (std::size_t i = 2; i < p.steps.size(); ++i) {
    for (std::size_t j = i + 1; j < p.steps.size(); ++j) {
      temporal::Relation rel = p.network.get(static_cast<temporal::NodeId>(i), static_cast<temporal::NodeId>(j));
      if (rel.is_universal()) continue;
      temporal::AssertionNetwork::AddResult a = merged.add(id[i], id[j], rel);
      if (!a.accepted) {
        s.report(diag::DiagId::repl_plan_conflicts, name.range);
        return;
      }
      ++relations;
    }
  }
  s.replace_network(std::move(merged));
  s.out() << "planned '" << name.text << "': " << p.steps.size() - 2 << " steps, " << relations
          << " relations between them; query steps by name:";
  for (std::size_t i = 2; i < p.steps.size(); ++i) s.out() << ' ' << p.steps[i].name;
  s.out() << '\n';
}

}  // namespace aip::repl
