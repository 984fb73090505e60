// Physical validation with the attributes some constraint's effect writes given by the caller,
// which computes them once for a whole translation (binding validates the plan once per
// candidate object).
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include <set>
#include <string>
#include <vector>

#include "aip/translate/physical.hpp"

namespace aip::translate::detail {

/// `physical_rejections(d, world, plan, agent)` with `written` = `written_attributes(d.model)`.
[[nodiscard]] std::vector<Rejection> physical_rejections(planner::Domain& d, const planner::World& world,
                                                         const planner::Plan& plan, const model::Instance& agent,
                                                         const std::set<std::string>& written);

}  // namespace aip::translate::detail
