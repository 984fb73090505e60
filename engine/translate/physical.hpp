// Physical validation (paper §3.1): an agent matched against the objects of a plan. For every
// primitive step, the agent must perform the primitive (its `can`), and the preconditions of
// the agent's own constraints on that primitive that compare properties no action changes —
// an object's mass with the agent's payload, its grip width with the grip range, the reach and
// force it needs with what the agent has — must hold for the step's objects. Each check is a
// constraint declared in .aip (stdlib/agents.aip), none is special-cased here. Conditions on
// what actions change (what the agent holds, where it is) are functional, checked elsewhere.
#pragma once

#include <string>
#include <vector>

#include "aip/planner/planner.hpp"

namespace aip::translate {

/// One reason an agent cannot perform a plan.
struct Rejection {
  int step = 0;                                ///< the plan step
  std::string message;                         ///< `puma-560 cannot grasp(pump-27): ...`
  const model::Condition* condition = nullptr; ///< the agent's condition that fails, if any
  const model::Instance* object = nullptr;     ///< the object whose property it compares, if any
};

/// Every physical reason `agent` cannot perform `plan`'s primitive steps, in step order.
[[nodiscard]] std::vector<Rejection> physical_rejections(planner::Domain& d, const planner::World& world,
                                                         const planner::Plan& plan, const model::Instance& agent);

}  // namespace aip::translate
