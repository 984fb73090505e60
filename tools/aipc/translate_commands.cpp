// aipc translate and aipc agents: a problem's plan made into the plan of one agent, or of each.
#include "translate_commands.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>

#include "aip/codegen/json/json.hpp"

#include <fmt/format.h>

#include "aip/codegen/trace.hpp"
#include "aip/translate/translate.hpp"
#include "plan_commands.hpp"

namespace aip::cli {

namespace {

using codegen::origin;
using codegen::value_text;
using codegen::within;

translate::TranslateOptions options_of(const Driver& d, const TranslateArgs& a) {
  translate::TranslateOptions o;
  o.method = a.method == "closure" ? translate::Method::closure : translate::Method::endpoint;
  if (d.options.max_search_nodes != 0) o.limits.max_nodes = d.options.max_search_nodes;
  o.limits.max_orderings = a.max_orderings;
  o.limits.max_frontier = a.max_frontier;
  o.limits.timeout = d.timeout();  // --timeout bounds each translation as it bounds each plan
  o.limits.progress = d.progress().counter();
  return o;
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

std::string translation_text(const Driver& drv, pipeline::Compilation& c, const pipeline::Translation& t) {
  const planner::Domain& d = c.domain();
  const translate::AgentPlan& r = t.plan;
  const planner::Plan& p = r.plan;
  const auto [primitives, concurrent] = ScheduleSize(r);
  std::string out = fmt::format("translation of {} for {} ({} method): accepted, {} primitive steps in {} stages, {} arm{}",
                                t.planned->problem->name, r.agent->name, translate::to_string(r.method), primitives, r.stages.size(),
                                r.capacity, r.capacity == 1 ? "" : "s");
  out += concurrent ? fmt::format(", {} stages with steps at the same time\n", concurrent) : "\n";
  std::vector<const translate::Binding*> free;
  for (const translate::Binding& b : r.bindings) {
    if (b.free) free.push_back(&b);
  }
  if (!free.empty()) out += "bindings chosen for the agent\n";
  for (const translate::Binding* b : free) {
    std::string also;
    for (planner::ConstId k : b->alternatives) also += (also.empty() ? "" : ", ") + value_text(d, k);
    out += fmt::format("  {} = {}{}\n", b->name, value_text(d, b->value), also.empty() ? "" : " (also possible: " + also + ")");
  }
  out += "schedule\n";
  for (std::size_t i = 0; i < r.stages.size(); ++i) {
    for (std::size_t k = 0; k < r.stages[i].size(); ++k) {
      const int s = r.stages[i][k];
      const std::string part = within(p, s);
      out += fmt::format("  {:>3}  arm {}  {:<40} {}{}  {}\n", k == 0 ? stage_label(static_cast<int>(i)) : "",
                         r.arm[static_cast<std::size_t>(s)] + 1, planner::call_text(d, p, p.steps[static_cast<std::size_t>(s)]),
                         p.steps[static_cast<std::size_t>(s)].name, part.empty() ? "" : " (" + part + ")", codegen::position(c.sources(), origin(p, s)));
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

}  // namespace

int translate_problem(Driver& d, pipeline::Compilation& c, const TranslateArgs& args, const pipeline::Translation*& out) {
  const pipeline::Planned* planned = nullptr;
  if (int code = plan_problem(d, c, args.files, pipeline::AgentNeed::named(args.agent), args.problem, planned); code >= 0) {
    return code;
  }
  const model::Instance* agent = c.agent(args.agent);
  if (!agent) return static_cast<int>(Exit::usage);
  {
    const Progress::Scope shown(d.progress(), "translating for " + agent->name, "partial orderings");
    out = &c.translate(*planned, *agent, options_of(d, args));
  }
  if (out->accepted()) return -1;  // an accepted closure at a limit: a warning
  return static_cast<int>(out->plan.limit ? Exit::undecided : Exit::negative);
}

namespace {

// The json and dot backends' translation document (json: a rejection too).
std::string translation_document(pipeline::Compilation& c, const pipeline::Translation& t, const std::string& format) {
  const codegen::Plugin* target = c.target(format);
  std::optional<codegen::Output> doc =
      target ? c.generate(t, *target, codegen::OptionValues{}, codegen::Document::translation) : std::nullopt;
  return doc ? std::move(doc->text) : std::string();
}

int translate_command(Driver& d, const TranslateArgs& args) {
  pipeline::Compilation c(d.pipeline_options());
  d.reads(c);
  const pipeline::Translation* t = nullptr;
  const int code = translate_problem(d, c, args, t);
  if (!t) {
    d.flush_diagnostics(c);
    return code;
  }
  const translate::AgentPlan& r = t->plan;
  const std::string stats = fmt::format("translation: {} partial orderings, {} backtracks, {:.1f} ms\n", r.stats.nodes,
                                        r.stats.backtracks, r.stats.milliseconds);
  if (!r.accepted) {
    d.flush_diagnostics(c);
    if (d.options.verbose) std::fputs(stats.c_str(), stderr);
    if (args.format == "json") (void)d.emit(translation_document(c, *t, "json"));
    return code;
  }
  const std::string out = args.format == "text" ? translation_text(d, c, *t) : translation_document(c, *t, args.format);
  const bool written = d.emit(out);
  d.flush_diagnostics(c);
  if (d.options.verbose) std::fputs(stats.c_str(), stderr);  // never into the document
  return static_cast<int>(written ? Exit::ok : Exit::cannot_create);
}

// Every agent the problem names (its `agents { … }`), else every agent the files define, else the
// shipped ones: a table of verdicts.
int agents_command(Driver& d, const TranslateArgs& args) {
  pipeline::Compilation c(d.pipeline_options());
  d.reads(c);
  const pipeline::Planned* planned = nullptr;
  if (int code = plan_problem(d, c, args.files, pipeline::AgentNeed::any(), args.problem, planned); code >= 0) return code;
  const model::Problem& problem = *planned->problem;
  const std::vector<const model::Instance*> agents = c.agents_for(problem);
  const translate::TranslateOptions o = options_of(d, args);
  std::string out = fmt::format("agents for {} ({} method)\n", problem.name, translate::to_string(o.method));
  std::size_t width = 5;
  for (const model::Instance* a : agents) width = std::max(width, a->name.size());
  out += fmt::format("  {:<{}}  {:<8}  {:>5}  {:>6}  {:<10}  {}\n", "agent", width, "verdict", "steps", "stages", "concurrent", "reason");
  std::vector<codegen::AgentVerdict> table;
  bool any = false;
  for (const model::Instance* a : agents) {
    const translate::AgentPlan& r = [&]() -> const translate::AgentPlan& {
      const Progress::Scope shown(d.progress(), "translating for " + a->name, "partial orderings");
      return c.translate(*planned, *a, o, pipeline::Report::quiet).plan;
    }();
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
    table.push_back({a->name, verdict, steps, r.stages.size(), concurrent, r.capacity, reason});
  }
  if (args.format == "json") out = codegen::agents_json(problem, translate::to_string(o.method), table);
  const bool written = d.emit(out);
  d.flush_diagnostics(c);
  if (!written) return static_cast<int>(Exit::cannot_create);
  return static_cast<int>(any ? Exit::ok : Exit::negative);
}

}  // namespace

void add_translation_options(CLI::App* c, TranslateArgs& a) {
  c->add_option("FILE", a.files, ".aip files")->required();
  c->add_option("--problem", a.problem, "the problem to plan (needed when the files define several)");
  c->add_option("--method", a.method, "how the agent-dependent network is derived: endpoint (one ordering, depth-first) or "
                                      "closure (every ordering)")
      ->check(CLI::IsMember({"endpoint", "closure"}));
  c->add_option("--max-orderings", a.max_orderings, "closure: viable orderings enumerated at most (default 10000)");
  c->add_option("--max-frontier", a.max_frontier, "closure: partial orderings kept at once, one per stage of the ordering being built (default 20000)");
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
