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
#include "aip/codegen/dot/dot.hpp"
#include "aip/codegen/json/json.hpp"
#include "aip/codegen/trace.hpp"
#include "aip/translate/translate.hpp"
#include "plan_commands.hpp"

namespace aip::cli {

namespace {

using codegen::origin;
using codegen::value_text;
using codegen::within;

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

}  // namespace

int translate_problem(Driver& d, const TranslateArgs& args, Planned& pl, translate::AgentPlan& out) {
  if (int code = plan_problem(d, files_with_agents(d, args.files, args.agent), args.problem, pl); code >= 0) return code;
  const model::Instance* agent = find_agent(d, *pl.model, args.agent);
  if (!agent) return static_cast<int>(Exit::usage);
  out = translate::translate(*pl.domain, pl.world, pl.result.plan, *agent, options_of(d, args));
  if (out.accepted && !out.limit) return -1;
  report_rejection(d, pl, out);  // an accepted closure at a limit: a warning
  if (out.accepted) return -1;
  return static_cast<int>(out.limit ? Exit::undecided : Exit::negative);
}

namespace {

int translate_command(Driver& d, const TranslateArgs& args) {
  Planned pl;
  translate::AgentPlan r;
  const int code = translate_problem(d, args, pl, r);
  if (code == static_cast<int>(Exit::usage) || !r.agent) {
    d.flush_diagnostics();
    return code;
  }
  const std::string stats = fmt::format("translation: {} partial orderings, {} backtracks, {:.1f} ms\n", r.stats.nodes,
                                        r.stats.backtracks, r.stats.milliseconds);
  if (!r.accepted) {
    d.flush_diagnostics();
    if (d.options.verbose) std::fputs(stats.c_str(), stderr);
    if (args.format == "json") (void)d.emit(codegen::translation_json(*pl.domain, *pl.problem, r, d.sources));
    return code;
  }
  std::string out = args.format == "json"  ? codegen::translation_json(*pl.domain, *pl.problem, r, d.sources)
                    : args.format == "dot" ? codegen::schedule_dot(*pl.domain, *pl.problem, r)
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

}  // namespace

void add_translation_options(CLI::App* c, TranslateArgs& a) {
  c->add_option("FILE", a.files, ".aip files")->required();
  c->add_option("--problem", a.problem, "the problem to plan (needed when the files define several)");
  c->add_option("--method", a.method, "how the agent-dependent network is derived: endpoint (one ordering, depth-first) or "
                                      "closure (every ordering, breadth-first)")
      ->check(CLI::IsMember({"endpoint", "closure"}));
  c->add_option("--max-orderings", a.max_orderings, "closure: viable orderings enumerated at most (default 10000)");
  c->add_option("--max-frontier", a.max_frontier, "closure: partial orderings kept at once (default 20000)");
}

void add_translate_commands(CLI::App& app, Driver& driver, int& exit_code) {
  auto args = std::make_shared<TranslateArgs>();
  CLI::App* tr = app.add_subcommand("translate", "the plan of a problem made into the plan of one agent, or its rejection");
  add_translation_options(tr, *args);
  tr->add_option("--agent", args->agent, "the agent (one the files define, or a shipped one)")->required();
  tr->add_option("--format", args->format, "text, json or dot (Graphviz: the schedule)")->check(CLI::IsMember({"text", "json", "dot"}));
  tr->callback([&driver, &exit_code, args] { exit_code = translate_command(driver, *args); });

  auto all = std::make_shared<TranslateArgs>();
  CLI::App* ag = app.add_subcommand("agents", "which agents can perform the plan of a problem, and why the others cannot");
  add_translation_options(ag, *all);
  ag->add_option("--format", all->format, "text or json")->check(CLI::IsMember({"text", "json"}));
  ag->callback([&driver, &exit_code, all] { exit_code = agents_command(driver, *all); });
}

}  // namespace aip::cli
