// The grounded task: the atoms and actions of a PDDL task that relaxed reachability finds
// (the atoms reachable when deletes are ignored, the actions whose preconditions they meet),
// with static predicates (those no action changes) checked at grounding and folded away.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aip/pddl/task.hpp"
#include "aip/statespace/limits.hpp"

namespace aip::statespace {

using AtomId = std::uint32_t;
using ActionId = std::uint32_t;

/// One instance of a schema: preconditions that must hold (`pre`) or not hold (`pre_not`),
/// then deletes applied before adds (PDDL's semantics: an atom both added and deleted holds).
struct GroundAction {
  std::uint32_t schema = 0;
  std::vector<planner::ConstId> args;
  std::vector<AtomId> pre;
  std::vector<AtomId> pre_not;
  std::vector<AtomId> add;
  std::vector<AtomId> del;
};

struct GroundTask {
  std::vector<planner::Fluent> atoms;  ///< the reachable atoms of predicates some action changes
  std::vector<GroundAction> actions;
  std::vector<AtomId> init;            ///< atoms true at the start
  std::vector<AtomId> goal;            ///< atoms the goal needs true
  std::vector<AtomId> goal_not;        ///< atoms the goal needs false
  /// A goal literal fails in every reachable state even with deletes ignored (an unreachable
  /// atom, a false static fact, a false equality): the task is unsolvable.
  bool goal_unreachable = false;
  std::size_t static_facts = 0;        ///< initial facts of static predicates, folded away

  /// `(schema-name arg …)`, the IPC plan format's line of an action.
  [[nodiscard]] std::string name(const pddl::Task& task, ActionId a) const;
};

struct GroundResult {
  GroundTask task;
  Limit stopped = Limit::none;  ///< a limit met while grounding: `task` is incomplete
};

/// Grounds `task` by semi-naive forward chaining over the relaxed (delete-free) task. Stops at
/// `deadline` (checked every few hundred bindings) or past `max_actions` ground actions.
[[nodiscard]] GroundResult ground(const pddl::Task& task, std::chrono::steady_clock::time_point deadline,
                                  std::size_t max_actions);

}  // namespace aip::statespace
