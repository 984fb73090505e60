// The compilation: one procedure's sources, diagnostics, model, plans and translations, and the
// steps that join the stages, load → plan(problem) → translate(agent) → generate(target), each
// reporting into one diagnostics engine. aipc, aip-repl and the Python module are shells over it.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "aip/codegen/codegen.hpp"
#include "aip/diag/diagnostic.hpp"
#include "aip/diag/source.hpp"
#include "aip/model/model.hpp"
#include "aip/model/sema.hpp"
#include "aip/planner/planner.hpp"
#include "aip/translate/translate.hpp"

namespace aip::pipeline {

/// What a compilation will need of agents, known before its files are analysed: the shipped
/// agent models (`agents/*.aip` beside the standard library) are analysed with the files when
/// the files do not define the agent named (`named`), or define no agent at all (`any`).
struct AgentNeed {
  enum class Kind : std::uint8_t { none, named, any };
  Kind kind = Kind::none;
  std::string name;

  [[nodiscard]] static AgentNeed named(std::string agent) { return {Kind::named, std::move(agent)}; }
  [[nodiscard]] static AgentNeed any() { return {Kind::any, {}}; }
};

struct Options {
  /// -I folders, limits of analysis; `installed_root` is set from `data_root` by the compilation.
  model::SemaOptions sema;
  /// The folder holding `stdlib/` and `agents/`; empty: found (support::data_root: beside the
  /// running program's `../share/aip`, else the installed or source tree the library was built for).
  std::string data_root;
  /// Whether an AgentNeed may bring in the shipped agent models.
  bool shipped_agents = true;
  /// The planner's limits; 20,000 refinements by default, as aipc documents.
  planner::PlannerLimits planner{20'000, std::chrono::milliseconds{0}, 5'000};
  /// Told of every refinement, dead end and backtrack of each plan's search (not owned; it must
  /// outlive the compilation's plans); null: none. planner::PlanTrace prints them.
  planner::PlanObserver* planner_observer = nullptr;
};

/// A problem's agent-independent plan (found, or the nearest partial plan and why it failed).
struct Planned {
  const model::Problem* problem = nullptr;
  planner::World world;
  planner::PlanResult result;

  [[nodiscard]] bool found() const { return result.status == planner::PlanResult::Status::found; }
};

/// A plan translated for one agent: its schedule, or its rejection.
struct Translation {
  const Planned* planned = nullptr;
  translate::AgentPlan plan;

  [[nodiscard]] bool accepted() const { return plan.accepted; }
};

/// Whether a step reports its failure as diagnostics (the `agents` table reports none: it
/// tabulates every verdict).
enum class Report : std::uint8_t { diagnostics, quiet };

class Compilation {
 public:
  explicit Compilation(Options options = {});
  /// A compilation whose source texts are kept in `sources`, which outlives it (a REPL
  /// session's, which also holds the lines typed), so that positions share one numbering.
  Compilation(Options options, diag::SourceManager& sources);
  Compilation(const Compilation&) = delete;
  Compilation& operator=(const Compilation&) = delete;
  ~Compilation();

  [[nodiscard]] const Options& options() const { return options_; }
  [[nodiscard]] diag::SourceManager& sources() { return *sources_; }
  [[nodiscard]] const diag::SourceManager& sources() const { return *sources_; }
  [[nodiscard]] diag::DiagnosticEngine& diagnostics() { return diags_; }
  [[nodiscard]] const diag::DiagnosticEngine& diagnostics() const { return diags_; }

  // --- load ---------------------------------------------------------------------------------------
  /// Reads `files` and everything they import, each file once, and analyses them into the model,
  /// once (with the shipped agents when `need` calls for them). False if a file could not be
  /// read or has errors (reported). A compilation loads once; a second call is refused (false).
  bool load(const std::vector<std::string>& files, const AgentNeed& need = {});
  /// The same for one text held in memory (its imports resolve from the current folder).
  bool load_text(const std::string& name, const std::string& text, const AgentNeed& need = {});
  /// True once a load failed because an input could not be read (rather than had errors).
  [[nodiscard]] bool unreadable() const { return unreadable_; }
  [[nodiscard]] bool loaded() const { return model_ != nullptr; }
  /// The model; requires loaded().
  [[nodiscard]] const model::Model& model() const { return *model_; }
  /// The planner's view of the model, made at the first plan; requires loaded().
  [[nodiscard]] planner::Domain& domain();

  // --- choosing -----------------------------------------------------------------------------------
  /// The problem named `name`, or the only one for an empty name. nullptr, reported (with a
  /// suggestion, or the list to choose from), if there is no such problem.
  [[nodiscard]] const model::Problem* problem(std::string_view name);
  /// The agent named `name`; nullptr, reported (with a suggestion), if the model has none.
  [[nodiscard]] const model::Instance* agent(std::string_view name);
  /// Every agent of the model, in declaration order.
  [[nodiscard]] std::vector<const model::Instance*> agents() const;
  /// The agents a problem is for: those it names (`agents { … }`), else every agent.
  [[nodiscard]] std::vector<const model::Instance*> agents_for(const model::Problem& problem) const;

  // --- plan, translate, generate ------------------------------------------------------------------
  /// Plans `problem` (of this compilation's model) with the options' limits. A failure (no plan,
  /// a limit) is reported at the condition that could not be achieved.
  const Planned& plan(const model::Problem& problem);
  /// Translates a plan found by `plan` for `agent`. A rejection is reported (unless quiet) as
  /// one error per reason at the step's line, with notes at the values that decide it and up
  /// the hierarchy to the procedure's own line; a limit as an error (a warning when accepted).
  const Translation& translate(const Planned& planned, const model::Instance& agent, const translate::TranslateOptions& options,
                               Report report = Report::diagnostics);
  /// Generates `document` with `target`: Document::plan from a plan, the others from a
  /// translation (program: only an accepted one). nullopt if the backend reported an error or
  /// cannot write that document (reported).
  std::optional<codegen::Output> generate(const Planned& planned, const codegen::Plugin& target,
                                          const codegen::OptionValues& options);
  std::optional<codegen::Output> generate(const Translation& translation, const codegen::Plugin& target,
                                          const codegen::OptionValues& options,
                                          codegen::Document document = codegen::Document::program);

  /// The backend named `key`; nullptr, reported (with a suggestion or the list), if none.
  [[nodiscard]] const codegen::Plugin* target(std::string_view key);
  /// `-O NAME=VALUE` pairs checked against the target's options (defaults filled in); nullopt,
  /// reported, if one is malformed, unknown or of the wrong type.
  [[nodiscard]] std::optional<codegen::OptionValues> target_options(const codegen::Plugin& target,
                                                                    const std::vector<std::string>& given);

 private:
  void find_data_root();
  [[nodiscard]] model::SemaOptions sema_options(const AgentNeed& need) const;
  bool finish_load(model::Model m);
  std::optional<codegen::Output> run_backend(const codegen::Input& in, const codegen::Plugin& target,
                                             const codegen::OptionValues& options);

  Options options_;
  std::unique_ptr<diag::SourceManager> own_sources_;
  diag::SourceManager* sources_;
  diag::DiagnosticEngine diags_;
  std::unique_ptr<model::Model> model_;
  std::unique_ptr<planner::Domain> domain_;
  std::deque<Planned> plans_;
  std::deque<Translation> translations_;
  bool unreadable_ = false;
};

/// The shipped agent models in `data_root/agents/`, sorted, relative to the working folder (as
/// files named on a command line are).
[[nodiscard]] std::vector<std::string> shipped_agent_files(const std::string& data_root);

}  // namespace aip::pipeline
