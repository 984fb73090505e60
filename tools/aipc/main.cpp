// aipc: the aip compiler. Parses the command line, runs one command, maps results to exit codes.
#include <csignal>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>
#include <iostream>

#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX declares sigaction here

#include <CLI/CLI.hpp>

#include "../cli_numbers.hpp"
#include "../cli_usage.hpp"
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
  app.add_option("--color", o.color, "colour diagnostics: auto (a terminal, unless NO_COLOR is set or TERM=dumb), always or never")
      ->check(CLI::IsMember({"auto", "always", "never"}));
  app.add_option("-o,--output", o.output, "write the result to FILE (atomically) instead of standard output");
  // Limits are read strictly (support/option_values.hpp): -5, 2^64, nan or 0.0005 is an error
  // naming the option, not a wrapped count or a limit that silently means none.
  auto count = [&app](const char* name, auto& target, std::uint64_t min, std::uint64_t max, const char* help) {
    return aip::tools::add_count_option(app, name, target, min, max, help);
  };
  constexpr std::uint64_t most = std::numeric_limits<std::int64_t>::max();
  count("--max-nodes", o.max_search_nodes, 1, most,
        "search-node limit of each request, at least 1 (default: 10000000 for temporal searches, 20000 plan refinements)");
  aip::tools::add_timeout_option(
      app, "--timeout", [&o](std::chrono::milliseconds t) { o.timeout_seconds = static_cast<double>(t.count()) / 1000.0; },
      "time limit of each request in seconds, at least 0.001; 0: none (the default)");
  app.add_option_function<std::string>(
         "--restarts",
         [&o](const std::string& r) {
           o.strategy.restarts = r == "none"   ? aip::temporal::Restarts::none
                                 : r == "luby" ? aip::temporal::Restarts::luby
                                               : aip::temporal::Restarts::geometric;
         },
         "how the temporal consistency search restarts: none, geometric or luby (default geometric)")
      ->check(CLI::IsMember({"none", "geometric", "luby"}));
  count("--restart-cutoff", o.strategy.cutoff, 1, std::numeric_limits<std::uint32_t>::max(),
        "backtracks before the first restart, or the Luby unit (default 25)");
  count("--seed", o.strategy.seed, 0, std::numeric_limits<decltype(o.strategy.seed)>::max(),
        "seed of the random tie-breaking after a restart (default 1)");
  app.add_flag_callback("--no-nogoods", [&o] { o.strategy.nogoods = false; }, "restart without recording nogoods");
  app.add_option_function<std::string>(
         "--propagation",
         [&o](const std::string& p) {
           o.strategy.propagation = p == "full"      ? aip::temporal::Propagation::full
                                    : p == "partial" ? aip::temporal::Propagation::partial
                                                     : aip::temporal::Propagation::automatic;
         },
         "what the temporal consistency search propagates over: full (every pair), partial (the chordal completion "
         "of the constraint graph) or auto (partial for large sparse networks; the default)")
      ->check(CLI::IsMember({"auto", "full", "partial"}));
  count("--max-input-bytes", o.max_input_bytes, 1, std::numeric_limits<std::uint32_t>::max(),
        "largest input file read (default 64 MiB; at most 4 GiB - 1, the reach of a source position)");
  count("--max-network-nodes", o.max_network_nodes, 1, 1U << 20U,
        "largest temporal network read, at most 1048576 (default 4096 nodes)");
  count("--max-steps", o.max_steps, 1, 1U << 16U,
        "most steps of a plan and nodes of one task's expansion, at most 65536 (default 5000)");
  count("--max-declarations", o.max_declarations, 1, most,
        "most declarations, members and conditions one run's files may hold (default 1000000)");
  count("--max-files", o.max_files, 1, most, "most .aip files one run loads, imports included (default 1000)");
  count("--max-ancestors", o.max_ancestors, 1, most, "most ancestors one characteristic may have (default 1000)");
  app.add_option("-I,--include", o.include_dirs, "add DIR to the folders searched for imports (repeatable)")
      ->type_name("DIR")
      ->allow_extra_args(false);
  auto* verbose = app.add_flag("-v,--verbose", o.verbose, "also report notes such as links that closure narrows");
  app.add_flag("-q,--quiet", o.quiet, "print errors only: no warnings, no notes but those of errors, no progress")
      ->excludes(verbose);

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
    // A misspelt command or option first, with the nearest name: CLI11's own message for it
    // ("A subcommand is required") does not say which word it could not read.
    const auto unknown = aip::tools::unknown_word(app, {argv + 1, argv + argc});
    std::cerr << "aipc: error: " << (unknown ? unknown->message : e.what()) << "\n";
    std::cerr << "Run '" << (unknown ? unknown->command : "aipc") << " --help' for usage.\n";
    return static_cast<int>(Exit::usage);
  } catch (const std::bad_alloc&) {
    driver.finish();  // what was reported before, still one document
    std::cerr << "aipc: error: out of memory\n";
    return static_cast<int>(Exit::software);
  } catch (const std::exception& e) {
    driver.finish();
    std::cerr << "aipc: internal error: " << e.what() << "\n";
    return static_cast<int>(Exit::software);
  }
  driver.finish();
  return exit_code;
}
