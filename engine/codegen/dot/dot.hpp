// The dot backend's graphs (Graphviz), also what `aipc plan --format dot` and `aipc translate
// --format dot` print.
#pragma once

#include <string>

#include "aip/model/model.hpp"
#include "aip/planner/planner.hpp"
#include "aip/translate/translate.hpp"

namespace aip::codegen {

/// The hierarchical network: a cluster per higher-level step, a box per primitive, and the
/// orders between primitives ([<, m] and narrower) without those implied by others, labelled
/// with their relation sets.
[[nodiscard]] std::string plan_dot(const planner::Domain& d, const planner::PlanResult& r, const model::Problem& problem);

/// The agent-dependent schedule: one row per stage, a box per step with its arm, and the order
/// from each stage to the next.
[[nodiscard]] std::string schedule_dot(const planner::Domain& d, const model::Problem& problem, const translate::AgentPlan& r);

}  // namespace aip::codegen
