// The paper's two methods of deriving the agent-dependent network (§3.2), each from the plan's
// network in `out.network` to an accepted schedule, a rejection or a limit, written into `out`.
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include "aip/translate/detail/deadline.hpp"

#include "aip/translate/detail/simulation.hpp"
#include "aip/translate/detail/step_model.hpp"
#include "aip/translate/translate.hpp"

namespace aip::translate::detail {

/// Begin- and end-sets from the primitives up, a one-armed agent's pruning level by level,
/// then a depth-first search for one viable ordering (endpoint.cpp).
void derive_by_endpoint(const PlanModel& m, const Simulation& sim, const planner::State& initial,
                        const TranslateLimits& limits, const Deadline& deadline, AgentPlan& out);

/// Every primitive related to every other, then an enumeration of every viable ordering within
/// the limits, depth-first, reported as a breadth-first one would find it (closure.cpp).
void derive_by_closure(const PlanModel& m, const Simulation& sim, const planner::State& initial,
                       const TranslateLimits& limits, const Deadline& deadline, AgentPlan& out);

}  // namespace aip::translate::detail
