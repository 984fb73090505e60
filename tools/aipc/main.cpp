// aipc: the aip compiler. Parses the command line, runs one command, maps results to exit codes.
#include <csignal>
#include <iostream>

#include <signal.h>

#include <CLI/CLI.hpp>

#include "aip/support/output.hpp"
#include "aip/version.hpp"
#include "compile_commands.hpp"
#include "driver.hpp"
#include "language_commands.hpp"
#include "pddl_commands.hpp"
#include "speak.hpp"
#include "plan_commands.hpp"
#include "temporal_commands.hpp"
#include "translate_commands.hpp"

namespace {

// SIGINT, SIGTERM, SIGHUP: no temporary file and no espeak-ng child outlives aipc; then the
// signal's own ending, so that the caller sees how aipc stopped.
extern "C" void on_fatal_signal(int signal) {
  aip::support::remove_temporary_files();
  aip::cli::stop_speaking();
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

void clean_up_on_signals() {
  struct sigaction action {};
  action.sa_handler = on_fatal_signal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGINT, SIGTERM, SIGHUP}) ::sigaction(s, &action, nullptr);
}

}  // namespace

int main(int argc, char** argv) {
  using aip::cli::Exit;
  clean_up_on_signals();
  aip::cli::Driver driver;
  int exit_code = static_cast<int>(Exit::ok);

  CLI::App app{"aipc: the compiler of aip, agent-independent task planning", "aipc"};
  app.set_version_flag("--version", std::string("aipc ") + aip::version);
  app.require_subcommand(1);
  app.fallthrough();
  auto& o = driver.options;
  app.add_option("--diagnostics", o.diagnostics, "diagnostic format: text or json")
      ->check(CLI::IsMember({"text", "json"}));
  app.add_option("--color", o.color, "colour diagnostics: auto, always or never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  app.add_option("-o,--output", o.output, "write the result to FILE (atomically) instead of standard output");
  app.add_option("--max-nodes", o.max_search_nodes, "search-node limit of each request (default: 10000000 for temporal searches, 20000 plan refinements)");
  app.add_option("--timeout", o.timeout_seconds, "time limit of each request in seconds (default: none)")
      ->check(CLI::NonNegativeNumber);
  app.add_option_function<std::string>(
         "--restarts",
         [&o](const std::string& r) {
           o.strategy.restarts = r == "none"   ? aip::temporal::Restarts::none
                                 : r == "luby" ? aip::temporal::Restarts::luby
                                               : aip::temporal::Restarts::geometric;
         },
         "how the temporal consistency search restarts: none, geometric or luby (default geometric)")
      ->check(CLI::IsMember({"none", "geometric", "luby"}));
  app.add_option("--restart-cutoff", o.strategy.cutoff, "backtracks before the first restart, or the Luby unit (default 10)")
      ->check(CLI::PositiveNumber);
  app.add_option("--seed", o.strategy.seed, "seed of the random tie-breaking after a restart (default 1)");
  app.add_flag_callback("--no-nogoods", [&o] { o.strategy.nogoods = false; }, "restart without recording nogoods");
  app.add_option("--max-input-bytes", o.max_input_bytes, "largest input file read (default 64 MiB)");
  app.add_option("--max-network-nodes", o.max_network_nodes, "largest temporal network read (default 4096 nodes)");
  app.add_option("--max-files", o.max_files, "most .aip files one run loads, imports included (default 1000)")
      ->check(CLI::PositiveNumber);
  app.add_option("--max-ancestors", o.max_ancestors, "most ancestors one characteristic may have (default 1000)")
      ->check(CLI::PositiveNumber);
  app.add_option("-I,--include", o.include_dirs, "add DIR to the folders searched for imports (repeatable)")
      ->type_name("DIR")
      ->allow_extra_args(false);
  app.add_flag("-v,--verbose", o.verbose, "also report notes such as links that closure narrows");

  aip::cli::add_language_commands(app, driver, exit_code);
  aip::cli::add_temporal_commands(app, driver, exit_code);
  aip::cli::add_plan_commands(app, driver, exit_code);
  aip::cli::add_translate_commands(app, driver, exit_code);
  aip::cli::add_compile_commands(app, driver, exit_code);
  aip::cli::add_pddl_commands(app, driver, exit_code);

  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "aipc: error: " << e.what() << "\n";
    std::cerr << "Run 'aipc --help' for usage.\n";
    return static_cast<int>(Exit::usage);
  } catch (const std::bad_alloc&) {
    std::cerr << "aipc: error: out of memory\n";
    return static_cast<int>(Exit::software);
  } catch (const std::exception& e) {
    std::cerr << "aipc: internal error: " << e.what() << "\n";
    return static_cast<int>(Exit::software);
  }
  return exit_code;
}
