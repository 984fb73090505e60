// A sparse Allen network: labels only on the edges of a chordal graph, the constraint graph of a
// network made chordal, closed by partial path consistency (path consistency over the graph's
// triangles). For networks whose labels are all ORD-Horn that decides consistency as path
// consistency over every pair does; docs/temporal.md ("Sparse networks") gives the sources and
// what is and is not the same as the dense closure.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "aip/temporal/network.hpp"
#include "aip/temporal/path_consistency.hpp"

namespace aip::temporal {

using EdgeId = std::uint32_t;

/// The constraint graph of a network (its pairs i < j whose label is not universal) and the fill
/// edges that make it chordal, each edge with its label. Pairs that are not edges are universal
/// and stay so: nothing here stores them.
class SparseNetwork {
 public:
  struct Adjacent {
    NodeId node;
    EdgeId edge;
  };

  SparseNetwork() = default;
  /// The chordal completion of `net`'s constraint graph by elimination, least degree first
  /// (ties by the lower node), with `net`'s labels on every edge (a fill edge's label is
  /// universal until propagation narrows it).
  explicit SparseNetwork(const Network& net) : SparseNetwork(net, ~std::size_t{0}) {}
  /// As above, unless the completion would hold more than `max_edges` edges: then the network
  /// has no node (`size()` 0), and the elimination stopped as soon as that was certain, so that
  /// finding a network too dense costs little more than reading it.
  SparseNetwork(const Network& net, std::size_t max_edges);

  [[nodiscard]] std::size_t size() const { return adjacent_.size(); }
  [[nodiscard]] std::size_t edge_count() const { return ends_.size(); }
  /// Edges added to make the graph chordal (the rest carry a label of the input).
  [[nodiscard]] std::size_t fill_count() const { return fill_; }
  /// The neighbours of i, by increasing node.
  [[nodiscard]] std::span<const Adjacent> neighbours(NodeId i) const { return adjacent_[i]; }
  [[nodiscard]] std::optional<EdgeId> edge(NodeId i, NodeId j) const;
  /// The edge's nodes, the lower first.
  [[nodiscard]] Edge ends(EdgeId e) const { return ends_[e]; }
  /// The label from ends(e).first to ends(e).second.
  [[nodiscard]] Relation label(EdgeId e) const { return labels_[e]; }
  void set_label(EdgeId e, Relation r) { labels_[e] = r; }
  /// The label of (i, j), for any pair: `=` when i = j, universal when not an edge.
  [[nodiscard]] Relation get(NodeId i, NodeId j) const;
  /// Sets (i, j) to r; the pair must be an edge.
  void set(NodeId i, NodeId j, Relation r);
  /// True if the graph's elimination order (the one it was built by) is a perfect elimination
  /// ordering: every node's later neighbours are pairwise adjacent. Holds by construction; the
  /// tests ask it.
  [[nodiscard]] bool is_chordal() const;
  /// Intersects every edge's label into `net`, a network over the same nodes.
  void narrow(Network& net) const;

 private:
  std::vector<std::vector<Adjacent>> adjacent_;
  std::vector<Edge> ends_;
  std::vector<Relation> labels_;
  std::vector<NodeId> order_;  ///< the elimination order: order_[t] is the t-th node eliminated
  std::size_t fill_ = 0;
};

/// Partial path consistency: for every triangle (i, j, k) of the graph, R(i,k) ⊆ R(i,j) ∘ R(j,k).
/// The same queue as PathConsistency (lightest label first), over edges; a pair that is not an
/// edge is never read or written. Reusable: keeps its buffers across calls.
class PartialPathConsistency {
 public:
  PcOutcome enforce(SparseNetwork& net, Trail* trail = nullptr);
  /// Re-propagates from the given changed pairs (each an edge) only.
  PcOutcome propagate(SparseNetwork& net, std::span<const Edge> changed, Trail* trail = nullptr);

  [[nodiscard]] const PcStats& stats() const { return stats_; }
  /// As PathConsistency::set_stop.
  void set_stop(const Stop* stop) { stop_ = stop; }

 private:
  static constexpr std::size_t bucket_count = 36;

  PcOutcome run(SparseNetwork& net, Trail* trail);
  void reset(const SparseNetwork& net);
  void push(EdgeId e, Relation label);
  bool pop(EdgeId& e);
  void abandon();

  std::array<std::vector<EdgeId>, bucket_count> buckets_;
  std::size_t lowest_ = bucket_count;
  std::vector<std::uint8_t> queued_;  ///< per edge: 0, or 1 + the bucket of its live entry
  PcStats stats_;
  const Stop* stop_ = nullptr;
};

}  // namespace aip::temporal
