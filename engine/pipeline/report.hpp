// Failures of the pipeline's steps as diagnostics: a plan that could not be found, a translation
// rejected or stopped at a limit.
#pragma once

#include "aip/diag/diagnostic.hpp"
#include "aip/pipeline/compilation.hpp"

namespace aip::pipeline {

/// Reports why `planned` has no plan: no plan exists, or a limit stopped the search (with the
/// nearest partial plan's failure as a note).
void report_plan_failure(diag::DiagnosticEngine& diags, const Planned& planned);

/// Reports every reason of a rejected translation as an error at the step's line, with notes at
/// the object's and the agent's values, the agent's condition and the other step; a limit as an
/// error, or a warning when the translation was accepted anyway (closure's list is incomplete).
void report_rejection(diag::DiagnosticEngine& diags, const planner::Domain& domain, const Translation& translation);

/// Warnings at the agent for the checks a translation could not make: a role they need is not bound.
void report_unchecked(diag::DiagnosticEngine& diags, const Translation& translation);

}  // namespace aip::pipeline
