// The agent's constraints on one plan step, read the same way by physical validation and by the
// step model: the step's arguments as the plan binds them, the constraints of the agent's
// characteristics on its primitive, and where a path of such a constraint starts.
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aip/planner/planner.hpp"

namespace aip::translate::detail {

/// Step `s`'s arguments as `plan` binds them: a constant, or a variable no condition bound.
[[nodiscard]] std::vector<planner::Term> bound_args(const planner::Plan& plan, const planner::PlanStep& s);

/// One of the agent's constraints on a step, with the parameters the step binds to a constant.
struct StepConstraint {
  const model::Constraint* constraint = nullptr;
  std::map<std::string, planner::ConstId> params;
};

/// The agent's constraints on a step of `primitive` with arguments `args`, in the order of the
/// agent's linearisation.
[[nodiscard]] std::vector<StepConstraint> step_constraints(const model::Instance& agent,
                                                           const model::Primitive* primitive,
                                                           const std::vector<planner::Term>& args);

/// What path `p` of constraint `k` starts from on its step: the agent (`self`), an object, a
/// value, or the argument its variable names; nullopt if the step leaves that argument unbound.
[[nodiscard]] std::optional<planner::ConstId> path_root(planner::Domain& d, const model::Path& p, planner::ConstId self,
                                                        const StepConstraint& k);

}  // namespace aip::translate::detail
