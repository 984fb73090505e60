// The compilation's steps: load, choose a problem or agent, plan, translate, generate.
#include "aip/pipeline/compilation.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "aip/pipeline/report.hpp"
#include "aip/support/file.hpp"
#include "aip/support/suggest.hpp"

namespace aip::pipeline {

std::vector<std::string> shipped_agent_files(const std::string& data_root) {
  std::vector<std::string> out;
  std::error_code ec;
  const std::filesystem::path dir = std::filesystem::path(data_root) / "agents";
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    if (e.path().extension() != ".aip") continue;
    // Relative to the working folder, as files given on a command line are.
    const std::string rel = std::filesystem::proximate(e.path(), ec).string();
    out.push_back(ec ? e.path().string() : rel);
  }
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

// `a, b, c`: the names to choose from, for a diagnostic.
std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

Compilation::Compilation(Options options)
    : options_(std::move(options)), own_sources_(std::make_unique<diag::SourceManager>()), sources_(own_sources_.get()) {
  find_data_root();
}

Compilation::Compilation(Options options, diag::SourceManager& sources) : options_(std::move(options)), sources_(&sources) {
  find_data_root();
}

void Compilation::find_data_root() {
  if (options_.data_root.empty()) options_.data_root = support::data_root();
  options_.sema.installed_root = options_.data_root;
}

Compilation::~Compilation() = default;

model::SemaOptions Compilation::sema_options(const AgentNeed& need) const {
  model::SemaOptions o = options_.sema;
  if (options_.shipped_agents && need.kind != AgentNeed::Kind::none) {
    o.fallback_files = shipped_agent_files(options_.data_root);
    o.fallback_unless = need.kind == AgentNeed::Kind::named ? need.name : std::string();
  }
  return o;
}

bool Compilation::finish_load(model::Model m) {
  model_ = std::make_unique<model::Model>(std::move(m));
  // A file that could not be read is reported as `cannot_open` or `input_too_large`.
  for (const diag::Diagnostic& d : diags_.diagnostics()) {
    unreadable_ = unreadable_ || d.id == diag::DiagId::cannot_open || d.id == diag::DiagId::input_too_large;
  }
  return !diags_.has_errors();
}

bool Compilation::load(const std::vector<std::string>& files, const AgentNeed& need) {
  if (model_) return false;
  return finish_load(model::analyse(files, *sources_, diags_, sema_options(need)));
}

bool Compilation::load_text(const std::string& name, const std::string& text, const AgentNeed& need) {
  if (model_) return false;
  return finish_load(model::analyse_text(name, text, *sources_, diags_, sema_options(need)));
}

planner::Domain& Compilation::domain() {
  if (!domain_) domain_ = std::make_unique<planner::Domain>(*model_);
  return *domain_;
}

const model::Problem* Compilation::problem(std::string_view name) {
  const model::Model& m = *model_;
  std::vector<std::string> names;
  for (const model::Problem& p : m.problems) names.push_back(p.name);
  if (!name.empty()) {
    if (const model::Problem* p = m.problem(name)) return p;
    if (auto s = support::closest(name, names)) diags_.report(diag::DiagId::plan_unknown_problem_suggest, {}, name, *s);
    else diags_.report(diag::DiagId::plan_unknown_problem, {}, name);
    return nullptr;
  }
  if (m.problems.size() == 1) return &m.problems.front();
  if (m.problems.empty()) {
    diags_.report(diag::DiagId::plan_no_problem, {});
  } else {
    diags_.report(diag::DiagId::plan_which_problem, {}, m.problems.size(), joined(names));
  }
  return nullptr;
}

std::vector<const model::Instance*> Compilation::agents() const {
  std::vector<const model::Instance*> out;
  for (const model::Instance& i : model_->instances) {
    if (i.is_agent) out.push_back(&i);
  }
  return out;
}

std::vector<const model::Instance*> Compilation::agents_for(const model::Problem& problem) const {
  return problem.agents.empty() ? agents() : problem.agents;
}

const model::Instance* Compilation::agent(std::string_view name) {
  const model::Instance* i = model_->instance(name);
  if (i && i->is_agent) return i;
  if (i) {
    diags_.report(diag::DiagId::translate_not_agent, i->where, name);
    return nullptr;
  }
  std::vector<std::string> names;
  for (const model::Instance* a : agents()) names.push_back(a->name);
  if (auto s = support::closest(name, names)) {
    diags_.report(diag::DiagId::translate_unknown_agent_suggest, {}, name, *s);
  } else {
    diags_.report(diag::DiagId::translate_unknown_agent, {}, name, names.empty() ? "none is defined" : joined(names));
  }
  return nullptr;
}

const Planned& Compilation::plan(const model::Problem& problem) {
  planner::Domain& d = domain();
  Planned& out = plans_.emplace_back();
  out.problem = &problem;
  out.world = planner::make_world(d, problem);
  out.result = planner::make_plan(d, out.world, planner::PlannerOptions{options_.planner, options_.planner_observer});
  if (!out.found()) report_plan_failure(diags_, out);
  return out;
}

const Translation& Compilation::translate(const Planned& planned, const model::Instance& agent,
                                          const translate::TranslateOptions& options, Report report) {
  Translation& out = translations_.emplace_back();
  out.planned = &planned;
  out.plan = translate::translate(domain(), planned.world, planned.result.plan, agent, options);
  if (report == Report::diagnostics) report_unchecked(diags_, out);
  if (report == Report::diagnostics && (!out.plan.accepted || out.plan.limit)) report_rejection(diags_, domain(), out);
  return out;
}

const codegen::Plugin* Compilation::target(std::string_view key) {
  const codegen::Registry& r = codegen::registry();
  if (const codegen::Plugin* p = r.find(key)) return p;
  std::vector<std::string> keys;
  for (const codegen::Plugin& p : r.plugins()) keys.push_back(p.key);
  if (auto s = support::closest(key, keys)) {
    diags_.report(diag::DiagId::compile_unknown_target_suggest, {}, key, *s);
  } else {
    diags_.report(diag::DiagId::compile_unknown_target, {}, key, joined(keys));
  }
  return nullptr;
}

std::optional<codegen::OptionValues> Compilation::target_options(const codegen::Plugin& target,
                                                                 const std::vector<std::string>& given) {
  std::map<std::string, std::string> pairs;
  for (const std::string& g : given) {
    const auto eq = g.find('=');
    if (eq == std::string::npos || eq == 0) {
      diags_.report(diag::DiagId::compile_bad_option_syntax, {}, g);
      return std::nullopt;
    }
    pairs[g.substr(0, eq)] = g.substr(eq + 1);
  }
  codegen::OptionValues out;
  std::string error;
  if (!codegen::Registry::check_options(target, pairs, out, error)) {
    diags_.report(diag::DiagId::compile_bad_option, {}, error);
    return std::nullopt;
  }
  return out;
}

std::optional<codegen::Output> Compilation::run_backend(const codegen::Input& in, const codegen::Plugin& target,
                                                        const codegen::OptionValues& options) {
  if (!target.writes(in.document)) {
    diags_.report(diag::DiagId::codegen_no_document, {}, target.key, codegen::to_string(in.document));
    return std::nullopt;
  }
  const std::size_t errors = diags_.error_count();
  codegen::Output out = target.make()->generate(in, options, diags_);
  if (diags_.error_count() > errors) return std::nullopt;
  return out;
}

std::optional<codegen::Output> Compilation::generate(const Planned& planned, const codegen::Plugin& target,
                                                     const codegen::OptionValues& options) {
  const codegen::Input in{codegen::Document::plan, *planned.problem, domain(), planned.world, planned.result, nullptr, *sources_};
  return run_backend(in, target, options);
}

std::optional<codegen::Output> Compilation::generate(const Translation& translation, const codegen::Plugin& target,
                                                     const codegen::OptionValues& options, codegen::Document document) {
  const Planned& planned = *translation.planned;
  if (document == codegen::Document::program && !translation.accepted()) {
    diags_.report(diag::DiagId::codegen_rejected, planned.problem->where, translation.plan.agent->name, planned.problem->name);
    return std::nullopt;
  }
  const codegen::Input in{document, *planned.problem, domain(), planned.world, planned.result, &translation.plan, *sources_};
  return run_backend(in, target, options);
}

}  // namespace aip::pipeline
