// Internal to the consistency search (not installed): nogoods learnt at restarts and their
// propagation, each nogood checked when a label on one of its literals' edges narrows.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "aip/temporal/path_consistency.hpp"

namespace aip::temporal::detail {

/// "label(edge) ⊆ part": a positive decision of the search.
struct Decision {
  Edge edge;
  Relation part;
};

/// A set of decisions that no scenario satisfies together. A literal *holds* when the edge's
/// label is within the decision's part, and is *refuted* when the two are disjoint.
class Nogoods {
 public:
  explicit Nogoods(NodeId n) : n_(n) {}

  /// Records a nogood (ignored when empty or when one of the same literals is recorded).
  void add(std::vector<Decision> literals);
  [[nodiscard]] std::size_t size() const { return all_.size(); }
  [[nodiscard]] std::uint64_t literals() const { return literals_; }

  /// What the nogoods on the edges of `changed` say: a conflict when every literal of one holds,
  /// else the unit restrictions found (one literal left that neither holds nor is refuted: its
  /// edge must leave the part).
  struct Outcome {
    bool conflict = false;
    std::vector<Decision> units;  ///< edge and the part its label must lose
  };
  /// `Net` is Network or SparseNetwork.
  template <typename Net>
  Outcome propagate(const Net& net, const std::vector<Edge>& changed);

 private:
  struct Nogood {
    std::vector<Decision> literals;
    std::uint64_t seen = 0;  ///< the last propagate call that checked it
  };
  [[nodiscard]] std::size_t index(Edge e) const {
    return e.first < e.second ? std::size_t{e.first} * n_ + e.second : std::size_t{e.second} * n_ + e.first;
  }
  template <typename Net>
  static bool holds(const Net& net, const Decision& d) {
    return (net.get(d.edge.first, d.edge.second) & ~d.part).is_empty();
  }
  template <typename Net>
  static bool refuted(const Net& net, const Decision& d) {
    return (net.get(d.edge.first, d.edge.second) & d.part).is_empty();
  }

  NodeId n_;
  std::vector<Nogood> all_;
  /// Per pair with one: the nogoods with a literal on it. Few pairs have any, and a table of
  /// every pair would be allocated (hundreds of MB at thousands of nodes) before the search
  /// reads its deadline.
  std::unordered_map<std::size_t, std::vector<std::uint32_t>> on_;
  std::uint64_t literals_ = 0;
  std::uint64_t calls_ = 0;
};

}  // namespace aip::temporal::detail
