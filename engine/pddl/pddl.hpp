// PDDL in aip: read a domain and a problem into a task in the planner's representation, read
// and check plans in the IPC plan format, write them. The search is in aip/statespace.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/pddl/parse.hpp"
#include "aip/pddl/task.hpp"

namespace aip::pddl {

/// Parses both files and builds the task; nullopt after reporting if either has errors.
[[nodiscard]] std::optional<Task> load_task(const diag::SourceManager& sources, diag::FileId domain,
                                            diag::FileId problem, diag::DiagnosticEngine& diags);

/// One line of a plan: `(action arg …)`, with its place in the plan file.
struct PlanStep {
  std::string action;
  std::vector<std::string> args;
  diag::SourceRange where;
};

/// Reads a plan in the IPC format: one `(action arg …)` per line, `;` comments. Leading step
/// numbers (`0:`) and trailing durations (`[1]`) are skipped. Nullopt after a syntax error.
[[nodiscard]] std::optional<std::vector<PlanStep>> read_plan(const diag::SourceManager& sources, diag::FileId file,
                                                             diag::DiagnosticEngine& diags);

/// The IPC plan format: each step on its line, then `; cost = N (unit cost)`.
[[nodiscard]] std::string write_plan(const std::vector<std::string>& steps);

}  // namespace aip::pddl
