// Path consistency for hierarchies by cliques and composition along the tree (hierarchy.hpp).
#include "aip/temporal/hierarchy.hpp"

#include <vector>

#include "aip/temporal/composition.hpp"
#include "aip/temporal/path_consistency.hpp"

namespace aip::temporal {

namespace {

HierarchyOutcome close_densely(Network& net) {
  return enforce_path_consistency(net).consistent ? HierarchyOutcome::consistent : HierarchyOutcome::inconsistent;
}

}  // namespace

HierarchyOutcome close_hierarchy(Network& net, std::span<const int> parent, const Stop* stop) {
  const auto n = static_cast<NodeId>(net.size());
  // Anything but a hierarchy as described is closed the ordinary way, so that the answer is
  // always the closure.
  if (parent.size() != n) return close_densely(net);
  for (NodeId i = 0; i < n; ++i) {
    if (i == 0 ? parent[0] != -1 : parent[i] < 0 || static_cast<NodeId>(parent[i]) >= i) return close_densely(net);
  }
  auto up = [&](NodeId i) { return static_cast<NodeId>(parent[i]); };
  for (NodeId j = 1; j < n; ++j) {
    for (NodeId i = 0; i < j; ++i) {
      const Relation r = net.get(i, j);
      if (r.is_empty()) return HierarchyOutcome::inconsistent;
      const bool in_clique = up(j) == i || (i > 0 && up(i) == up(j));
      if (!in_clique && !r.is_universal()) return close_densely(net);
    }
  }
  std::vector<std::vector<NodeId>> children(n);
  for (NodeId i = 1; i < n; ++i) children[up(i)].push_back(i);
  // Entry and exit times of a depth-first walk: a is an ancestor of x (or x) iff x's interval
  // lies in a's.
  std::vector<std::uint32_t> tin(n), tout(n);
  {
    std::uint32_t clock = 0;
    std::vector<std::pair<NodeId, std::size_t>> stack{{0, 0}};
    tin[0] = clock++;
    while (!stack.empty()) {
      auto& [v, next] = stack.back();
      if (next < children[v].size()) {
        const NodeId c = children[v][next++];
        tin[c] = clock++;
        stack.emplace_back(c, 0);
      } else {
        tout[v] = clock++;
        stack.pop_back();
      }
    }
  }
  auto ancestor = [&](NodeId a, NodeId x) { return tin[a] <= tin[x] && tout[x] <= tout[a]; };
  std::uint64_t work = 0;
  auto stopped = [&](std::uint64_t units) {
    const std::uint64_t before = work;
    work += units;
    return stop && (before >> 16) != (work >> 16) && stop->due();
  };
  // Each clique on its own: the node (0) and its children (1 … k), closed.
  PathConsistency pc;
  pc.set_stop(stop);
  for (NodeId t = 0; t < n; ++t) {
    const std::vector<NodeId>& c = children[t];
    if (c.empty()) continue;
    const auto k = static_cast<NodeId>(c.size());
    Network block(k + 1);
    for (NodeId a = 0; a < k; ++a) {
      block.set(a + 1, 0, net.get(c[a], t));
      for (NodeId b = a + 1; b < k; ++b) block.set(a + 1, b + 1, net.get(c[a], c[b]));
    }
    const PcOutcome r = pc.enforce(block);
    if (r.stopped) return HierarchyOutcome::stopped;
    if (!r.consistent) return HierarchyOutcome::inconsistent;
    for (NodeId a = 0; a < k; ++a) {
      net.set(c[a], t, block.get(a + 1, 0));
      for (NodeId b = a + 1; b < k; ++b) net.set(c[a], c[b], block.get(a + 1, b + 1));
    }
    if (stopped(std::uint64_t{k} * k * k)) return HierarchyOutcome::stopped;
  }
  // Pairs in no common clique, x < y. With p the parent of y: if p is not an ancestor of x, p
  // separates x from y; otherwise x lies below a sibling of y, and x's parent separates them.
  // Either way both labels composed are of pairs met earlier in this order (larger node first,
  // then smaller), and compositions of nonempty labels are nonempty.
  // Each label is computed as its converse, R(y,x) = R(y,via) ∘ R(via,x), so that the pass
  // reads along rows: R(p,x) from p's row, R(y,q) from y's own (q = up(x) < x, filled already
  // or in a clique), and a node's label to its parent from one array; a column read a pair
  // was a cache miss each at thousands of nodes.
  const CompositionTable& table = composition_table();
  std::vector<Relation> from_parent(n);  // R(up(x), x)
  for (NodeId x = 1; x < n; ++x) from_parent[x] = net.get(up(x), x);
  for (NodeId y = 1; y < n; ++y) {
    const NodeId p = up(y);
    const CompositionTable::Left through_p = table.left(net.get(y, p));
    for (NodeId x = 0; x < y; ++x) {
      if (x == p || (x > 0 && up(x) == p)) continue;
      const Relation r = ancestor(p, x) ? table.compose(net.get(y, up(x)), from_parent[x]) : through_p(net.get(p, x));
      net.set(y, x, r);
    }
    if (stopped(y)) return HierarchyOutcome::stopped;
  }
  return HierarchyOutcome::consistent;
}

}  // namespace aip::temporal
