// `aipc plan`: the planner's front end.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "aip/pipeline/compilation.hpp"
#include "aip/planner/planner.hpp"
#include "driver.hpp"

namespace aip::cli {

/// Loads `files` into `c` (with the shipped agents `need` calls for), chooses the problem
/// (`problem`, or the only one) and plans it. Returns -1 with `out` set when a plan was found;
/// otherwise the exit code, the reasons reported and printed.
int plan_problem(Driver& d, pipeline::Compilation& c, const std::vector<std::string>& files, const pipeline::AgentNeed& need,
                 const std::string& problem, const pipeline::Planned*& out);

/// The plan as the CLI prints it: the hierarchy, each step under its parent, then the relations
/// between siblings.
[[nodiscard]] std::string plan_text(const planner::Domain& d, const planner::PlanResult& r, const model::Problem& problem);

/// Adds `plan FILE… [--problem NAME]` to the app.
void add_plan_commands(CLI::App& app, Driver& driver, int& exit_code);

}  // namespace aip::cli
