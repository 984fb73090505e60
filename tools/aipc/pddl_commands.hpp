// `aipc pddl …`: PDDL tasks solved by the state-space search, plans validated, .aip problems exported.
#pragma once

#include <CLI/CLI.hpp>

#include "driver.hpp"

namespace aip::cli {

/// Adds the `pddl` command group to the app. `exit_code` receives the chosen command's result.
void add_pddl_commands(CLI::App& app, Driver& driver, int& exit_code);

}  // namespace aip::cli
