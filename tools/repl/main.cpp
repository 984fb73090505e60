// aip-repl: assert Allen relations between tasks, ask what they imply and why. Interactive on a
// terminal (line editing, history, completion); a plain script reader when piped.
#include <signal.h>  // NOLINT(modernize-deprecated-headers): POSIX declares sigaction here
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <limits>
#include <new>
#include <optional>
#include <type_traits>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>

#include "aip/support/file.hpp"
#include "../cli_numbers.hpp"
#include "../cli_usage.hpp"
#include "aip/support/output.hpp"
#include "aip/version.hpp"
#include "line_editor.hpp"
#include "session.hpp"

namespace {

// SIGTERM and SIGHUP (and SIGINT when no terminal reads it): the temporary file of a `save` or
// `dot` in progress is removed, then the signal ends the program as it would have.
extern "C" void on_fatal_signal(int signal) {
  aip::support::remove_temporary_files();
  ::signal(signal, SIG_DFL);
  ::raise(signal);
}

void clean_up_on_signals(bool interactive) {
  struct sigaction action {};
  action.sa_handler = on_fatal_signal;
  sigemptyset(&action.sa_mask);
  for (int s : {SIGTERM, SIGHUP}) ::sigaction(s, &action, nullptr);
  if (!interactive) ::sigaction(SIGINT, &action, nullptr);
}

// Exit statuses besides 0 (no command failed) and 1 (some command reported an error); docs/repl.md.
constexpr int exit_usage = 64;         // EX_USAGE: a bad command line
constexpr int exit_software = 70;      // EX_SOFTWARE: memory ran out, or an internal error
constexpr int exit_cannot_write = 73;  // EX_CANTCREAT: standard output could not be written

struct Flags {
  std::uint64_t max_nodes = aip::temporal::SearchLimits{}.max_nodes;
  std::chrono::milliseconds timeout{0};
  std::size_t max_input_bytes = aip::repl::SessionOptions{}.max_input_bytes;
  std::size_t max_network_nodes = aip::repl::SessionOptions{}.max_network_nodes;
  std::size_t max_steps = aip::repl::SessionOptions{}.max_steps;
  std::size_t max_declarations = aip::repl::SessionOptions{}.max_declarations;
  std::size_t max_files = aip::repl::SessionOptions{}.max_files;
  std::size_t max_ancestors = aip::repl::SessionOptions{}.max_ancestors;
  bool no_history = false;
};

std::string history_file(const Flags& flags) {
  const char* home = std::getenv("HOME");
  if (flags.no_history || home == nullptr || *home == '\0') return {};
  return std::string(home) + "/.aip_history";
}

int run_script(aip::repl::Session& session) {
  std::string line;
  while (std::getline(std::cin, line)) {
    if (!session.execute(std::move(line))) break;
  }
  return session.exit_status();
}

int run_interactive(aip::repl::Session& session, const Flags& flags) {
  aip::repl::LineEditor editor(history_file(flags), [&session](std::string_view before, std::string_view word) {
    return session.complete(before, word);
  });
  std::cout << "aip-repl " << aip::version
            << ": Allen interval networks. 'help' lists the commands; Ctrl-D ends the session.\n";
  while (std::optional<std::string> line = editor.read("aip> ")) {
    if (!session.execute(std::move(*line))) return session.exit_status();
  }
  std::cout << '\n';
  return session.exit_status();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"aip-repl: an interactive shell over aip's temporal networks (Allen's interval algebra).\n"
               "Reads commands from standard input; without a terminal it runs them as a script,\n"
               "without prompt or banner, and exits with status 1 if any command failed.",
               "aip-repl"};
  app.footer("Inside, 'help' lists the commands. See docs/repl.md.");
  Flags flags;
  // Limits are read strictly, as aipc reads them (support/option_values.hpp).
  auto count = [&app](const char* name, auto& target, std::uint64_t max, const char* help) {
    return aip::tools::add_count_option(app, name, target, 1, max, help + fmt::format(" (default {})", target));
  };
  count("--max-nodes", flags.max_nodes, std::numeric_limits<std::int64_t>::max(),
        "search nodes a consistency search may try before it answers unknown");
  aip::tools::add_timeout_option(
      app, "--timeout", [&flags](std::chrono::milliseconds t) { flags.timeout = t; },
      "seconds a search may take before it answers unknown, at least 0.001 (default 0: none)");
  count("--max-input-bytes", flags.max_input_bytes, std::numeric_limits<std::uint32_t>::max(),
        "larger files are not loaded");
  count("--max-network-nodes", flags.max_network_nodes, 1U << 20U, "networks with more nodes are not loaded");
  count("--max-steps", flags.max_steps, 1U << 16U, "most steps of a plan and nodes of one task's expansion, at most 65536");
  const std::uint64_t most = std::numeric_limits<std::uint32_t>::max();
  count("--max-declarations", flags.max_declarations, most, "most declarations, members and conditions loaded .aip files may hold");
  count("--max-files", flags.max_files, most, "most .aip files one load or plan reads, imports included");
  count("--max-ancestors", flags.max_ancestors, most, "most ancestors one characteristic may have");
  app.add_flag("--no-history", flags.no_history, "do not read or write ~/.aip_history");
  std::vector<std::string> include_dirs;
  app.add_option("-I,--include", include_dirs, "add DIR to the folders searched for imports of .aip files")
      ->type_name("DIR")
      ->allow_extra_args(false);
  app.set_version_flag("--version", std::string("aip-repl ") + aip::version);
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {  // CLI11's own codes (104, 105, 109, ...) are not documented ones
    const auto unknown = aip::tools::unknown_word(app, {argv + 1, argv + argc});
    std::cerr << "aip-repl: error: " << (unknown ? unknown->message : e.what()) << "\nRun 'aip-repl --help' for usage.\n";
    return exit_usage;
  }

  bool interactive = isatty(STDIN_FILENO) != 0;
  clean_up_on_signals(interactive);
  aip::repl::SessionOptions options;
  options.limits.max_nodes = flags.max_nodes;
  options.limits.timeout = flags.timeout;
  if (interactive) options.limits.cancel = &aip::repl::LineEditor::interrupt_flag();  // Ctrl-C stops a command
  options.max_input_bytes = flags.max_input_bytes;
  options.max_network_nodes = flags.max_network_nodes;
  options.max_steps = flags.max_steps;
  options.max_declarations = flags.max_declarations;
  options.max_files = flags.max_files;
  options.max_ancestors = flags.max_ancestors;
  options.include_dirs = include_dirs;
  options.data_root = aip::support::data_root();
  options.style.positions = !interactive;
  options.style.color = interactive && aip::tools::use_color("auto", STDERR_FILENO);
  aip::repl::Session session(options, std::cout, std::cerr);
  int status = 0;
  try {
    status = interactive ? run_interactive(session, flags) : run_script(session);
  } catch (const std::bad_alloc&) {  // e.g. `load FILE.aip` of a large file under `ulimit -v`
    aip::support::remove_temporary_files();
    std::cerr << "aip-repl: error: out of memory\n";
    return exit_software;
  } catch (const std::exception& e) {
    aip::support::remove_temporary_files();
    std::cerr << "aip-repl: internal error: " << e.what() << '\n';
    return exit_software;
  }
  // Answers that could not be written are a failed session, not a quiet exit 0.
  errno = 0;
  std::cout.flush();
  if (!std::cout) {
    std::cerr << "aip-repl: error: cannot write standard output: " << (errno != 0 ? std::strerror(errno) : "write error")
              << '\n';
    return exit_cannot_write;
  }
  return status;
}
