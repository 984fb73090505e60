// The REPL's commands as one table: name, arguments, one line of help, and the handler. A new
// command is a new row and its handler.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "session.hpp"

namespace aip::repl {

struct Invocation {
  const Word& name;             ///< the command word as typed
  std::span<const Word> args;   ///< the words after it
  diag::SourceRange line;       ///< the whole line
};

/// What the words after a command are, for tab completion.
enum class Operands : std::uint8_t { none, nodes, files, commands };

struct Command {
  std::string_view name;
  std::string_view args;  ///< synopsis of the arguments, e.g. `A B`, `FILE [N]`
  std::string_view help;  ///< one line
  Operands operands;
  void (*run)(Session&, const Invocation&);
};

[[nodiscard]] std::span<const Command> commands();
[[nodiscard]] const Command* find_command(std::string_view name);

/// Checks the number of arguments; reports `usage: NAME ARGS` and returns false when it is wrong.
bool expect_args(Session& s, const Invocation& inv, std::size_t min, std::size_t max);

// The handlers, by family (query_commands.cpp, file_commands.cpp, network_commands.cpp,
// plan_command.cpp).
void run_query(Session& s, const Invocation& inv);
void run_why(Session& s, const Invocation& inv);
void run_retract(Session& s, const Invocation& inv);
void run_list(Session& s, const Invocation& inv);
void run_load(Session& s, const Invocation& inv);
void run_plan(Session& s, const Invocation& inv);
void run_save(Session& s, const Invocation& inv);
void run_dot(Session& s, const Invocation& inv);
void run_show(Session& s, const Invocation& inv);
void run_check(Session& s, const Invocation& inv);
void run_minimal(Session& s, const Invocation& inv);
void run_clear(Session& s, const Invocation& inv);
void run_help(Session& s, const Invocation& inv);
void run_quit(Session& s, const Invocation& inv);

}  // namespace aip::repl
