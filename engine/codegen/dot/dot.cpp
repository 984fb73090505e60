// The dot backend: the plan's hierarchical temporal network and the agent's schedule.
#include "aip/codegen/dot/dot.hpp"

#include <algorithm>
#include <tuple>

#include <fmt/format.h>

#include "aip/codegen/register.hpp"
#include "aip/codegen/trace.hpp"
#include "aip/temporal/dot.hpp"

namespace aip::codegen {

std::string plan_dot(const planner::Domain& d, const planner::PlanResult& r, const model::Problem& problem) {
  const planner::Plan& p = r.plan;
  using temporal::dot_id;
  using temporal::dot_label;
  std::string out = fmt::format("digraph {} {{\n  rankdir=LR;\n  node [shape=box];\n", dot_id("plan " + problem.name));
  const Hierarchy h(p);
  const std::vector<int>& top = h.top;
  const std::vector<std::vector<int>>& children = h.children;
  // An explicit stack: (step, depth, opened); a cluster is closed when popped the second time.
  std::vector<std::tuple<int, int, bool>> stack;
  for (auto it = top.rbegin(); it != top.rend(); ++it) stack.emplace_back(*it, 1, false);
  while (!stack.empty()) {
    auto [s, depth, opened] = stack.back();
    stack.pop_back();
    const planner::PlanStep& st = p.steps[static_cast<std::size_t>(s)];
    const std::string indent(static_cast<std::size_t>(2 * depth), ' ');
    if (opened) {
      out += indent + "}\n";
      continue;
    }
    const std::string text = dot_label(st.name + "\n" + planner::call_text(d, p, st));
    if (st.primitive) {
      out += fmt::format("{}{} [label={}];\n", indent, dot_id(st.name), text);
      continue;
    }
    out += fmt::format("{}subgraph {} {{\n{}  label={};\n", indent, dot_id("cluster_" + st.name), indent, text);
    stack.emplace_back(s, depth, true);
    const auto& kids = children[static_cast<std::size_t>(s)];
    for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.emplace_back(*it, depth + 1, false);
  }
  const temporal::Relation before = temporal::Relation(temporal::Base::before) | temporal::Base::meets;
  std::vector<int> leaves;
  for (std::size_t i = 2; i < p.steps.size(); ++i) {
    if (p.steps[i].primitive) leaves.push_back(static_cast<int>(i));
  }
  auto rel = [&](int a, int b) { return p.network.get(static_cast<temporal::NodeId>(a), static_cast<temporal::NodeId>(b)); };
  auto precedes = [&](int a, int b) { return a != b && (rel(a, b) & ~before).is_empty(); };
  for (int a : leaves) {
    for (int b : leaves) {
      if (!precedes(a, b)) continue;
      const bool implied = std::any_of(leaves.begin(), leaves.end(), [&](int k) { return precedes(a, k) && precedes(k, b); });
      if (implied) continue;
      out += fmt::format("  {} -> {} [label={}];\n", dot_id(p.steps[static_cast<std::size_t>(a)].name),
                         dot_id(p.steps[static_cast<std::size_t>(b)].name), dot_label(temporal::to_string(rel(a, b))));
    }
  }
  return out + "}\n";
}

std::string schedule_dot(const planner::Domain& d, const model::Problem& problem, const translate::AgentPlan& r) {
  const planner::Plan& p = r.plan;
  using temporal::dot_id;
  using temporal::dot_label;
  std::string out = fmt::format("digraph {} {{\n  rankdir=TB;\n  node [shape=box];\n",
                                dot_id("schedule " + problem.name + " for " + r.agent->name));
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    out += fmt::format("  subgraph {} {{\n    rank=same;\n", dot_id(fmt::format("stage {}", i + 1)));
    for (int s : r.stages[i]) {
      const planner::PlanStep& ps = p.steps[static_cast<std::size_t>(s)];
      out += fmt::format("    {} [label={}];\n", dot_id(ps.name),
                         dot_label(fmt::format("{}. {}\n{} (arm {})", i + 1, planner::call_text(d, p, ps), ps.name,
                                               r.arm[static_cast<std::size_t>(s)] + 1)));
    }
    out += "  }\n";
  }
  for (std::size_t i = 0; i + 1 < r.stages.size(); ++i) {
    for (int a : r.stages[i]) {
      for (int b : r.stages[i + 1]) {
        out += fmt::format("  {} -> {};\n", dot_id(p.steps[static_cast<std::size_t>(a)].name), dot_id(p.steps[static_cast<std::size_t>(b)].name));
      }
    }
  }
  return out + "}\n";
}

namespace {

class DotBackend final : public Backend {
 public:
  Output generate(const Input& in, const OptionValues& options, diag::DiagnosticEngine& /*diags*/) const override {
    // The plan alone is its network; a translation alone its schedule.
    const std::string& graph = in.document == Document::plan          ? "network"
                               : in.document == Document::translation ? "schedule"
                                                                      : options.text("graph");
    std::string out;
    if (graph != "schedule") out += plan_dot(in.domain, in.planned, in.problem);
    if (graph != "network") out += schedule_dot(in.domain, in.problem, *in.translation);
    return {out, {}};
  }
};

}  // namespace

void register_dot(Registry& r) {
  r.add({"dot", "Graphviz graphs",
         "the hierarchical temporal network (a cluster per task, edges labelled with relations) and the agent's schedule",
         ".dot",
         {{"graph", OptionSpec::Type::choice, "both", {"both", "network", "schedule"}, "which graphs to write"}},
         [] { return std::make_unique<DotBackend>(); },
         {Document::program, Document::plan, Document::translation},
         {}});
}

}  // namespace aip::codegen
