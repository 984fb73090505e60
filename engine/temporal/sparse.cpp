// Chordal completion by elimination, and partial path consistency over its triangles.
#include "aip/temporal/sparse.hpp"

#include <algorithm>
#include <cassert>
#include <functional>
#include <queue>

#include "aip/temporal/composition.hpp"

namespace aip::temporal {

SparseNetwork::SparseNetwork(const Network& net, std::size_t max_edges) {
  const auto n = static_cast<NodeId>(net.size());
  std::vector<std::vector<NodeId>> work(n);  // the graph still being eliminated, unsorted
  std::vector<Edge> edges;
  for (NodeId i = 0; i < n; ++i) {
    for (NodeId j = i + 1; j < n; ++j) {
      if (!net.get(i, j).is_universal()) work[i].push_back(j), work[j].push_back(i), edges.emplace_back(i, j);
    }
    if (edges.size() > max_edges) return;  // nothing built yet
  }
  // Least degree first, by a heap with stale entries skipped; eliminating v makes its
  // remaining neighbours a clique (the fill edges) and leaves the graph.
  using Entry = std::pair<std::size_t, NodeId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap;
  for (NodeId i = 0; i < n; ++i) heap.emplace(work[i].size(), i);
  // Past the bound: a network of no nodes, whatever was built so far dropped.
  auto too_dense = [this] {
    order_.clear();
    fill_ = 0;
  };
  std::vector<std::uint8_t> gone(n, 0);
  std::vector<NodeId> seen(n, n);  // seen[x] == a: x is a neighbour of a (while a is scanned)
  order_.reserve(n);
  while (!heap.empty()) {
    const auto [degree, v] = heap.top();
    heap.pop();
    if (gone[v] || degree != work[v].size()) continue;
    // v's neighbours become a clique: past the bound at once if that alone would be.
    if (degree * (degree - (degree > 0 ? 1 : 0)) / 2 > max_edges || edges.size() > max_edges) {
      too_dense();
      return;
    }
    gone[v] = 1;
    order_.push_back(v);
    std::vector<NodeId> around = std::move(work[v]);
    for (NodeId a : around) std::erase(work[a], v);
    std::sort(around.begin(), around.end());
    for (std::size_t x = 0; x < around.size(); ++x) {
      const NodeId a = around[x];
      for (NodeId y : work[a]) seen[y] = a;
      for (std::size_t z = x + 1; z < around.size(); ++z) {
        const NodeId b = around[z];
        if (seen[b] == a) continue;
        work[a].push_back(b), work[b].push_back(a);
        edges.emplace_back(a, b);  // a < b: `around` is sorted
        ++fill_;
      }
    }
    for (NodeId a : around) heap.emplace(work[a].size(), a);
  }
  if (edges.size() > max_edges) {
    too_dense();
    return;
  }
  std::sort(edges.begin(), edges.end());
  adjacent_.resize(n);
  ends_ = std::move(edges);
  labels_.reserve(ends_.size());
  for (EdgeId e = 0; e < ends_.size(); ++e) {
    const auto [i, j] = ends_[e];
    labels_.push_back(net.get(i, j));
    adjacent_[i].push_back({j, e});
    adjacent_[j].push_back({i, e});
  }
  // Edges were sorted by (lower, higher): each list of a node holds its lower neighbours first
  // (in order, from the edges where it is the higher end) and then its higher ones, in order.
}

std::optional<EdgeId> SparseNetwork::edge(NodeId i, NodeId j) const {
  const std::vector<Adjacent>& row = adjacent_[i];
  auto it = std::lower_bound(row.begin(), row.end(), j, [](const Adjacent& a, NodeId x) { return a.node < x; });
  if (it == row.end() || it->node != j) return std::nullopt;
  return it->edge;
}

Relation SparseNetwork::get(NodeId i, NodeId j) const {
  if (i == j) return Base::equal;
  const std::optional<EdgeId> e = edge(i, j);
  if (!e) return Relation::universal();
  return i < j ? labels_[*e] : labels_[*e].converse();
}

void SparseNetwork::set(NodeId i, NodeId j, Relation r) {
  const std::optional<EdgeId> e = edge(i, j);
  assert(e && "SparseNetwork::set on a pair that is not an edge");
  labels_[*e] = i < j ? r : r.converse();
}

bool SparseNetwork::is_chordal() const {
  std::vector<std::size_t> position(size());
  for (std::size_t t = 0; t < order_.size(); ++t) position[order_[t]] = t;
  for (NodeId v = 0; v < size(); ++v) {
    std::vector<NodeId> later;
    for (const Adjacent& a : adjacent_[v]) {
      if (position[a.node] > position[v]) later.push_back(a.node);
    }
    for (std::size_t x = 0; x < later.size(); ++x) {
      for (std::size_t y = x + 1; y < later.size(); ++y) {
        if (!edge(later[x], later[y])) return false;
      }
    }
  }
  return order_.size() == size();
}

void SparseNetwork::narrow(Network& net) const {
  for (EdgeId e = 0; e < ends_.size(); ++e) net.constrain(ends_[e].first, ends_[e].second, labels_[e]);
}

void PartialPathConsistency::reset(const SparseNetwork& net) {
  if (queued_.size() < net.edge_count()) queued_.resize(net.edge_count(), 0);
}

void PartialPathConsistency::push(EdgeId e, Relation label) {
  std::uint8_t& q = queued_[e];
  const auto w = static_cast<std::size_t>(label_weight(label));
  if (q != 0 && q <= w + 1) return;
  q = static_cast<std::uint8_t>(w + 1);
  buckets_[w].push_back(e);
  lowest_ = std::min(lowest_, w);
}

bool PartialPathConsistency::pop(EdgeId& e) {
  while (lowest_ < bucket_count) {
    std::vector<EdgeId>& b = buckets_[lowest_];
    if (b.empty()) {
      ++lowest_;
      continue;
    }
    e = b.back();
    b.pop_back();
    if (queued_[e] != lowest_ + 1) continue;  // stale
    queued_[e] = 0;
    return true;
  }
  return false;
}

void PartialPathConsistency::abandon() {
  for (std::vector<EdgeId>& b : buckets_) {
    for (EdgeId e : b) queued_[e] = 0;
    b.clear();
  }
  lowest_ = bucket_count;
}

PcOutcome PartialPathConsistency::enforce(SparseNetwork& net, Trail* trail) {
  reset(net);
  abandon();
  for (EdgeId e = 0; e < net.edge_count(); ++e) {
    const Relation r = net.label(e);
    if (r.is_empty()) {
      abandon();
      return {false, net.ends(e), net.ends(e)};
    }
    if (!r.is_universal()) push(e, r);
  }
  return run(net, trail);
}

PcOutcome PartialPathConsistency::propagate(SparseNetwork& net, std::span<const Edge> changed, Trail* trail) {
  reset(net);
  abandon();
  for (auto [i, j] : changed) {
    if (i == j) continue;
    const std::optional<EdgeId> e = net.edge(i, j);
    assert(e && "PartialPathConsistency::propagate from a pair that is not an edge");
    const Relation r = net.label(*e);
    if (r.is_empty()) {
      abandon();
      return {false, net.ends(*e), net.ends(*e)};
    }
    push(*e, r);
  }
  return run(net, trail);
}

PcOutcome PartialPathConsistency::run(SparseNetwork& net, Trail* trail) {
  const CompositionTable& table = composition_table();
  constexpr std::uint64_t look_every = std::uint64_t{1} << 16U;
  std::uint64_t work = look_every;
  std::uint64_t revisions = 0, pops = 0, narrowings = 0;
  PcOutcome out;
  // Narrows edge `e`, read from x to y, from `old` to `now`; false if it became empty.
  auto narrow = [&](EdgeId e, NodeId x, NodeId y, Relation old, Relation now) {
    if (now == old) return true;
    ++narrowings;
    const Relation stored = x < y ? now : now.converse();  // labels are kept from the lower end
    net.set_label(e, stored);
    if (trail) trail->record(x, y, old);
    if (now.is_empty()) return false;
    push(e, stored);
    return true;
  };
  EdgeId e = 0;
  while (pop(e)) {
    const auto [i, j] = net.ends(e);
    const std::span<const SparseNetwork::Adjacent> a = net.neighbours(i), b = net.neighbours(j);
    if (stop_ != nullptr && (work += a.size() + b.size()) >= look_every) {
      work = 0;
      if (stop_->due()) {
        stats_.edges_processed += pops, stats_.revisions += revisions, stats_.narrowings += narrowings;
        abandon();
        out.consistent = false;
        out.stopped = true;
        return out;
      }
    }
    ++pops;
    const Relation rij = net.label(e);
    if (rij.is_universal()) continue;
    const Relation rji = rij.converse();
    // The common neighbours k of i and j, by merging their sorted lists: the triangles of e.
    std::size_t p = 0, q = 0;
    while (p < a.size() && q < b.size()) {
      if (a[p].node < b[q].node) {
        ++p;
        continue;
      }
      if (b[q].node < a[p].node) {
        ++q;
        continue;
      }
      const NodeId k = a[p].node;
      const EdgeId ik = a[p].edge, jk = b[q].edge;
      ++p, ++q;
      const Relation old_ik = i < k ? net.label(ik) : net.label(ik).converse();
      const Relation rjk = j < k ? net.label(jk) : net.label(jk).converse();
      const Relation rik = old_ik & table.compose(rij, rjk);
      revisions += 2;
      if (!narrow(ik, i, k, old_ik, rik)) {
        out = {false, {std::min(i, k), std::max(i, k)}, {i, j}};
        break;
      }
      if (!narrow(jk, j, k, rjk, rjk & table.compose(rji, rik))) {
        out = {false, {std::min(j, k), std::max(j, k)}, {i, j}};
        break;
      }
    }
    if (!out.consistent) break;
  }
  stats_.edges_processed += pops, stats_.revisions += revisions, stats_.narrowings += narrowings;
  if (!out.consistent) abandon();
  return out;
}

}  // namespace aip::temporal
