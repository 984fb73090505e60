// An .aip problem as a PDDL task: the world's objects and values as typed constants, every
// primitive with the functional constraints of its patient as an action, the initial state and
// the goal; and a PDDL plan of that task mapped back to ground steps for the .aip checker.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aip/pddl/pddl.hpp"
#include "aip/planner/check.hpp"
#include "aip/planner/world.hpp"

namespace aip::pddl {

/// One exported action: a primitive expanded with its patient bound to one object (its
/// constraints are that object's), or, with `primitive` null, the goal action. Parameter i of
/// the PDDL action is variable `params[i]` of the expansion (of the world's goal variables for
/// the goal action), or an auxiliary one (an old value to delete, a value compared) when empty.
struct ExportedAction {
  std::string name;
  const model::Primitive* primitive = nullptr;
  planner::Expansion expansion;
  std::vector<std::optional<planner::VarId>> params;
};

struct Exported {
  std::string domain;   ///< the text of domain.pddl
  std::string problem;  ///< the text of problem.pddl
  std::vector<ExportedAction> actions;
  std::map<std::string, planner::ConstId> constants;  ///< PDDL name → constant
  /// Primitives exported for no object (no object's constraints give them an effect).
  std::vector<std::string> skipped;
};

/// Exports the problem `world` plans for. Every attribute is a binary predicate `(attr ?o ?v)`;
/// an effect deletes the old value it reads; an unknown value is the constant `aip-none`, which
/// satisfies no condition; an ordering between quantities is a static predicate.
[[nodiscard]] Exported export_problem(planner::Domain& d, const planner::World& world, const std::string& name);

/// A plan of the exported task as the checker's ground steps, totally ordered, with the goal's
/// conditions (bound by the goal action's arguments, when there is one). Nullopt with `error`
/// set if a step names no exported action or an unknown constant.
[[nodiscard]] std::optional<planner::GroundPlan> map_back(const planner::Domain& d, const planner::World& world,
                                                          const Exported& e, const std::vector<PlanStep>& plan,
                                                          std::vector<planner::GroundCondition>& goals, std::string& error);

}  // namespace aip::pddl
