// Reading a PDDL domain and problem file into their syntax trees (ast.hpp).
#pragma once

#include <optional>

#include "aip/diag/diagnostic.hpp"
#include "aip/pddl/ast.hpp"

namespace aip::pddl {

/// Parses `(define (domain NAME) …)`. Reports the first syntax error, or the first feature
/// outside the STRIPS fragment (conditional effects, quantifiers, numeric fluents, durative
/// actions, derived predicates, …) as one error at its position, and returns nullopt.
/// Requirements used but not declared are accepted.
[[nodiscard]] std::optional<DomainDef> parse_domain(const diag::SourceManager& sources, diag::FileId file,
                                                    diag::DiagnosticEngine& diags);

/// Parses `(define (problem NAME) (:domain D) …)`, with the same contract.
[[nodiscard]] std::optional<ProblemDef> parse_problem(const diag::SourceManager& sources, diag::FileId file,
                                                      diag::DiagnosticEngine& diags);

}  // namespace aip::pddl
