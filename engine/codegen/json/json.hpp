// The json backend's documents, also what `aipc plan --format json` and `aipc translate
// --format json` print. The schema is docs/schema/plan.schema.json.
#pragma once

#include <string>

#include "aip/diag/source.hpp"
#include "aip/model/model.hpp"
#include "aip/planner/planner.hpp"
#include "aip/translate/translate.hpp"

namespace aip::codegen {

/// The agent-independent plan: steps (with parent, bindings and declaration), active causal
/// links, every non-universal relation between two steps, threat resolutions, interferences.
[[nodiscard]] std::string plan_json(const planner::Domain& d, const planner::PlanResult& r, const model::Problem& problem,
                                    const diag::SourceManager& sources);

/// A translation, accepted or rejected: bindings, stages with each step's arm, trace and
/// source, the relations narrowed, endpoint sets or closure's count, rejections, search figures.
[[nodiscard]] std::string translation_json(const planner::Domain& d, const model::Problem& problem,
                                           const translate::AgentPlan& r, const diag::SourceManager& sources);

}  // namespace aip::codegen
