// The reach of a fixed agent over a plan: every position the objects it handles take.
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include <vector>

#include "aip/translate/detail/step_model.hpp"
#include "aip/translate/physical.hpp"

namespace aip::translate::detail {

/// For an agent with a mount (`fixed_pose`), a rejection for each object a step of the plan
/// handles at a position farther from the shoulder than the agent's reach: the distance, the
/// reach and the mount named, the object's (or its place's) coordinates as the object property
/// and the mount as the agent's. Empty for a mobile agent.
[[nodiscard]] std::vector<Rejection> reach_rejections(planner::Domain& d, const planner::World& world,
                                                      const PlanModel& model, const model::Instance& agent);

}  // namespace aip::translate::detail
