// Reading and writing temporal networks: GQR's constraint-network format and the paper's named
// notation. Readers report clang-style diagnostics and recover at the next line.
#pragma once

#include <cstddef>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/temporal/explain.hpp"

namespace aip::temporal {

enum class NetworkFormat : std::uint8_t {
  gqr,    ///< `MAXINDEX #name`, then `i j ( rel … )` lines, `.` ends a network
  named,  ///< `task1 [<, s, o] task2` lines, `#` comments, `.` ends a network
};

[[nodiscard]] std::string_view to_string(NetworkFormat f);

/// One network as read: its nodes, the constraints as written (with positions), and the network
/// they define before any propagation.
struct ParsedNetwork {
  std::string name;           ///< GQR: the text after '#' in the header; named: "" unless given
  diag::SourceRange where;    ///< the header line (GQR) or the first line of the network
  Network network;            ///< nodes and the intersection of the asserted labels
  std::vector<Assertion> assertions;
};

struct NetworkFile {
  NetworkFormat format = NetworkFormat::named;
  std::vector<ParsedNetwork> networks;
};

struct ReadLimits {
  std::size_t max_nodes = 4096;  ///< per network; a dense network of n nodes takes 2·n² bytes
  /// A file that is not UTF-8 is refused at the first bad byte (node names reach outputs and
  /// JSON). False only for a caller that checked the text itself and then marked it with
  /// non-UTF-8 bytes of its own (the REPL's assertions).
  bool require_utf8 = true;
};

/// Parses every network of a file (the format is recognised from its first significant line: a
/// lone integer starts GQR). Errors are reported to `diags`; a network with an error is still
/// returned with the constraints that could be read, so callers check `diags.has_errors()`.
[[nodiscard]] NetworkFile read_networks(const diag::SourceManager& sources, diag::FileId file,
                                        diag::DiagnosticEngine& diags, const ReadLimits& limits = {});

/// Parses a whole file as one relation set (`[<, m]`, `( < m )` or a single base), reporting
/// errors with positions; used for relations given on a command line.
[[nodiscard]] std::optional<Relation> read_relation(const diag::SourceManager& sources, diag::FileId file,
                                                    diag::DiagnosticEngine& diags);

/// True for the words the temporal commands print in place of a network (`consistent`,
/// `inconsistent`, `unknown`); a line holding only one of them is refused by the readers.
[[nodiscard]] bool is_verdict_word(std::string_view word);

/// Writes a network in GQR format: `MAXINDEX #name`, each non-universal pair i < j, then `.`.
void write_gqr(std::ostream& out, const Network& net, std::string_view name);
/// Writes a network in named notation: nodes without constraints on their own line, each
/// non-universal pair i < j as `a [rels] b`, then `.`.
void write_named(std::ostream& out, const Network& net);
/// Writes in the given format.
void write_network(std::ostream& out, NetworkFormat format, const Network& net, std::string_view name);

}  // namespace aip::temporal
