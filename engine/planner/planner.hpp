// The constraint-posting planner (paper §4, Fig. 6): from a world and its goal, a hierarchical
// temporal network of task instances whose every condition is established by a causal link and
// protected from every step that could defeat it. docs/planner.md describes the algorithm.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "aip/diag/source.hpp"
#include "aip/planner/check.hpp"
#include "aip/planner/observer.hpp"
#include "aip/planner/world.hpp"

namespace aip::planner {

struct PlannerLimits {
  std::uint64_t max_nodes = 200'000;     ///< refinements tried
  std::chrono::milliseconds timeout{0};  ///< wall clock; 0: none
  std::size_t max_steps = 5'000;         ///< steps of one partial plan
  /// Where set, a flag another thread or a signal handler raises (Ctrl-C in the REPL) to stop
  /// the search: the result is a limit, "interrupted". Must outlive the search.
  const std::atomic<bool>* cancel = nullptr;
  /// Where set, a counter each refinement is added to (relaxed), for a progress display that
  /// reads it from another thread; the library never prints. Must outlive the search.
  std::atomic<std::uint64_t>* progress = nullptr;
};

/// How to plan: the limits, and who watches the search (not owned; it must outlive the call).
struct PlannerOptions {
  PlannerLimits limits;
  PlanObserver* observer = nullptr;
  /// How many of a choice point's alternatives it keeps listed (at least one): the rest are
  /// listed again once it reaches them. The search is the same whatever the number; it bounds
  /// the memory of a deep search whose conditions each have thousands of steps to reuse.
  std::size_t choices_listed = 16;
};

/// A step of a plan: a primitive or a higher-level task instance. Steps 0 and 1 are the
/// initial state (it ends before every step starts) and the goal (it starts after all end).
struct PlanStep {
  std::string name;  ///< unique in the plan: `grasp-3`, `remove-1`; "init" and "goal"
  const model::Primitive* primitive = nullptr;
  const model::Task* task = nullptr;
  int parent = -1;    ///< the higher-level step it is a subtask of, or -1
  std::string label;  ///< its subtask label in the parent task
  /// The subtask of the parent's task this step instantiates (its `label`, its line in the
  /// sources). Null for a step with no parent: the initial state and the goal, a step
  /// inserted for a condition and the problem's `perform`.
  const model::Subtask* subtask = nullptr;
  std::vector<Term> args;
  std::vector<Literal> subgoals, preconditions;
  std::vector<Effect> effects;
  std::vector<Quantified> quantified;  ///< quantified subgoals and preconditions (the goal's, for step 1)
  int reason = -1;  ///< for an inserted top step: the link it was inserted to give
};

/// `producer` gives `condition` to `consumer`; effect -1 means the initial state gives it.
struct CausalLink {
  int producer = 0;
  int effect = -1;
  int consumer = 0;
  Literal condition;
  bool active = true;  ///< false once replaced by a later establisher (a white knight)
  bool rescue = false;  ///< it gives again a condition a white knight reopened
};

/// How a threat was resolved, for the rationale.
struct Resolution {
  enum class Kind : std::uint8_t { demotion, promotion, separation, codesignation, white_knight };
  Kind kind = Kind::promotion;
  int threat = 0;  ///< the step that could defeat the link
  int link = 0;
};

[[nodiscard]] std::string_view to_string(Resolution::Kind k);

/// Two steps that could write different values to one fluent at the same instant (which no
/// execution can do), and how they were kept apart.
struct Interference {
  enum class Kind : std::uint8_t { ordered, separation, codesignation };
  Kind kind = Kind::ordered;
  int first = 0, second = 0;  ///< ordered: `first` ends before `second` ends
  int first_effect = 0, second_effect = 0;
};

[[nodiscard]] std::string_view to_string(Interference::Kind k);

struct Plan {
  std::vector<PlanStep> steps;
  std::vector<CausalLink> links;
  std::vector<Resolution> resolutions;
  std::vector<Interference> interferences;
  temporal::Network network;  ///< over steps (node i is step i), path-consistent
  VarSpace vars;
  std::vector<Term> values;  ///< every variable's binding at the end: a constant, or itself
  /// Every variable's binding before the free ones were grounded: a constant, or the variable
  /// that stands for its class (no condition chose an object for it); and the pairs of terms
  /// the plan keeps apart (separations), as bound then. Translation binds the free classes
  /// again for its agent.
  std::vector<Term> classes;
  std::vector<std::pair<Term, Term>> distinct;
};

struct PlanStats {
  std::uint64_t nodes = 0;       ///< refinements tried
  std::uint64_t backtracks = 0;  ///< refinements undone
  double milliseconds = 0;
};

struct PlanResult {
  enum class Status : std::uint8_t { found, no_plan, limit };
  Status status = Status::no_plan;
  Plan plan;              ///< found: the plan; otherwise the nearest partial plan (fewest open conditions)
  std::string failure;    ///< otherwise: which condition could not be achieved, and why
  /// Otherwise, when known: where the condition `failure` names was written (a goal's own
  /// condition in the problem; a task's or characteristic's subgoal or precondition, or the
  /// argument of a subtask it reads), or the problem's `perform` that could not be placed.
  diag::SourceRange failure_where;
  int failure_step = -1;  ///< the step whose condition that is (-1 for a goal condition, or none)
  std::string limit;      ///< for limit: which limit stopped the search
  std::size_t open = 0;   ///< open conditions left in `plan` (0 when found)
  std::vector<std::string> open_conditions;  ///< otherwise: those of the nearest partial plan
  PlanStats stats;
  CheckResult check;      ///< the independent checker's verdict on the plan found
};

/// Plans `world`: a plan whose every condition is given and protected, checked independently;
/// or, failing that, the nearest partial plan and why. Never prints.
[[nodiscard]] PlanResult make_plan(Domain& d, const World& world, const PlannerOptions& options);
[[nodiscard]] PlanResult make_plan(Domain& d, const World& world, const PlannerLimits& limits = {});

/// A term as the plan binds it: the constant of its variable's class, or the class's variable.
[[nodiscard]] Term bound(const Plan& p, Term t);
/// A term as bound in the plan: the object or value, or the variable's name.
[[nodiscard]] std::string to_string(const Domain& d, const Plan& p, const Term& t);
[[nodiscard]] std::string to_string(const Domain& d, const Plan& p, const Literal& l);
[[nodiscard]] std::string to_string(const Domain& d, const Plan& p, const Effect& e);
/// `grasp(board-7)`, `install(board-9, slot-3)`.
[[nodiscard]] std::string call_text(const Domain& d, const Plan& p, const PlanStep& s);

/// The plan as ground steps and its network, for the checker.
[[nodiscard]] GroundPlan ground(const Domain& d, const Plan& p, std::vector<GroundCondition>* goals);

}  // namespace aip::planner
