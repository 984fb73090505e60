// Physical validation (paper §3.1): an agent matched against the objects of a plan. For every
// primitive step, the agent must perform the primitive (its `can`), and the preconditions of
// the agent's own constraints on that primitive that compare properties no action changes —
// an object's mass with the agent's payload, its grip width with the grip range, the reach and
// force it needs with what the agent has — must hold for the step's objects. Each check is a
// constraint declared in .aip (stdlib/agents.aip), none is special-cased here. Conditions on
// what actions change (what the agent holds, where it is) are functional, checked elsewhere.
#pragma once

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "aip/planner/planner.hpp"

namespace aip::translate {

/// One reason an agent cannot perform a plan.
struct Rejection {
  enum class Kind : std::uint8_t {
    capability,    ///< the agent does not perform a primitive
    physical,      ///< a property of an object against a capacity of the agent
    binding,       ///< no object fits a plan variable
    simultaneity,  ///< the plan needs more at one time than the agent has arms
    functional,    ///< no order of the steps keeps the agent's state and the world's right
    limit,         ///< a limit stopped the search
  };
  Kind kind = Kind::physical;
  int step = -1;                               ///< the plan step, if one
  int other = -1;                              ///< the step it conflicts with, if one
  std::string message;                         ///< `puma-560 cannot grasp(pump-27): ...`
  const model::Condition* condition = nullptr; ///< the agent's condition that fails, if any
  const model::Instance* object = nullptr;     ///< the object whose property it compares, if any
  std::string object_property;                 ///< that property
  std::string agent_property;                  ///< the agent's capacity it compares with, if any
};

[[nodiscard]] std::string_view to_string(Rejection::Kind k);

/// The attributes some constraint's effect writes: conditions that read them are functional.
[[nodiscard]] std::set<std::string> written_attributes(const model::Model& m);

/// True if the path reads one of `written`: a condition on it is functional.
[[nodiscard]] bool reads_written(const model::Path& p, const std::set<std::string>& written);

/// Every physical reason `agent` cannot perform `plan`'s primitive steps, in step order.
[[nodiscard]] std::vector<Rejection> physical_rejections(planner::Domain& d, const planner::World& world,
                                                         const planner::Plan& plan, const model::Instance& agent);

}  // namespace aip::translate
