// The plan validator: applies a plan's actions in order to the initial state and checks each
// precondition and, at the end, the goal. It shares nothing with the search but the task.
#pragma once

#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/pddl/pddl.hpp"

namespace aip::pddl {

/// True if `plan` is executable from the initial state of `task` and reaches its goal. False
/// after reporting the first failure at its step (an unknown action or object, a wrong arity
/// or type, a precondition that does not hold, with a note at the precondition's text) or, when
/// every step applies, the first goal literal that does not hold (at `plan_end`).
[[nodiscard]] bool validate(const Task& task, const std::vector<PlanStep>& plan, diag::SourceRange plan_end,
                            diag::DiagnosticEngine& diags);

}  // namespace aip::pddl
