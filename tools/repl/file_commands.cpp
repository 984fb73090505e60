// Commands that read and write files: load, save, dot.
#include <charconv>
#include <functional>
#include <sstream>

#include "aip/pipeline/compilation.hpp"
#include "aip/support/file.hpp"
#include "aip/support/output.hpp"
#include "aip/temporal/dot.hpp"
#include "aip/temporal/io/network_file.hpp"
#include "commands.hpp"

namespace aip::repl {

namespace {

using temporal::AssertionNetwork;
using temporal::NodeId;

std::string plural(std::size_t n, std::string_view word) {
  return std::to_string(n) + ' ' + std::string(word) + (n == 1 ? "" : "s");
}

// Reads a file into the session's sources; on failure reports at the word that named it.
std::optional<diag::FileId> read_file(Session& s, const Word& path) {
  if (path.text == "-") {
    s.report(diag::DiagId::repl_load_stdin, path.range);
    return std::nullopt;
  }
  diag::DiagnosticEngine diags;
  std::optional<diag::FileId> file =
      support::load_file(s.sources().files(), diags, path.text, s.options.max_input_bytes);
  if (!file) {
    for (diag::Diagnostic d : diags.diagnostics()) {
      d.range = path.range;  // load_file's errors have no position: the word that named the file is one
      s.report(d);
    }
    return std::nullopt;
  }
  return file;
}

// Writes a file whole or not at all; on failure reports at the word that named it.
bool write_file(Session& s, const Word& path, const std::function<void(std::ostream&)>& write) {
  std::ostringstream text;
  write(text);
  std::vector<std::string> inputs;
  for (diag::FileId id = 0; id < s.sources().manager().size(); ++id) inputs.push_back(s.sources().manager().file(id).path());
  if (std::optional<std::string> failure = support::write_file_atomically(path.text, text.str(), inputs)) {
    s.report(diag::DiagId::cannot_write, path.range, path.text, *failure);
    return false;
  }
  return true;
}

// The 1-based network number of `load FILE N`.
std::optional<std::size_t> network_number(Session& s, const Word& w) {
  std::size_t n = 0;
  auto [end, ec] = std::from_chars(w.text.data(), w.text.data() + w.text.size(), n);
  if (ec != std::errc() || end != w.text.data() + w.text.size() || n == 0) {
    s.report(diag::DiagId::repl_network_number, w.range, w.text);
    return std::nullopt;
  }
  return n;
}

// The network of the assertions alone (intersected per pair, nothing propagated), over the
// closure's nodes in the same order.
temporal::Network asserted_network(const AssertionNetwork& net) {
  temporal::Network out;
  for (const temporal::Node& n : net.closure().nodes()) out.add_node(n.name, n.where);
  temporal::apply_assertions(out, net.assertions());
  return out;
}

// Adds a parsed network to a copy of the session's; false (and nothing changed) if refused.
bool merge(Session& s, const temporal::ParsedNetwork& p, std::size_t& undecided) {
  AssertionNetwork merged = s.network();
  std::vector<NodeId> id;
  for (const temporal::Node& n : p.network.nodes()) id.push_back(merged.node(n.name, n.where));
  for (const temporal::Assertion& a : p.assertions) {
    AssertionNetwork::AddResult r = merged.add(id[a.from], id[a.to], a.relation, a.where);
    if (!r.accepted) {
      std::string text = p.network.node(a.from).name + ' ' + to_string(a.relation) + ' ' + p.network.node(a.to).name;
      s.report(Session::refusal(merged, r.conflict, a.where, text, Session::RefusedFrom::file));
      return false;
    }
    if (r.undecided) ++undecided;
  }
  s.replace_network(std::move(merged));
  return true;
}

// `load FILE.aip`: analyses the file and adds the network of every task in it, each subtask a
// node named TASK.LABEL, each link an assertion at its line.
void load_task_networks(Session& s, const Invocation& inv, const Word& path) {
  pipeline::Compilation c(s.compilation_options(), s.sources().files());
  const bool loaded = c.load({path.text});
  s.report(c.diagnostics().diagnostics());
  if (!loaded) {
    s.report(diag::DiagId::repl_nothing_loaded, inv.line, path.text);
    return;
  }
  s.last_aip = path.text;
  AssertionNetwork merged = s.network();
  std::size_t tasks = 0, links = 0, undecided = 0;
  for (const model::Task& t : c.model().tasks) {
    if (t.network.size() == 0) continue;
    ++tasks;
    std::vector<NodeId> id;
    for (const temporal::Node& n : t.network.nodes()) id.push_back(merged.node(t.name + "." + n.name, n.where));
    for (const temporal::Assertion& a : t.links) {
      AssertionNetwork::AddResult r = merged.add(id[a.from], id[a.to], a.relation, a.where);
      if (!r.accepted) {  // cannot happen for an analysed file: sema closed every task's network
        s.report(Session::refusal(merged, r.conflict, a.where, t.name, Session::RefusedFrom::file));
        return;
      }
      if (r.undecided) ++undecided;
      ++links;
    }
  }
  s.replace_network(std::move(merged));
  s.out() << "loaded '" << path.text << "': " << plural(tasks, "task network") << ", " << plural(links, "link")
          << "; query subtasks as TASK.LABEL\n";
  if (undecided > 0) s.report(diag::DiagId::repl_load_tasks_undecided, inv.line);
}

}  // namespace

void run_load(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 1, 2)) return;
  const Word& path = inv.args[0];
  if (path.text.ends_with(".aip")) {
    if (inv.args.size() == 2) {
      s.report(diag::DiagId::repl_load_aip_whole, inv.args[1].range);
      return;
    }
    load_task_networks(s, inv, path);
    return;
  }
  std::optional<std::size_t> wanted = 1;
  if (inv.args.size() == 2 && !(wanted = network_number(s, inv.args[1]))) return;
  std::optional<diag::FileId> file = read_file(s, path);
  if (!file) return;
  diag::DiagnosticEngine diags;
  temporal::NetworkFile parsed =
      temporal::read_networks(s.sources().manager(), *file, diags, {.max_nodes = s.options.max_network_nodes});
  s.report(diags.diagnostics());
  if (diags.has_errors()) {
    s.report(diag::DiagId::repl_nothing_loaded, inv.line, path.text);
    return;
  }
  std::size_t count = parsed.networks.size();
  if (*wanted > count) {
    s.report(diag::DiagId::repl_no_such_network, inv.args[1].range, path.text, plural(count, "network"), *wanted);
    return;
  }
  const temporal::ParsedNetwork& p = parsed.networks[*wanted - 1];
  std::size_t undecided = 0;
  if (!merge(s, p, undecided)) {
    s.report(diag::DiagId::repl_nothing_loaded, inv.line, path.text);
    return;
  }
  s.out() << "loaded ";
  if (count > 1) s.out() << "network " << *wanted << " of " << count << " of ";
  s.out() << '\'' << path.text << "': " << plural(p.assertions.size(), "assertion") << " over "
          << plural(p.network.size(), "node");
  if (count > 1 && inv.args.size() == 1) s.out() << " ('load " << path.text << " N' loads network N)";
  s.out() << '\n';
  if (undecided > 0) {
    s.report(diag::DiagId::repl_load_undecided, inv.line, plural(undecided, "assertion"));
  }
}

void run_save(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 1, 1)) return;
  const Word& path = inv.args[0];
  temporal::Network net = asserted_network(s.network());
  if (!write_file(s, path, [&](std::ostream& out) { temporal::write_named(out, net); })) return;
  s.out() << "saved " << plural(net.constraint_count(), "constraint") << " over " << plural(net.size(), "node")
          << " to '" << path.text << "'\n";
}

void run_dot(Session& s, const Invocation& inv) {
  if (!expect_args(s, inv, 0, 1)) return;
  temporal::Network asserted = asserted_network(s.network());
  temporal::DotOptions options;
  options.asserted = &asserted;
  auto write = [&](std::ostream& out) { temporal::write_dot(out, s.network().closure(), options); };
  if (inv.args.empty() || inv.args[0].text == "-") {
    write(s.out());
    return;
  }
  const Word& path = inv.args[0];
  if (!write_file(s, path, write)) return;
  s.out() << "wrote the closure of " << plural(s.network().closure().size(), "node") << " to '" << path.text
          << "'\n";
}

}  // namespace aip::repl
