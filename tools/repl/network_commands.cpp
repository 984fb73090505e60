// Commands about the whole network: show, check, minimal, clear; and help, quit.
#include <algorithm>

#include "aip/support/suggest.hpp"
#include "aip/temporal/minimal.hpp"
#include "commands.hpp"
#include "table.hpp"

namespace aip::repl {

namespace {

std::string synopsis(const Command& c) {
  return std::string(c.name) + (c.args.empty() ? "" : " " + std::string(c.args));
}

constexpr std::string_view assertion_synopsis = "A REL B";
constexpr std::string_view assertion_help =
    "assert a relation; new names make new nodes: t1 [s, o] t2, t1 ( s o ) t2, t1 < t2";

}  // namespace

void run_show(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 0, 0)) return;
  write_table(s.out(), s.network().closure());
}

void run_check(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 0, 0)) return;
  temporal::SearchResult r = temporal::decide_consistency(s.network().closure(), s.options.limits);
  s.out() << to_string(r.verdict);
  if (r.verdict == temporal::Verdict::unknown) s.out() << " (the search stopped: " << r.limit_reached << ')';
  s.out() << '\n';
}

void run_minimal(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 0, 0)) return;
  temporal::MinimalResult r = temporal::minimal_network(s.network().closure(), s.options.limits);
  switch (r.verdict) {
    case temporal::Verdict::consistent: write_table(s.out(), r.network); break;
    case temporal::Verdict::inconsistent: s.out() << "inconsistent: the network has no solution\n"; break;
    case temporal::Verdict::unknown:
      s.report(diag::DiagId::repl_minimal_unknown, inv.name.range, r.limit_reached);
      break;
  }
}

void run_clear(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 0, 0)) return;
  std::size_t assertions = s.network().assertions().size();
  std::size_t nodes = s.network().closure().size();
  s.network().clear();
  s.out() << "cleared " << assertions << (assertions == 1 ? " assertion" : " assertions") << " and " << nodes
          << (nodes == 1 ? " node" : " nodes") << '\n';
}

void run_help(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 0, 1)) return;
  std::size_t width = assertion_synopsis.size();
  for (const Command& c : commands()) width = std::max(width, synopsis(c).size());
  auto line = [&](std::string_view syn, std::string_view help) {
    s.out() << "  " << syn << std::string(width + 2 - syn.size(), ' ') << help << '\n';
  };
  if (inv.args.size() == 1) {
    const Word& w = inv.args[0];
    if (const Command* c = find_command(w.text)) {
      line(synopsis(*c), c->help);
      return;
    }
    std::vector<std::string> names;
    for (const Command& c : commands()) names.emplace_back(c.name);
    if (std::optional<std::string> near = support::closest(w.text, names, support::Slips::typing)) {
      s.report(diag::DiagId::repl_no_command_suggest, w.range, w.text, *near);
    } else {
      s.report(diag::DiagId::repl_no_command, w.range, w.text);
    }
    return;
  }
  line(assertion_synopsis, assertion_help);
  for (const Command& c : commands()) line(synopsis(c), c.help);
  s.out() << "Relations: < > = m mi o oi d di s si f fi. '#' starts a comment.\n";
}

void run_quit(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 0, 0)) return;
  s.end();
}

}  // namespace aip::repl
