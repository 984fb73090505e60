// `aipc translate` and `aipc agents`: plan translation's front end.
#pragma once

#include <CLI/CLI.hpp>

#include "driver.hpp"

namespace aip::cli {

/// Adds `translate FILE… --agent A` and `agents FILE…` to the app.
void add_translate_commands(CLI::App& app, Driver& driver, int& exit_code);

}  // namespace aip::cli
