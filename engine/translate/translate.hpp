// Plan translation (paper §3): one agent-independent plan made into the plan of one agent. The
// plan's free variables are bound for the agent, the agent is matched against the objects
// (physical validation), its functional constraints are integrated with the plan and checked by
// simulating the world stage by stage (functional validation), and the agent-dependent network
// is derived by one of the paper's two methods. The result is a schedule of the primitive steps
// in stages, each stage's steps performed at the same time on different arms, or the agent's
// rejection with every reason. docs/translation.md describes the semantics.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "aip/planner/planner.hpp"
#include "aip/translate/physical.hpp"
#include "aip/translate/pose.hpp"

namespace aip::translate {

/// How the agent-dependent network is derived (§3.2).
enum class Method : std::uint8_t {
  endpoint,  ///< begin- and end-sets level by level, then depth-first search for one ordering
  closure,   ///< every primitive related to every other, then an enumeration of all orderings
};

[[nodiscard]] std::string_view to_string(Method m);

struct TranslateLimits {
  std::uint64_t max_nodes = 200'000;   ///< partial orderings tried (both methods)
  std::size_t max_orderings = 10'000;  ///< closure: complete orderings kept
  /// closure: partial orderings kept at once, one per stage of the ordering the depth-first
  /// enumeration is building (its memory)
  std::size_t max_frontier = 20'000;
  std::size_t max_candidates = 64;     ///< free-variable bindings tried, per variable
  std::chrono::milliseconds timeout{0};  ///< wall clock of one translation (binding and search); 0: none
  /// Where set, a flag another thread or a signal handler raises to stop the translation (as
  /// temporal::SearchLimits::cancel): the result is a limit, "interrupted". Must outlive the call.
  const std::atomic<bool>* cancel = nullptr;
  /// Where set, a counter each partial ordering tried is added to (relaxed), for a progress
  /// display that reads it from another thread; the library never prints. Must outlive the search.
  std::atomic<std::uint64_t>* progress = nullptr;
};

struct TranslateOptions {
  Method method = Method::endpoint;
  TranslateLimits limits;
};

/// A plan variable's object for this agent.
struct Binding {
  planner::VarId var = 0;
  std::string name;                            ///< as the plan names it: `get-new.New`
  planner::ConstId value = 0;                  ///< the object chosen
  bool free = false;                           ///< no condition of the plan chose it: translation did
  std::vector<planner::ConstId> alternatives;  ///< free: the other objects that fitted
};

/// A relation between two steps of the plan narrowed for the agent.
struct Pruning {
  int first = 0, second = 0;  ///< plan steps
  temporal::Relation before, after;
  std::string reason;
};

/// An ordering: stages of primitive steps (plan step indices), each performed at one time.
using Ordering = std::vector<std::vector<int>>;

struct TranslateStats {
  std::uint64_t nodes = 0;      ///< partial orderings tried
  std::uint64_t backtracks = 0;  ///< endpoint: orderings given up
  std::size_t orderings = 0;    ///< closure: complete viable orderings found
  double milliseconds = 0;
};

/// A value the agent's plan writes as the translation simulated it: a plan step's effect, or
/// one of the agent's own (`self.holding`, an arm's own when the fluent has the arm as its
/// second argument).
struct StateWrite {
  int step = -1;             ///< the plan step whose effect it is
  planner::Fluent fluent;    ///< ground
  planner::ConstId value = 0;
};

/// The agent-dependent plan, or the rejection.
struct AgentPlan {
  const model::Instance* agent = nullptr;
  Method method = Method::endpoint;
  bool accepted = false;
  bool limit = false;                   ///< a limit stopped the search before a verdict
  std::vector<Rejection> rejections;    ///< every reason, when rejected (and the limit, if hit)
  /// Checks that could not be made because the library binds no property to a role they need
  /// (`two hands at once are not checked for reach: no property plays role 'coordinates'`).
  std::vector<std::string> unchecked;
  /// A fixed agent's mount (`fixed_pose`), for the backends: where its base is in the world's
  /// frame, and the conversion into its own (`to_agent_frame`). Empty for a mobile agent.
  std::optional<Pose> pose;
  planner::Plan plan;                   ///< the plan as bound for the agent
  std::vector<Binding> bindings;
  int capacity = 1;                     ///< arms that act at the same time
  Ordering stages;                      ///< accepted: the schedule
  std::vector<int> arm;                 ///< per plan step: the arm of a scheduled primitive, else -1
  std::vector<std::vector<int>> arms;   ///< per plan step: every arm a scheduled primitive is done with
  /// accepted: per stage, what its steps write as it ends, each value read in the world as the
  /// stage starts (the simulation the schedule was checked by, replayed).
  std::vector<std::vector<StateWrite>> writes;
  std::vector<std::pair<int, int>> span;  ///< per plan step: its first and last stage (-1 if none)
  /// The agent-dependent network over the plan's steps: the plan's network with what the agent
  /// cannot do pruned, and (closure) the primitive relations the viable orderings realise.
  temporal::Network network;
  std::vector<Pruning> pruned;
  /// endpoint: per plan step, the primitives that can start and finish it (empty for primitives).
  std::vector<std::vector<int>> begin_set, end_set;
  /// closure: the viable orderings found, by stage count, then in the order found (the
  /// breadth-first order when none was left out)
  std::vector<Ordering> orderings;
  TranslateStats stats;
};

/// Translates `plan` (found for `world`) for `agent`.
[[nodiscard]] AgentPlan translate(planner::Domain& d, const planner::World& world, const planner::Plan& plan,
                                  const model::Instance& agent, const TranslateOptions& options = {});

/// The relations two intervals can have when they occupy stages [first1, last1] and
/// [first2, last2] of an ordering: {<, m} when one ends in a stage before the other starts;
/// overlapping relations otherwise, with the starts (and the ends) in one stage left unordered.
[[nodiscard]] temporal::Relation span_relation(std::pair<int, int> a, std::pair<int, int> b);

}  // namespace aip::translate
