// Commands that ask about pairs of nodes: ?, why, retract, and the list of assertions.
#include <algorithm>

#include "commands.hpp"

namespace aip::repl {

namespace {

using temporal::AssertionNetwork;
using temporal::NodeId;
using temporal::Relation;

bool asserted_between(const AssertionNetwork& net, NodeId a, NodeId b) {
  return std::any_of(net.assertions().begin(), net.assertions().end(), [&](const temporal::Assertion& x) {
    return (x.from == a && x.to == b) || (x.from == b && x.to == a);
  });
}

// `(asserted)`, `(inferred)`, … for the answer to `? a b`.
std::string provenance(const AssertionNetwork& net, NodeId a, NodeId b) {
  Relation r = net.query(a, b);
  if (a == b) return "(a node equals itself)";
  if (asserted_between(net, a, b)) {
    Relation as = net.asserted(a, b);
    return as == r ? "(asserted)" : "(asserted " + to_string(as) + ", narrowed by inference)";
  }
  return r.is_universal() ? "(unconstrained)" : "(inferred)";
}

std::string answer(const AssertionNetwork& net, NodeId a, NodeId b) {
  const temporal::Network& c = net.closure();
  return c.node(a).name + ' ' + to_string(net.query(a, b)) + ' ' + c.node(b).name + ' ' + provenance(net, a, b);
}

// Assertions one per line, sources lined up after them.
void write_assertions(Session& s, std::span<const std::size_t> which, std::string_view indent) {
  const AssertionNetwork& net = s.network();
  std::vector<std::string> texts;
  std::size_t width = 0;
  for (std::size_t i : which) {
    texts.push_back(Session::describe(net.closure(), net.assertions()[i]));
    width = std::max(width, texts.back().size());
  }
  for (std::size_t k = 0; k < which.size(); ++k) {
    s.out() << indent << texts[k] << std::string(width - texts[k].size() + 2, ' ') << '('
            << s.sources().describe(net.assertions()[which[k]].where) << ")\n";
  }
}

}  // namespace

void run_query(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 2, 2)) return;
  std::optional<NodeId> a = s.node(inv.args[0]);
  std::optional<NodeId> b = s.node(inv.args[1]);
  if (!a || !b) return;
  s.out() << answer(s.network(), *a, *b) << '\n';
}

void run_why(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 2, 2)) return;
  std::optional<NodeId> a = s.node(inv.args[0]);
  std::optional<NodeId> b = s.node(inv.args[1]);
  if (!a || !b) return;
  const AssertionNetwork& net = s.network();
  std::string names = "'" + inv.args[0].text + "' and '" + inv.args[1].text + "'";
  if (*a == *b) {
    s.out() << answer(net, *a, *b) << ": no assertion is needed\n";
    return;
  }
  if (net.query(*a, *b).is_universal()) {
    s.out() << answer(net, *a, *b) << ": no assertions constrain " << names << '\n';
    return;
  }
  std::vector<std::size_t> because = net.why(*a, *b);
  s.out() << answer(net, *a, *b) << " because of\n";
  write_assertions(s, because, "  ");
}

void run_retract(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 2, 2)) return;
  std::optional<NodeId> a = s.node(inv.args[0]);
  std::optional<NodeId> b = s.node(inv.args[1]);
  if (!a || !b) return;
  std::size_t removed = s.network().retract(*a, *b);
  if (removed == 0) {
    diag::SourceRange pair{inv.args[0].range.file, inv.args[0].range.begin, inv.args[1].range.end};
    s.report(diag::DiagId::repl_nothing_asserted, pair, inv.args[0].text, inv.args[1].text);
    return;
  }
  s.out() << "retracted " << removed << (removed == 1 ? " assertion" : " assertions") << " between "
          << inv.args[0].text << " and " << inv.args[1].text << '\n';
}

void run_list(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 0, 0)) return;
  const AssertionNetwork& net = s.network();
  if (net.assertions().empty()) {
    s.out() << "(no assertions)\n";
    return;
  }
  std::vector<std::size_t> all(net.assertions().size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = i;
  write_assertions(s, all, "");
}

}  // namespace aip::repl
