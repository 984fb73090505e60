// The command table.
#include "commands.hpp"

#include <array>
#include <string>

namespace aip::repl {

namespace {

constexpr std::array command_table = {
    Command{"?", "A B", "the relation between A and B in the closure, and whether it was asserted or inferred",
            Operands::nodes, run_query},
    Command{"why", "A B", "the assertions that together imply the relation between A and B", Operands::nodes,
            run_why},
    Command{"retract", "A B", "remove every assertion between A and B", Operands::nodes, run_retract},
    Command{"list", "", "the assertions in the order they were made, with where each came from", Operands::none,
            run_list},
    Command{"show", "", "the closure as a table (row [relation] column)", Operands::none, run_show},
    Command{"check", "", "decide whether the network is consistent (consistent, inconsistent or unknown)",
            Operands::none, run_check},
    Command{"minimal", "", "the minimal network: only the relations that occur in some solution", Operands::none,
            run_minimal},
    Command{"load", "FILE [N]", "add the assertions of a network file (GQR or named format; N-th network)",
            Operands::files, run_load},
    Command{"plan", "[FILE.aip] PROBLEM", "plan a problem (of the .aip file loaded last, without FILE) and add the plan's network",
            Operands::files, run_plan},
    Command{"save", "FILE", "write the assertions to FILE in named format", Operands::files, run_save},
    Command{"dot", "[FILE]", "write the closure as a Graphviz graph to FILE (standard output without one)",
            Operands::files, run_dot},
    Command{"clear", "", "remove every assertion and every node", Operands::none, run_clear},
    Command{"help", "[COMMAND]", "list the commands, or describe one", Operands::commands, run_help},
    Command{"quit", "", "end the session (so does end of input, Ctrl-D)", Operands::none, run_quit},
    Command{"exit", "", "the same as quit", Operands::none, run_quit},
};

}  // namespace

std::span<const Command> commands() { return command_table; }

const Command* find_command(std::string_view name) {
  for (const Command& c : command_table) {
    if (c.name == name) return &c;
  }
  return nullptr;
}

bool expect_args(Session& s, const Invocation& inv, std::size_t min, std::size_t max) {
  if (inv.args.size() >= min && inv.args.size() <= max) return true;
  const Command* c = find_command(inv.name.text);
  std::string usage = c ? std::string(c->name) + (c->args.empty() ? "" : " " + std::string(c->args)) : inv.name.text;
  std::string count;
  if (max == 0) count = "no arguments";
  else if (min == max) count = std::to_string(min) + (min == 1 ? " argument" : " arguments");
  else count = std::to_string(min) + (max == min + 1 ? " or " : " to ") + std::to_string(max) + " arguments";
  diag::SourceRange where = inv.name.range;
  if (inv.args.size() > max) where = {inv.args[max].range.file, inv.args[max].range.begin, inv.args.back().range.end};
  s.report(diag::DiagId::repl_arity, where, inv.name.text, count, usage);
  return false;
}

}  // namespace aip::repl
