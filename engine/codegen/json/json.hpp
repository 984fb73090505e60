// The json backend's documents, also what `aipc plan --format json` and `aipc translate
// --format json` print. The schema is docs/schema/plan.schema.json.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "aip/diag/source.hpp"
#include "aip/model/model.hpp"
#include "aip/planner/planner.hpp"
#include "aip/translate/translate.hpp"

namespace aip::codegen {

/// The version of the JSON documents' form (`aip-plan`, `aip-translation`, `aip-compile`,
/// `aip-agents`), written in each as `version` beside its `format`; raised whenever a field's
/// meaning, name or kind changes (docs/backends.md lists the changes).
inline constexpr int json_version = 2;

/// The agent-independent plan: steps (with parent, bindings and declaration), active causal
/// links, every non-universal relation between two steps, threat resolutions, interferences.
[[nodiscard]] std::string plan_json(const planner::Domain& d, const planner::PlanResult& r, const model::Problem& problem,
                                    const diag::SourceManager& sources);

/// A translation, accepted or rejected: bindings, stages with each step's arm, trace and
/// source, the relations narrowed, endpoint sets or closure's count, rejections, search figures.
[[nodiscard]] std::string translation_json(const planner::Domain& d, const model::Problem& problem,
                                           const translate::AgentPlan& r, const diag::SourceManager& sources);

/// One agent's verdict on a plan, a row of `aipc agents`.
struct AgentVerdict {
  std::string agent;
  std::string verdict;  ///< accepted, rejected or unknown
  std::size_t steps = 0, stages = 0, concurrent_stages = 0;
  int arms = 1;
  std::string reason;  ///< rejected: the first reason (and how many more)
};

/// The verdict of every agent on one problem's plan, translated by `method`.
[[nodiscard]] std::string agents_json(const model::Problem& problem, std::string_view method,
                                      const std::vector<AgentVerdict>& verdicts);

}  // namespace aip::codegen
