// `aipc compile`: the compilation's steps load → plan → translate → generate, for one target.
#pragma once

#include <CLI/CLI.hpp>

#include "driver.hpp"

namespace aip::cli {

/// Adds `compile FILE… --agent A --target T [-O NAME=VALUE]…` and `--list-targets` to the app.
void add_compile_commands(CLI::App& app, Driver& driver, int& exit_code);

}  // namespace aip::cli
