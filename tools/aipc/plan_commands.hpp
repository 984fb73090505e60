// `aipc plan`: the planner's front end.
#pragma once

#include <CLI/CLI.hpp>

#include <memory>
#include <string>
#include <vector>

#include "aip/planner/planner.hpp"
#include "driver.hpp"

namespace aip::cli {

/// A problem of some files, planned.
struct Planned {
  std::unique_ptr<model::Model> model;
  std::unique_ptr<planner::Domain> domain;
  planner::World world;
  planner::PlanResult result;
  const model::Problem* problem = nullptr;
};

/// Analyses `files`, chooses the problem (`problem`, or the only one) and plans it. Returns -1
/// when a plan was found; otherwise the exit code, the reasons reported and printed.
int plan_problem(Driver& d, const std::vector<std::string>& files, const std::string& problem, Planned& out);

/// Adds `plan FILE… [--problem NAME]` to the app.
void add_plan_commands(CLI::App& app, Driver& driver, int& exit_code);

}  // namespace aip::cli
