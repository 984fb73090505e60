// aipc translate and aipc agents: a problem's plan made into the plan of one agent, or of each.
#include "translate_commands.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <set>

#include <nlohmann/json.hpp>

#include <fmt/format.h>

#include "aip/support/suggest.hpp"
#include "aip/temporal/dot.hpp"
#include "aip/translate/translate.hpp"
#include "plan_commands.hpp"

namespace aip::cli {

namespace {

struct TranslateArgs {
  std::vector<std::string> files;
  std::string problem;
  std::string agent;
  std::string method = "endpoint";
  std::string format = "text";
  std::size_t max_orderings = 10'000;
  std::size_t max_frontier = 20'000;
};

// The shipped agent models, `agents/*.aip` beside the standard library, sorted.
std::vector<std::string> shipped_agent_files() {
  std::vector<std::string> out;
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::path(installed_root()) / "agents";
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    // Relative to the working folder, as the files given on the command line are.
    if (e.path().extension() == ".aip") out.push_back(std::filesystem::proximate(e.path(), ec).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The files with the shipped agent models added, those the files do not load already.
std::vector<std::string> with_shipped_agents(const std::vector<std::string>& files, const model::Model& m) {
  std::set<std::string> loaded;
  std::error_code ec;
  for (const std::string& f : m.files) loaded.insert(std::filesystem::weakly_canonical(f, ec).string());
  std::vector<std::string> out = files;
  for (const std::string& f : shipped_agent_files()) {
    if (!loaded.count(std::filesystem::weakly_canonical(f, ec).string())) out.push_back(f);
  }
  return out;
}

std::vector<const model::Instance*> agents_of(const model::Model& m) {
  std::vector<const model::Instance*> out;
  for (const model::Instance& i : m.instances) {
    if (i.is_agent) out.push_back(&i);
  }
  return out;
}

translate::TranslateOptions options_of(const Driver& d, const TranslateArgs& a) {
  translate::TranslateOptions o;
  o.method = a.method == "closure" ? translate::Method::closure : translate::Method::endpoint;
  if (d.options.max_search_nodes != 0) o.limits.max_nodes = d.options.max_search_nodes;
  o.limits.max_orderings = a.max_orderings;
  o.limits.max_frontier = a.max_frontier;
  return o;
}

// Where a plan step comes from: its subtask's line in the parent task, or (a step the planner
// inserted) the declaration of its primitive or task.
diag::SourceRange origin(const planner::Plan& p, int s) {
  const planner::PlanStep& st = p.steps[static_cast<std::size_t>(s)];
  if (st.parent >= 0) {
    const planner::PlanStep& parent = p.steps[static_cast<std::size_t>(st.parent)];
    if (parent.task) {
      for (const model::Subtask& sub : parent.task->subtasks) {
        if (sub.label == st.label) return sub.where;
      }
    }
  }
  return st.task ? st.task->where : st.primitive ? st.primitive->where : diag::SourceRange{};
}

std::string value_text(const planner::Domain& d, planner::ConstId c) { return model::to_string(d.constants.value(c)); }

// Where an instance's property gets its value: the instance's own line, or the default's.
diag::SourceRange value_where(const model::Instance& i, const std::string& property) {
  if (auto it = i.value_where.find(property); it != i.value_where.end()) return it->second;
  if (const model::Property* p = i.find_property(property)) return p->where;
  return i.where;
}

// Reports every reason of a rejection as an error with its notes.
void report_rejection(Driver& drv, const Planned& pl, const translate::AgentPlan& r) {
  const planner::Plan& p = r.plan;
  for (const translate::Rejection& x : r.rejections) {
    if (x.kind == translate::Rejection::Kind::limit) {
      // An accepted closure that stopped early has a valid schedule: the list is what is short.
      drv.diags.report(r.accepted ? diag::DiagId::translate_incomplete : diag::DiagId::translate_limit, pl.problem->where,
                       pl.problem->name, r.agent->name, x.message);
      continue;
    }
    const diag::SourceRange at = x.step >= 0 ? origin(p, x.step) : pl.problem->where;
    auto b = drv.diags.report(diag::DiagId::translate_rejected, at, x.message);
    if (x.object && !x.object_property.empty()) {
      auto v = x.object->values.find(x.object_property);
      b.note(diag::DiagId::note_value_here, value_where(*x.object, x.object_property), x.object->name, x.object_property,
             v == x.object->values.end() ? "unknown" : model::to_string(v->second));
    }
    if (!x.agent_property.empty()) {
      auto v = r.agent->values.find(x.agent_property);
      b.note(diag::DiagId::note_value_here, value_where(*r.agent, x.agent_property), r.agent->name, x.agent_property,
             v == r.agent->values.end() ? "unknown" : model::to_string(v->second));
    }
    if (x.condition) b.note(diag::DiagId::note_agent_condition, x.condition->where);
    if (x.other >= 0) {
      b.note(diag::DiagId::note_other_step, origin(p, x.other),
             fmt::format("{} {}", p.steps[static_cast<std::size_t>(x.other)].name,
                         planner::call_text(*pl.domain, p, p.steps[static_cast<std::size_t>(x.other)])));
    }
  }
}

std::string stage_label(int i) { return fmt::format("{}", i + 1); }

// Which higher-level steps a step is part of: `remove-1 > take`.
std::string within(const planner::Plan& p, int s) {
  std::string out;
  for (int q = p.steps[static_cast<std::size_t>(s)].parent, guard = 0; q >= 0 && guard < 1000;
       q = p.steps[static_cast<std::size_t>(q)].parent, ++guard) {
    out = p.steps[static_cast<std::size_t>(q)].name + (out.empty() ? "" : " > " + out);
  }
  return out;
}

// The schedule's size: its steps, and the stages with more than one.
struct ScheduleSize {
  std::size_t steps = 0, concurrent = 0;
  explicit ScheduleSize(const translate::AgentPlan& r) {
    for (const auto& stage : r.stages) {
      steps += stage.size();
      concurrent += stage.size() > 1 ? 1 : 0;
    }
  }
};

std::string translation_text(const Driver& drv, const Planned& pl, const translate::AgentPlan& r) {
  const planner::Domain& d = *pl.domain;
  const planner::Plan& p = r.plan;
  const auto [primitives, concurrent] = ScheduleSize(r);
  std::string out = fmt::format("translation of {} for {} ({} method): accepted, {} primitive steps in {} stages, {} arm{}",
                                pl.problem->name, r.agent->name, translate::to_string(r.method), primitives, r.stages.size(),
                                r.capacity, r.capacity == 1 ? "" : "s");
  out += concurrent ? fmt::format(", {} stages with steps at the same time\n", concurrent) : "\n";
  std::vector<const translate::Binding*> free;
  for (const translate::Binding& b : r.bindings) {
    if (b.free) free.push_back(&b);
  }
  if (!free.empty()) out += "bindings chosen for the agent\n";
  for (const translate::Binding* b : free) {
    std::string also;
    for (planner::ConstId c : b->alternatives) also += (also.empty() ? "" : ", ") + value_text(d, c);
    out += fmt::format("  {} = {}{}\n", b->name, value_text(d, b->value), also.empty() ? "" : " (also possible: " + also + ")");
  }
  out += "schedule\n";
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    for (std::size_t k = 0; k < r.stages[i].size(); ++k) {
      const int s = r.stages[i][k];
      const std::string part = within(p, s);
      out += fmt::format("  {:>3}  arm {}  {:<40} {}{}  {}\n", k == 0 ? stage_label(static_cast<int>(i)) : "",
                         r.arm[static_cast<std::size_t>(s)] + 1, planner::call_text(d, p, p.steps[static_cast<std::size_t>(s)]),
                         p.steps[static_cast<std::size_t>(s)].name, part.empty() ? "" : " (" + part + ")", drv.position(origin(p, s)));
    }
  }
  if (!r.pruned.empty() && !drv.options.verbose) {
    out += fmt::format("{} relations between steps narrowed for the agent (listed with -v)\n", r.pruned.size());
  } else if (!r.pruned.empty()) {
    out += "relations narrowed for the agent\n";
  }
  for (const translate::Pruning& x : r.pruned) {
    if (!drv.options.verbose) break;
    out += fmt::format("  {} {} {} -> {} ({})\n", p.steps[static_cast<std::size_t>(x.first)].name, temporal::to_string(x.before),
                       p.steps[static_cast<std::size_t>(x.second)].name, temporal::to_string(x.after), x.reason);
  }
  if (r.method == translate::Method::closure) {
    out += fmt::format("viable orderings: {}{}\n", r.stats.orderings, r.limit ? " (the enumeration stopped at a limit)" : "");
  }
  return out;
}

nlohmann::ordered_json translation_json(const Driver& drv, const Planned& pl, const translate::AgentPlan& r) {
  const planner::Domain& d = *pl.domain;
  const planner::Plan& p = r.plan;
  nlohmann::ordered_json j;
  j["problem"] = pl.problem->name;
  j["agent"] = r.agent->name;
  j["method"] = std::string(translate::to_string(r.method));
  j["accepted"] = r.accepted;
  j["arms"] = r.capacity;
  nlohmann::ordered_json bindings = nlohmann::ordered_json::array();
  for (const translate::Binding& b : r.bindings) {
    nlohmann::ordered_json alt = nlohmann::ordered_json::array();
    for (planner::ConstId c : b.alternatives) alt.push_back(value_text(d, c));
    bindings.push_back({{"variable", b.name}, {"object", value_text(d, b.value)}, {"chosen", b.free}, {"alternatives", alt}});
  }
  j["bindings"] = std::move(bindings);
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (const auto& stage : r.stages) {
    nlohmann::ordered_json st = nlohmann::ordered_json::array();
    for (int s : stage) {
      const planner::PlanStep& ps = p.steps[static_cast<std::size_t>(s)];
      st.push_back({{"step", ps.name},
                    {"call", planner::call_text(d, p, ps)},
                    {"arm", r.arm[static_cast<std::size_t>(s)] + 1},
                    {"within", within(p, s)},
                    {"source", drv.position(origin(p, s))}});
    }
    stages.push_back(std::move(st));
  }
  j["stages"] = std::move(stages);
  nlohmann::ordered_json pruned = nlohmann::ordered_json::array();
  for (const translate::Pruning& x : r.pruned) {
    pruned.push_back({{"from", p.steps[static_cast<std::size_t>(x.first)].name},
                      {"to", p.steps[static_cast<std::size_t>(x.second)].name},
                      {"before", temporal::to_string(x.before)},
                      {"after", temporal::to_string(x.after)},
                      {"reason", x.reason}});
  }
  j["narrowed"] = std::move(pruned);
  if (r.method == translate::Method::endpoint) {
    nlohmann::ordered_json sets = nlohmann::ordered_json::array();
    for (std::size_t s = 2; s < r.begin_set.size(); ++s) {
      if (!p.steps[s].task) continue;
      auto names = [&](const std::vector<int>& v) {
        nlohmann::ordered_json a = nlohmann::ordered_json::array();
        for (int x : v) a.push_back(p.steps[static_cast<std::size_t>(x)].name);
        return a;
      };
      sets.push_back({{"task", p.steps[s].name}, {"begin", names(r.begin_set[s])}, {"end", names(r.end_set[s])}});
    }
    j["endpoint_sets"] = std::move(sets);
  } else {
    j["orderings"] = r.stats.orderings;
  }
  nlohmann::ordered_json rejections = nlohmann::ordered_json::array();
  for (const translate::Rejection& x : r.rejections) {
    rejections.push_back({{"kind", std::string(translate::to_string(x.kind))},
                          {"message", x.message},
                          {"step", x.step >= 0 ? nlohmann::ordered_json(p.steps[static_cast<std::size_t>(x.step)].name) : nullptr},
                          {"source", x.step >= 0 ? drv.position(origin(p, x.step)) : ""}});
  }
  j["rejections"] = std::move(rejections);
  j["search"] = {{"nodes", r.stats.nodes}, {"backtracks", r.stats.backtracks}};
  return j;
}

// The schedule for Graphviz: one row per stage, a box per step labelled with its arm, and the
// order from each stage to the next.
std::string translation_dot(const Planned& pl, const translate::AgentPlan& r) {
  const planner::Domain& d = *pl.domain;
  const planner::Plan& p = r.plan;
  using temporal::dot_id;
  using temporal::dot_label;
  std::string out = fmt::format("digraph {} {{\n  rankdir=TB;\n  node [shape=box];\n",
                                dot_id("schedule " + pl.problem->name + " for " + r.agent->name));
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    out += fmt::format("  subgraph {} {{\n    rank=same;\n", dot_id("stage " + stage_label(static_cast<int>(i))));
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

// Finds the agent by name; nullptr and a diagnostic if there is none.
const model::Instance* find_agent(Driver& d, const model::Model& m, const std::string& name) {
  const model::Instance* i = m.instance(name);
  if (i && i->is_agent) return i;
  if (i) {
    d.diags.report(diag::DiagId::translate_not_agent, i->where, name);
    return nullptr;
  }
  std::vector<std::string> names;
  for (const model::Instance* a : agents_of(m)) names.push_back(a->name);
  if (auto s = support::closest(name, names)) {
    d.diags.report(diag::DiagId::translate_unknown_agent_suggest, {}, name, *s);
  } else {
    std::string list;
    for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
    d.diags.report(diag::DiagId::translate_unknown_agent, {}, name, list.empty() ? "none is defined" : list);
  }
  return nullptr;
}

// The files to plan: the given ones, and the shipped agents when the files lack `agent` (or, with
// an empty name, define no agent at all).
std::vector<std::string> files_with_agents(Driver& d, const std::vector<std::string>& files, const std::string& agent) {
  diag::SourceManager sources;
  diag::DiagnosticEngine diags;
  model::Model m = model::analyse(files, sources, diags, d.sema_options());
  const model::Instance* i = agent.empty() ? nullptr : m.instance(agent);
  const bool have = agent.empty() ? !agents_of(m).empty() : i != nullptr;
  if (have || diags.has_errors()) return files;
  return with_shipped_agents(files, m);
}

int translate_command(Driver& d, const TranslateArgs& args) {
  Planned pl;
  if (int code = plan_problem(d, files_with_agents(d, args.files, args.agent), args.problem, pl); code >= 0) return code;
  const model::Instance* agent = find_agent(d, *pl.model, args.agent);
  if (!agent) {
    d.flush_diagnostics();
    return static_cast<int>(Exit::usage);
  }
  const translate::AgentPlan r = translate::translate(*pl.domain, pl.world, pl.result.plan, *agent, options_of(d, args));
  const std::string stats = fmt::format("translation: {} partial orderings, {} backtracks, {:.1f} ms\n", r.stats.nodes,
                                        r.stats.backtracks, r.stats.milliseconds);
  if (!r.accepted) {
    report_rejection(d, pl, r);
    d.flush_diagnostics();
    if (d.options.verbose) std::fputs(stats.c_str(), stderr);
    if (args.format == "json") (void)d.emit(translation_json(d, pl, r).dump(2) + "\n");
    return static_cast<int>(r.limit ? Exit::undecided : Exit::negative);
  }
  if (r.limit) report_rejection(d, pl, r);  // closure: the enumeration is incomplete
  std::string out = args.format == "json"  ? translation_json(d, pl, r).dump(2) + "\n"
                    : args.format == "dot" ? translation_dot(pl, r)
                                           : translation_text(d, pl, r);
  if (d.options.verbose) out += stats;
  const bool written = d.emit(out);
  d.flush_diagnostics();
  return static_cast<int>(written ? Exit::ok : Exit::cannot_create);
}

// Every agent the problem names (its `agents { … }`), else every agent the files define, else the
// shipped ones: a table of verdicts.
int agents_command(Driver& d, const TranslateArgs& args) {
  Planned pl;
  if (int code = plan_problem(d, files_with_agents(d, args.files, ""), args.problem, pl); code >= 0) return code;
  std::vector<const model::Instance*> agents =
      pl.problem->agents.empty() ? agents_of(*pl.model) : std::vector<const model::Instance*>(pl.problem->agents);
  const translate::TranslateOptions o = options_of(d, args);
  std::string out = fmt::format("agents for {} ({} method)\n", pl.problem->name, translate::to_string(o.method));
  std::size_t width = 5;
  for (const model::Instance* a : agents) width = std::max(width, a->name.size());
  out += fmt::format("  {:<{}}  {:<8}  {:>5}  {:>6}  {:<10}  {}\n", "agent", width, "verdict", "steps", "stages", "concurrent", "reason");
  nlohmann::ordered_json table = nlohmann::ordered_json::array();
  bool any = false;
  for (const model::Instance* a : agents) {
    const translate::AgentPlan r = translate::translate(*pl.domain, pl.world, pl.result.plan, *a, o);
    const auto [steps, concurrent] = ScheduleSize(r);
    any = any || r.accepted;
    const std::string verdict = r.accepted ? "accepted" : r.limit ? "unknown" : "rejected";
    std::string reason;
    if (!r.accepted && !r.rejections.empty()) {
      reason = r.rejections.front().message;
      if (r.rejections.size() > 1) reason += fmt::format(" (and {} more)", r.rejections.size() - 1);
    }
    out += fmt::format("  {:<{}}  {:<8}  {:>5}  {:>6}  {:<10}  {}\n", a->name, width, verdict, r.accepted ? std::to_string(steps) : "-",
                       r.accepted ? std::to_string(r.stages.size()) : "-",
                       r.accepted ? fmt::format("{} of {}", concurrent, r.stages.size()) : "-", reason);
    table.push_back({{"agent", a->name}, {"verdict", verdict}, {"steps", steps}, {"stages", r.stages.size()},
                     {"concurrent_stages", concurrent}, {"arms", r.capacity}, {"reason", reason}});
  }
  if (args.format == "json") {
    nlohmann::ordered_json j;
    j["problem"] = pl.problem->name;
    j["method"] = std::string(translate::to_string(o.method));
    j["agents"] = std::move(table);
    out = j.dump(2) + "\n";
  }
  const bool written = d.emit(out);
  d.flush_diagnostics();
  if (!written) return static_cast<int>(Exit::cannot_create);
  return static_cast<int>(any ? Exit::ok : Exit::negative);
}

void add_common(CLI::App* c, TranslateArgs& a) {
  c->add_option("FILE", a.files, ".aip files")->required();
  c->add_option("--problem", a.problem, "the problem to plan (needed when the files define several)");
  c->add_option("--method", a.method, "how the agent-dependent network is derived: endpoint (one ordering, depth-first) or "
                                      "closure (every ordering, breadth-first)")
      ->check(CLI::IsMember({"endpoint", "closure"}));
  c->add_option("--max-orderings", a.max_orderings, "closure: viable orderings enumerated at most (default 10000)");
  c->add_option("--max-frontier", a.max_frontier, "closure: partial orderings kept at once (default 20000)");
}

}  // namespace

void add_translate_commands(CLI::App& app, Driver& driver, int& exit_code) {
  auto args = std::make_shared<TranslateArgs>();
  CLI::App* tr = app.add_subcommand("translate", "the plan of a problem made into the plan of one agent, or its rejection");
  add_common(tr, *args);
  tr->add_option("--agent", args->agent, "the agent (one the files define, or a shipped one)")->required();
  tr->add_option("--format", args->format, "text, json or dot (Graphviz: the schedule)")->check(CLI::IsMember({"text", "json", "dot"}));
  tr->callback([&driver, &exit_code, args] { exit_code = translate_command(driver, *args); });

  auto all = std::make_shared<TranslateArgs>();
  CLI::App* ag = app.add_subcommand("agents", "which agents can perform the plan of a problem, and why the others cannot");
  add_common(ag, *all);
  ag->add_option("--format", all->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  ag->callback([&driver, &exit_code, all] { exit_code = agents_command(driver, *all); });
}

}  // namespace aip::cli
