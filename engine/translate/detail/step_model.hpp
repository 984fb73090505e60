// The step model: what each step of a plan reads and writes for one agent, how many arms it
// needs, and where it sits in the hierarchy, computed once before any ordering is tried.
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "aip/planner/check.hpp"
#include "aip/planner/planner.hpp"

namespace aip::translate::detail {

/// A path of an agent constraint with its root resolved for one step: `self.holding`,
/// `O?.location` with O? the step's object, a value.
struct RootedPath {
  std::optional<planner::ConstId> root;  ///< nullopt: a variable the step does not bind
  std::vector<planner::Symbol> attrs;
  const model::Path* path = nullptr;
  bool per_arm = false;  ///< starts at the agent with a property each arm has its own of
};

/// One of the agent's functional conditions or effects on one step.
struct AgentRule {
  const model::Condition* condition = nullptr;
  RootedPath lhs, rhs;
};

/// Everything the simulation needs of one plan step.
struct StepModel {
  std::vector<planner::GroundCondition> conditions;          ///< the plan's, at its start
  std::vector<std::pair<planner::Fluent, planner::ConstId>> effects;  ///< the plan's, at its end
  std::vector<AgentRule> agent_conditions;                   ///< the agent's functional preconditions
  std::vector<AgentRule> agent_effects;
  std::string call;
  int hands = 1;  ///< arms it occupies: its object's hands-needed
  /// It writes state of the whole agent (`self.location`): it moves the agent, so nothing else
  /// can be done during it.
  bool moves_agent = false;
  std::optional<planner::ConstId> patient;  ///< the object it acts on (its first argument), if bound
};

/// What translation may insert to set a held object down at its stowage and take it up again
/// (docs/translation.md, "Setting a held object down"): the agent's own carry, release and
/// grasp on that object, as steps of `PlanModel::inserted`.
struct Stowage {
  planner::ConstId place = 0;  ///< where it is set down: the object's value for role `stowage`
  int carry_there = -1;        ///< carry(O, place)
  int release = -1;            ///< release(O)
  int grasp = -1;              ///< grasp(O), at the stowage
  /// Per place it may have been set down from (where it was, or where a step of the plan puts
  /// it): the carry that takes it back there.
  std::map<planner::ConstId, int> carry_back;
};

/// The plan and the agent as the simulation and both methods read them. Built once by
/// `model_plan`; nothing changes it afterwards.
struct PlanModel {
  const planner::Plan* plan = nullptr;  ///< as bound for the agent
  const model::Instance* agent = nullptr;
  int capacity = 1;                           ///< the agent's arms
  std::vector<planner::GroundCondition> goals;
  std::vector<StepModel> steps;               ///< per plan step (the initial state's and the goal's empty)
  std::vector<int> primitives;                ///< plan steps of the primitives, in plan order
  std::vector<std::vector<int>> ancestors;    ///< per plan step, nearest first
  std::vector<std::vector<int>> children;     ///< per plan step + 1 (0: the top): its subtasks
  /// The parents (-1: the top), deepest first: the order in which the paper's method works up
  /// from the level above the primitives.
  std::vector<int> levels;
  std::set<planner::Symbol> per_arm;          ///< agent properties each arm has its own of
  std::vector<planner::ConstId> arm_consts;   ///< per arm: the constant that names it in a fluent
  std::optional<planner::Symbol> location;    ///< the property of role `location`, if bound
  std::optional<double> reach;                ///< the agent's reach, metres, if it gives one
  std::optional<planner::Symbol> coordinates; ///< the property of role `coordinates`, if bound
  std::optional<planner::Symbol> holding;     ///< the property of role `holding`, if bound
  planner::ConstId self = 0;                  ///< the agent as a constant
  /// A mobile agent's own move (docs/translation.md, "Refinement for a mobile agent"): a
  /// primitive of one parameter, a place, that an agent constraint's main effect makes the
  /// agent's `location`. Null for a mounted agent, or one that cannot move itself; translation
  /// then inserts no moves.
  const model::Primitive* move = nullptr;
  /// Per object that has parts: its parts at any depth (`Domain::parts`; null without role
  /// `location`). A part goes where its whole is carried.
  const std::unordered_map<planner::ConstId, std::vector<planner::ConstId>>* parts = nullptr;
  /// Steps translation may insert, not of the plan: step `planned + i` is
  /// `inserted[i]`, modelled in `steps` after the plan's own, with no ancestors. Each has
  /// constant arguments and ground conditions and effects.
  std::vector<planner::PlanStep> inserted;
  /// Per object the plan acts on that has a stowage the agent can set it down at.
  std::unordered_map<planner::ConstId, Stowage> stowage;

  /// The plan's steps as it was modelled (the agent's plan that `plan` points at grows by the
  /// steps translation inserts once an ordering is accepted).
  std::size_t planned = 0;

  [[nodiscard]] bool is_inserted(int s) const { return static_cast<std::size_t>(s) >= planned; }
  [[nodiscard]] const planner::PlanStep& step(int s) const {
    return static_cast<std::size_t>(s) < planned ? plan->steps[static_cast<std::size_t>(s)] : inserted[static_cast<std::size_t>(s) - planned];
  }
  [[nodiscard]] const StepModel& of(int s) const { return steps[static_cast<std::size_t>(s)]; }
  [[nodiscard]] bool is_primitive(int s) const { return step(s).primitive != nullptr; }
  /// The subtasks of `parent` (-1: the top steps).
  [[nodiscard]] const std::vector<int>& children_of(int parent) const {
    return children[static_cast<std::size_t>(parent + 1)];
  }
  /// True if one of x and y is an ancestor of the other.
  [[nodiscard]] bool related(int x, int y) const;
  /// Where the agent is: the fluent of its `location` (only with that role bound).
  [[nodiscard]] planner::Fluent agent_location() const {
    return planner::Fluent{*location, {planner::Term::constant(self)}};
  }
  /// The object step `s` acts on (its first argument), if the plan binds it.
  [[nodiscard]] std::optional<planner::ConstId> patient(int s) const { return of(s).patient; }
  /// `grasp-1 grasp(w1)`: the step's name and call, as failures name it.
  [[nodiscard]] std::string name(int s) const;
};

/// The agent's arms (the property of role `arms`, at least 1).
[[nodiscard]] int capacity(const model::Model& m, const model::Instance& agent);

/// The checks `model` cannot make for want of a role the library does not bind, each saying
/// which role; empty when every check it needs can be made.
[[nodiscard]] std::vector<std::string> unchecked_roles(const model::Model& lib, const PlanModel& model);

/// Models every step of `plan` (bound for `agent`, found for `world`); `written` is
/// `written_attributes(d.model)`.
[[nodiscard]] PlanModel model_plan(planner::Domain& d, const planner::World& world, const planner::Plan& plan,
                                   const model::Instance& agent, const std::set<std::string>& written);

}  // namespace aip::translate::detail
