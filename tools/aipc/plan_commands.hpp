// `aipc plan`: the planner's front end.
#pragma once

#include <CLI/CLI.hpp>

#include "driver.hpp"

namespace aip::cli {

/// Adds `plan FILE… [--problem NAME]` to the app.
void add_plan_commands(CLI::App& app, Driver& driver, int& exit_code);

}  // namespace aip::cli
