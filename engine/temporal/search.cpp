// Backtracking search for a consistent scenario. Each search node picks a label outside ORD-Horn,
// splits it and propagates; once every label is ORD-Horn, path consistency has decided
// consistency, and a scenario is read off by fixing labels one base at a time.
#include "aip/temporal/search.hpp"

#include <array>
#include <optional>

#include "aip/temporal/subclass.hpp"

namespace aip::temporal {

std::string_view to_string(Verdict v) {
  switch (v) {
    case Verdict::consistent: return "consistent";
    case Verdict::inconsistent: return "inconsistent";
    case Verdict::unknown: return "unknown";
  }
  return "unknown";
}

SearchBudget::SearchBudget(const SearchLimits& limits)
    : nodes_left_(limits.max_nodes),
      deadline_(std::chrono::steady_clock::now() + limits.timeout),
      timed_(limits.timeout.count() > 0) {}

bool SearchBudget::spend() {
  if (!exhausted_.empty()) return false;
  if (nodes_left_ == 0) {
    exhausted_ = "search-node limit reached";
    return false;
  }
  --nodes_left_;
  // Reading the clock costs about as much as a node of a small network: look every 16 nodes
  // (on large networks a node costs milliseconds, so a coarser look would overrun the limit).
  if (timed_ && (nodes_left_ & 0xFU) == 0 && std::chrono::steady_clock::now() >= deadline_) {
    exhausted_ = "time limit reached";
    return false;
  }
  return true;
}

namespace {

// The search proper. Variables are the pairs whose label is outside ORD-Horn. Each decision
// takes one such pair and branches two ways (Nebel 1997's splitting, in the binary form of
// GQR): first the largest ORD-Horn part of its label, then the rest of the label, which may
// still need splitting later. Path consistency runs after every decision.
//
// The pair chosen is the one with the lightest label (label_weight: the most restrictive one)
// relative to how often it took part in failures: every time propagation empties a label, the
// three pairs of the triangle that emptied it count one more conflict, and a pair's score is
// weight / conflicts — the dom/wdeg idea of Boussemart et al. (2004), with label weights for
// domain sizes, as in GQR. The search so learns where the network is over-constrained and
// turns there first; on the hard A(n, d, 6.5) networks that cuts the nodes by an order of
// magnitude against choosing by label alone.
class Searcher {
 public:
  Searcher(Network& net, SearchBudget& budget, SearchStats& stats)
      : net_(net), budget_(budget), stats_(stats), splitter_(ord_horn_splitter()), horn_(ord_horn_class()),
        n_(static_cast<NodeId>(net.size())) {}

  /// Refines labels to ORD-Horn until all are. Precondition: the network is path-consistent.
  /// nullopt: a limit stopped it.
  std::optional<bool> refine_to_ord_horn() {
    listed_.assign(std::size_t{n_} * n_, 0);
    conflicts_.assign(std::size_t{n_} * n_, 1);
    for (NodeId i = 0; i < n_; ++i) {
      for (NodeId j = i + 1; j < n_; ++j) list({i, j});
    }
    struct Frame {
      Edge edge;
      Relation part, rest;  // the two branches
      int tried;            // branches tried so far
      std::size_t mark;
    };
    std::vector<Frame> stack;
    while (true) {
      std::optional<Edge> e = select();
      if (!e) return true;
      Relation label = net_.get(e->first, e->second);
      Relation part = splitter_.split(label).front();
      stack.push_back({*e, part, label & ~part, 0, trail_.mark()});
      while (!try_next(stack.back())) {
        if (!budget_.exhausted().empty()) return std::nullopt;
        stack.pop_back();
        if (stack.empty()) return false;
        ++stats_.backtracks;
      }
    }
  }

  /// Fixes every label to one base relation. Precondition: all labels ORD-Horn and the network
  /// path-consistent, so path consistency decides each step and one base always works.
  std::optional<bool> fix_scenario() {
    for (NodeId i = 0; i < n_; ++i) {
      for (NodeId j = i + 1; j < n_; ++j) {
        Relation label = net_.get(i, j);
        if (label.is_base()) continue;
        bool fixed = false;
        for (Base b : label) {
          if (!budget_.spend()) return std::nullopt;
          ++stats_.nodes;
          std::size_t mark = trail_.mark();
          if (assign({i, j}, b)) {
            fixed = true;
            break;
          }
          trail_.undo_to(net_, mark);
        }
        if (!fixed) return false;  // cannot happen on a path-consistent ORD-Horn network
      }
    }
    return true;
  }

  PathConsistency& pc() { return pc_; }

 private:
  [[nodiscard]] std::size_t index(NodeId i, NodeId j) const {
    return i < j ? std::size_t{i} * n_ + j : std::size_t{j} * n_ + i;
  }

  // Keeps `open_` a superset of the pairs outside ORD-Horn: a pair joins once its label leaves
  // the class and stays (a later undo may bring it back in; select skips it then).
  void list(Edge e) {
    std::uint8_t& listed = listed_[index(e.first, e.second)];
    if (!listed && !horn_.contains(net_.get(e.first, e.second))) listed = 1, open_.push_back(e);
  }

  // The open pair with the least label weight per conflict; the first listed on ties.
  [[nodiscard]] std::optional<Edge> select() const {
    std::optional<Edge> best;
    std::uint64_t best_weight = 0, best_conflicts = 1;
    for (Edge e : open_) {
      Relation r = net_.get(e.first, e.second);
      if (horn_.contains(r)) continue;
      auto weight = static_cast<std::uint64_t>(label_weight(r));
      std::uint64_t conflicts = conflicts_[index(e.first, e.second)];
      if (!best || weight * best_conflicts < best_weight * conflicts) {
        best = e, best_weight = weight, best_conflicts = conflicts;
      }
    }
    return best;
  }

  bool assign(Edge e, Relation r) {
    std::size_t mark = trail_.mark();
    trail_.record(e.first, e.second, net_.get(e.first, e.second));
    net_.set(e.first, e.second, r);
    std::array<Edge, 1> changed = {e};
    PcOutcome out = pc_.propagate(net_, changed, &trail_);
    if (!out.consistent) {
      blame(out);
      return false;
    }
    if (!listed_.empty()) {
      for (const Trail::Entry& c : trail_.entries().subspan(mark)) list({c.i, c.j});
    }
    return true;
  }

  // Counts a conflict for each pair of the triangle whose revision emptied a label.
  void blame(const PcOutcome& out) {
    if (conflicts_.empty()) return;
    auto [a, b] = out.empty_edge;
    auto [i, j] = out.via;
    ++conflicts_[index(a, b)];
    if (out.via == out.empty_edge) return;
    ++conflicts_[index(i, j)];
    NodeId k = a == i || a == j ? b : a;      // the node of the emptied pair outside via
    NodeId other = a == i || b == i ? j : i;  // the node of via outside the emptied pair
    ++conflicts_[index(other, k)];
  }

  // Tries the frame's next branch; false when both failed (the network is as on entry then).
  template <typename Frame>
  bool try_next(Frame& f) {
    while (f.tried < 2) {
      trail_.undo_to(net_, f.mark);
      Relation r = f.tried++ == 0 ? f.part : f.rest;
      if (r.is_empty()) continue;
      if (!budget_.spend()) return false;
      ++stats_.nodes;
      if (assign(f.edge, r)) return true;
    }
    trail_.undo_to(net_, f.mark);
    return false;
  }

  Network& net_;
  SearchBudget& budget_;
  SearchStats& stats_;
  const OrdHornSplitter& splitter_;
  const RelationClass& horn_;
  const NodeId n_;
  PathConsistency pc_;
  Trail trail_;
  std::vector<Edge> open_;               // every pair whose label was outside ORD-Horn
  std::vector<std::uint8_t> listed_;     // per pair i < j: in open_
  std::vector<std::uint32_t> conflicts_;  // per pair i < j: 1 + the failures it took part in
};

}  // namespace

namespace detail {

SearchResult search(Network net, std::span<const Edge> changed, bool want_scenario, SearchBudget& budget) {
  SearchResult result;
  Network input = net;
  Searcher searcher(net, budget, result.stats);
  auto finish = [&](Verdict v) {
    result.verdict = v;
    result.stats.pc = searcher.pc().stats();
    result.network = v == Verdict::consistent ? std::move(net) : std::move(input);
    if (v == Verdict::unknown) result.limit_reached = budget.exhausted();
    return std::move(result);
  };
  if (!searcher.pc().propagate(net, changed).consistent) return finish(Verdict::inconsistent);
  std::optional<bool> ok = searcher.refine_to_ord_horn();
  if (!ok) return finish(Verdict::unknown);
  if (!*ok) return finish(Verdict::inconsistent);
  if (want_scenario) {
    ok = searcher.fix_scenario();
    if (!ok) return finish(Verdict::unknown);
    if (!*ok) return finish(Verdict::inconsistent);
  }
  return finish(Verdict::consistent);
}

}  // namespace detail

namespace {

SearchResult run(const Network& net, const SearchLimits& limits, bool want_scenario) {
  SearchBudget budget(limits);
  std::vector<Edge> all;
  for (NodeId i = 0; i < net.size(); ++i)
    for (NodeId j = i + 1; j < net.size(); ++j)
      if (!net.get(i, j).is_universal()) all.emplace_back(i, j);
  return detail::search(net, all, want_scenario, budget);
}

}  // namespace

SearchResult decide_consistency(const Network& net, const SearchLimits& limits) { return run(net, limits, false); }

SearchResult find_scenario(const Network& net, const SearchLimits& limits) { return run(net, limits, true); }

}  // namespace aip::temporal
