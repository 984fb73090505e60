// An incrementally maintained temporal network: what was asserted, and what it implies.
// The REPL's session is one. (A task's network in the language is closed on definition by
// path consistency and the search directly: nothing is asserted or retracted there.)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "aip/temporal/explain.hpp"
#include "aip/temporal/path_consistency.hpp"

namespace aip::temporal {

/// Keeps the assertions and their path-consistent closure. Invariant: the closure is the
/// path-consistent closure of exactly the kept assertions, and they are not known inconsistent.
class AssertionNetwork {
 public:
  struct AddResult {
    bool accepted = false;
    /// When refused: the assertions (indices into assertions(), plus `assertions().size()` for
    /// the refused one) that together cannot hold.
    std::vector<std::size_t> conflict;
    /// When accepted: true if the search could not decide global consistency within the limits
    /// (path consistency holds; the network may still be inconsistent).
    bool undecided = false;
  };

  explicit AssertionNetwork(SearchLimits limits = {}) : limits_(limits) {}

  /// The node named `name`, added if new.
  NodeId node(const std::string& name, diag::SourceRange where = {});
  [[nodiscard]] std::optional<NodeId> find(const std::string& name) const { return closure_.find(name); }

  /// Asserts `a r b`. Propagates from that pair only; if the network would become inconsistent,
  /// refuses it, leaves everything as it was and names the conflicting assertions.
  AddResult add(NodeId a, NodeId b, Relation r, diag::SourceRange where = {});
  /// Removes every assertion between a and b (either direction) and returns how many there were.
  /// The closure is recomputed from the remaining assertions.
  std::size_t retract(NodeId a, NodeId b);
  /// Removes everything, nodes included.
  void clear();

  /// The implied relation between a and b (path-consistent closure).
  [[nodiscard]] Relation query(NodeId a, NodeId b) const { return closure_.get(a, b); }
  /// The asserted relation between a and b (intersection of assertions), universal if none.
  [[nodiscard]] Relation asserted(NodeId a, NodeId b) const;
  /// An irreducible set of assertions that implies query(a, b).
  [[nodiscard]] std::vector<std::size_t> why(NodeId a, NodeId b) const;

  [[nodiscard]] const Network& closure() const { return closure_; }
  [[nodiscard]] const std::vector<Assertion>& assertions() const { return assertions_; }
  [[nodiscard]] const SearchLimits& limits() const { return limits_; }

 private:
  void recompute();

  SearchLimits limits_;
  std::vector<Assertion> assertions_;
  Network closure_;
  PathConsistency pc_;
  Trail trail_;
};

}  // namespace aip::temporal
