// `aipc translate` and `aipc agents`: plan translation's front end.
#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

#include "aip/translate/translate.hpp"
#include "driver.hpp"
#include "plan_commands.hpp"

namespace aip::cli {

/// What translate, agents and compile read from the command line.
struct TranslateArgs {
  std::vector<std::string> files;
  std::string problem;
  std::string agent;
  std::string method = "endpoint";
  std::string format = "text";
  std::size_t max_orderings = 10'000;
  std::size_t max_frontier = 20'000;
};

/// Adds FILE…, --problem, --method, --max-orderings and --max-frontier to a command.
void add_translation_options(CLI::App* c, TranslateArgs& a);

/// Plans the problem and translates its plan for `args.agent` (a shipped one if the files do not
/// define it). Returns -1 when the agent is accepted; otherwise the exit code, with a failure to
/// load or plan printed, and a rejection's reasons (with notes at both sides) reported but not
/// printed.
int translate_problem(Driver& d, pipeline::Compilation& c, const TranslateArgs& args, const pipeline::Translation*& out);

/// Adds `translate FILE… --agent A` and `agents FILE…` to the app.
void add_translate_commands(CLI::App& app, Driver& driver, int& exit_code);

}  // namespace aip::cli
