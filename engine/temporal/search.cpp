// Backtracking search for a consistent scenario. Each search node picks a label outside ORD-Horn,
// splits it and propagates; once every label is ORD-Horn, path consistency has decided
// consistency, and a scenario is read off by fixing labels one base at a time. Large sparse
// networks are searched over the chordal completion of their constraint graph instead.
#include "aip/temporal/search.hpp"

#include <array>
#include <cassert>
#include <cmath>
#include <optional>
#include <random>
#include <type_traits>

#include "aip/temporal/composition.hpp"
#include "aip/temporal/detail/nogoods.hpp"
#include "aip/temporal/sparse.hpp"
#include "aip/temporal/subclass.hpp"

namespace aip::temporal {

std::string_view to_string(Restarts r) {
  switch (r) {
    case Restarts::none: return "none";
    case Restarts::geometric: return "geometric";
    case Restarts::luby: return "luby";
  }
  return "none";
}

std::string_view to_string(Propagation p) {
  switch (p) {
    case Propagation::automatic: return "automatic";
    case Propagation::full: return "full";
    case Propagation::partial: return "partial";
  }
  return "automatic";
}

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
      last_look_(std::chrono::steady_clock::now()),
      timed_(limits.timeout.count() > 0),
      timeout_(limits.timeout),
      cancel_(limits.cancel),
      progress_(limits.progress),
      strategy_(limits.strategy),
      stop_(limits.timeout, limits.cancel) {}

// Reading the clock costs about as much as a node of a small network, but a node of a large one
// costs milliseconds: a fixed stride of 16 nodes overran a deadline sixfold. So the stride adapts:
// it doubles (up to 16) while the nodes between two looks took under 1/100 of the time limit in
// all, and falls back to 1 as soon as they took more, so the overrun stays below about 1/50 of it.
bool SearchBudget::out_of_time() {
  if (--until_look_ > 0) return false;
  auto now = std::chrono::steady_clock::now();
  if (now >= deadline_) return true;
  auto spent = now - last_look_;
  last_look_ = now;
  if (spent * 100 < timeout_ && stride_ < 16) stride_ *= 2;
  else if (spent * 100 >= timeout_) stride_ = 1;
  until_look_ = stride_;
  return false;
}

bool SearchBudget::spend() {
  if (!exhausted_.empty()) return false;
  if (nodes_left_ == 0) {
    exhausted_ = "search-node limit reached";
    return false;
  }
  --nodes_left_;
  if (progress_) progress_->fetch_add(1, std::memory_order_relaxed);
  if (cancel_ && cancel_->load(std::memory_order_relaxed)) {
    exhausted_ = "interrupted";
    return false;
  }
  if (timed_ && out_of_time()) {
    exhausted_ = "time limit reached";
    return false;
  }
  return true;
}

namespace {

using detail::Decision;
using detail::Nogoods;

// Where the search keeps what it knows of a pair: by index i·n + j over every pair of a dense
// network, by edge over a sparse one's completion (whose other pairs are never variables).
std::size_t slot_count(const Network& net) { return net.size() * net.size(); }
std::size_t slot_count(const SparseNetwork& net) { return net.edge_count(); }
std::size_t slot_of(const Network& net, Edge e) {
  return e.first < e.second ? std::size_t{e.first} * net.size() + e.second : std::size_t{e.second} * net.size() + e.first;
}
std::size_t slot_of(const SparseNetwork& net, Edge e) { return *net.edge(e.first, e.second); }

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
//
// Over a dense network (Network, PathConsistency) or over the chordal completion of a sparse
// one (SparseNetwork, PartialPathConsistency), whose variables are only its edges.
template <typename Net, typename Pc>
class Searcher {
  static constexpr bool dense = std::is_same_v<Net, Network>;

 public:
  Searcher(Net& net, SearchBudget& budget, SearchStats& stats)
      : net_(net), budget_(budget), stats_(stats), splitter_(ord_horn_splitter()), horn_(ord_horn_class()),
        n_(static_cast<NodeId>(net.size())), strategy_(budget.strategy()), random_(strategy_.seed), nogoods_(n_) {
    // One propagation over thousands of nodes can outlast the deadline by itself: it reads the
    // budget's deadline and flag too, and a stop inside it ends the search as a limit.
    pc_.set_stop(&budget.stop());
  }

  /// Refines labels to ORD-Horn until all are. Precondition: the network is path-consistent.
  /// nullopt: a limit stopped it. Restarts (SearchStrategy) begin again from the network as it
  /// was on entry, keeping the conflict counts and, as nogoods, what the abandoned run had
  /// refuted.
  std::optional<bool> refine_to_ord_horn() {
    listed_.assign(slot_count(net_), 0);
    conflicts_.assign(slot_count(net_), 1);
    if constexpr (dense) {
      // Listing every pair of thousands of nodes takes a good part of a second: the deadline is
      // read once a row.
      for (NodeId i = 0; i < n_; ++i) {
        if (budget_.stop().due()) {
          budget_.stopped();
          return std::nullopt;
        }
        for (NodeId j = i + 1; j < n_; ++j) list({i, j});
      }
    } else {
      for (EdgeId e = 0; e < net_.edge_count(); ++e) list(net_.ends(e));
    }
    root_ = trail_.mark();
    for (std::uint64_t run = 1;; ++run) {
      std::optional<bool> r = run_once(cutoff(run));
      if (r || !budget_.exhausted().empty()) return r;
      // The run was cut off: learn from its branch, go back to the root, start again.
      ++stats_.restarts;
      if (!record_nogoods()) return false;
      trail_.undo_to(net_, root_);
      stack_.clear();
      randomised_ = true;
      if (strategy_.nogoods && !propagate_nogoods(all_edges())) {
        if (!budget_.exhausted().empty()) return std::nullopt;
        return false;
      }
    }
  }
  /// Fixes every label (sparse: every edge's) to one base relation. Precondition: all labels
  /// ORD-Horn and the network (partially) path-consistent, so propagation decides each step and
  /// one base always works.
  std::optional<bool> fix_scenario() {
    auto fix = [&](Edge e) -> std::optional<bool> {
      const Relation label = net_.get(e.first, e.second);
      if (label.is_base()) return true;
      for (Base b : label) {
        if (!budget_.spend()) return std::nullopt;
        ++stats_.nodes;
        const std::size_t mark = trail_.mark();
        if (assign(e, b)) return true;
        trail_.undo_to(net_, mark);
      }
      return false;  // cannot happen on a path-consistent ORD-Horn network
    };
    if constexpr (dense) {
      for (NodeId i = 0; i < n_; ++i) {
        for (NodeId j = i + 1; j < n_; ++j) {
          if (const std::optional<bool> r = fix({i, j}); !r || !*r) return r;
        }
      }
    } else {
      for (EdgeId e = 0; e < net_.edge_count(); ++e) {
        if (const std::optional<bool> r = fix(net_.ends(e)); !r || !*r) return r;
      }
    }
    return true;
  }

  /// After the first propagation: refines to ORD-Horn and, if asked, fixes a scenario.
  Verdict solve(bool want_scenario) {
    std::optional<bool> ok = refine_to_ord_horn();
    if (ok && *ok && want_scenario) ok = fix_scenario();
    if (!ok) return Verdict::unknown;
    return *ok ? Verdict::consistent : Verdict::inconsistent;
  }

  Pc& pc() { return pc_; }

 private:
  struct Frame {
    Edge edge;
    Relation part, rest;  // the two branches
    int tried;            // branches tried so far
    std::size_t mark;
  };

  // The backtracks the run may make before it restarts; none: no limit.
  [[nodiscard]] std::uint64_t cutoff(std::uint64_t run) const {
    switch (strategy_.restarts) {
      case Restarts::none: return 0;
      case Restarts::geometric:
        return static_cast<std::uint64_t>(static_cast<double>(strategy_.cutoff) * std::pow(strategy_.growth, static_cast<double>(run - 1)));
      case Restarts::luby: return strategy_.cutoff * detail::luby(run);
    }
    return 0;
  }

  // One depth-first run from the root. nullopt: a limit stopped it, or (the budget untouched)
  // it made `cutoff` backtracks and should restart.
  std::optional<bool> run_once(std::uint64_t cutoff) {
    std::uint64_t backtracks = 0;
    while (true) {
      std::optional<Edge> e = select();
      if (!e) return true;
      Relation label = net_.get(e->first, e->second);
      Relation part = splitter_.split(label).front();
      stack_.push_back({*e, part, label & ~part, 0, trail_.mark()});
      while (!try_next(stack_.back())) {
        if (!budget_.exhausted().empty()) return std::nullopt;
        stack_.pop_back();
        if (stack_.empty()) return false;
        ++stats_.backtracks;
        if (cutoff != 0 && ++backtracks >= cutoff) return std::nullopt;
      }
    }
  }

  // The reduced nld-nogoods of the branch being abandoned (Lecoutre, Sais, Tabary and Vidal,
  // "Recording and minimizing nogoods from restarts", 2007; for qualitative calculi Westphal,
  // Wölfl and Li 2010): for every decision on the branch that took its second part (the first
  // was refuted under the decisions above it), the first parts taken above it together with the
  // refuted part are a nogood. A run is cut off just after a backtrack, so the branch the top
  // frame took was refuted too: its part joins the nogood as well (and when it was its second
  // part, both were refuted, and the decisions above it alone are a nogood). False when that
  // leaves an empty nogood: the network itself is inconsistent.
  bool record_nogoods() {
    if (!strategy_.nogoods) return true;
    std::vector<Decision> positive;
    for (std::size_t k = 0; k < stack_.size(); ++k) {
      const Frame& f = stack_[k];
      const bool top = k + 1 == stack_.size();
      if (f.tried == 1 && !top) {
        positive.push_back({f.edge, f.part});
        continue;
      }
      std::vector<Decision> nogood = positive;
      if (f.tried == 1 || !top) nogood.push_back({f.edge, f.part});
      if (nogood.empty()) return false;
      nogoods_.add(std::move(nogood));
    }
    stats_.nogoods = nogoods_.size();
    return true;
  }

  [[nodiscard]] std::vector<Edge> all_edges() const {
    std::vector<Edge> out;
    if constexpr (dense) {
      for (NodeId i = 0; i < n_; ++i) {
        for (NodeId j = i + 1; j < n_; ++j) out.emplace_back(i, j);
      }
    } else {
      for (EdgeId e = 0; e < net_.edge_count(); ++e) out.push_back(net_.ends(e));
    }
    return out;
  }

  // Propagates the nogoods on the pairs in `changed`, and path consistency after each unit they
  // force, to a fixpoint. False on a conflict (the changes stay on the trail for the caller).
  bool propagate_nogoods(std::vector<Edge> changed) {
    while (!changed.empty() && nogoods_.size() > 0) {
      const Nogoods::Outcome out = nogoods_.propagate(net_, changed);
      if (out.conflict) return false;
      changed.clear();
      for (const Decision& u : out.units) {
        const Relation label = net_.get(u.edge.first, u.edge.second);
        const Relation left = label & ~u.part;
        if (left == label) continue;  // an earlier unit of this round did it
        if (left.is_empty()) return false;
        const std::size_t mark = trail_.mark();
        trail_.record(u.edge.first, u.edge.second, label);
        net_.set(u.edge.first, u.edge.second, left);
        std::array<Edge, 1> one = {u.edge};
        PcOutcome pc = pc_.propagate(net_, one, &trail_);
        if (pc.stopped) {
          budget_.stopped();
          return false;
        }
        if (!pc.consistent) {
          blame(pc);
          return false;
        }
        for (const Trail::Entry& c : trail_.entries().subspan(mark)) {
          list({c.i, c.j});
          changed.emplace_back(c.i, c.j);
        }
      }
    }
    return true;
  }

  // Keeps `open_` a superset of the pairs outside ORD-Horn: a pair joins once its label leaves
  // the class and stays (a later undo may bring it back in; select skips it then).
  void list(Edge e) {
    const std::size_t slot = slot_of(net_, e);
    std::uint8_t& listed = listed_[slot];
    if (!listed && !horn_.contains(net_.get(e.first, e.second))) listed = 1, open_.push_back({e, slot});
  }

  // The open pair with the least label weight per conflict; on ties the first listed, or after
  // a restart one of the tied pairs at random (each equally likely: reservoir sampling).
  [[nodiscard]] std::optional<Edge> select() {
    std::optional<Edge> best;
    std::uint64_t best_weight = 0, best_conflicts = 1, ties = 0;
    for (const auto [e, slot] : open_) {
      Relation r;
      if constexpr (dense) r = net_.get(e.first, e.second);
      else r = net_.label(static_cast<EdgeId>(slot));
      if (horn_.contains(r)) continue;
      auto weight = static_cast<std::uint64_t>(label_weight(r));
      std::uint64_t conflicts = conflicts_[slot];
      if (!best || weight * best_conflicts < best_weight * conflicts) {
        best = e, best_weight = weight, best_conflicts = conflicts, ties = 1;
      } else if (randomised_ && weight * best_conflicts == best_weight * conflicts &&
                 std::uniform_int_distribution<std::uint64_t>(0, ties++)(random_) == 0) {
        best = e;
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
    if (out.stopped) {
      budget_.stopped();
      return false;
    }
    if (!out.consistent) {
      blame(out);
      return false;
    }
    if (listed_.empty()) return true;
    std::vector<Edge> narrowed;
    for (const Trail::Entry& c : trail_.entries().subspan(mark)) {
      list({c.i, c.j});
      if (nogoods_.size() > 0) narrowed.emplace_back(c.i, c.j);
    }
    return propagate_nogoods(std::move(narrowed));
  }

  // Counts a conflict for each pair of the triangle whose revision emptied a label.
  void blame(const PcOutcome& out) {
    if (conflicts_.empty()) return;
    auto [a, b] = out.empty_edge;
    auto [i, j] = out.via;
    ++conflicts_[slot_of(net_, {a, b})];
    if (out.via == out.empty_edge) return;
    ++conflicts_[slot_of(net_, {i, j})];
    NodeId k = a == i || a == j ? b : a;      // the node of the emptied pair outside via
    NodeId other = a == i || b == i ? j : i;  // the node of via outside the emptied pair
    ++conflicts_[slot_of(net_, {other, k})];
  }

  // Tries the frame's next branch; false when both failed (the network is as on entry then).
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

  struct Open {
    Edge edge;
    std::size_t slot;
  };

  Net& net_;
  SearchBudget& budget_;
  SearchStats& stats_;
  const OrdHornSplitter& splitter_;
  const RelationClass& horn_;
  const NodeId n_;
  Pc pc_;
  Trail trail_;
  std::vector<Open> open_;                // every pair whose label was outside ORD-Horn
  std::vector<std::uint8_t> listed_;      // per pair (slot_of): in open_
  std::vector<std::uint32_t> conflicts_;  // per pair (slot_of): 1 + the failures it took part in
  const SearchStrategy strategy_;
  std::mt19937_64 random_;
  bool randomised_ = false;  // ties broken at random: from the first restart on
  Nogoods nogoods_;
  std::vector<Frame> stack_;
  std::size_t root_ = 0;  // the trail's mark where the runs start
};

// The answer of a search whose deadline came before it started (a network of thousands of nodes
// is not copied, nor its completion built, past it).
SearchResult stopped_before_start(Network net, SearchBudget& budget) {
  budget.stopped();
  SearchResult result;
  result.verdict = Verdict::unknown;
  result.limit_reached = budget.exhausted();
  result.network = std::move(net);
  return result;
}

}  // namespace

namespace detail {

std::uint64_t luby(std::uint64_t i) {
  // Luby, Sinclair and Zuckerman (1993): t(i) = 2^(k-1) when i = 2^k - 1, else t(i - 2^(k-1) + 1)
  // for the k with 2^(k-1) <= i < 2^k - 1. Iterative: i shrinks each time.
  while (true) {
    std::uint64_t k = 1;
    while ((std::uint64_t{1} << k) - 1 < i) ++k;
    if (i == (std::uint64_t{1} << k) - 1) return std::uint64_t{1} << (k - 1);
    i -= (std::uint64_t{1} << (k - 1)) - 1;
  }
}

SearchResult search(Network net, std::span<const Edge> changed, bool want_scenario, SearchBudget& budget) {
  if (budget.stop().due()) return stopped_before_start(std::move(net), budget);  // the copy below is of the whole network
  SearchResult result;
  Network input = net;
  Searcher<Network, PathConsistency> searcher(net, budget, result.stats);
  auto finish = [&](Verdict v) {
    result.verdict = v;
    result.stats.pc = searcher.pc().stats();
    result.network = v == Verdict::consistent ? std::move(net) : std::move(input);
    if (v == Verdict::unknown) result.limit_reached = budget.exhausted();
    return std::move(result);
  };
  if (const PcOutcome pc = searcher.pc().propagate(net, changed); !pc.consistent) {
    if (pc.stopped) budget.stopped();
    return finish(pc.stopped ? Verdict::unknown : Verdict::inconsistent);
  }
  return finish(searcher.solve(want_scenario));
}

}  // namespace detail

namespace {

// A scenario of the whole network from a consistent sparse one whose every edge is one base
// relation: the edges' endpoint orders (and each interval's start before its end) as a graph of
// points, equal points merged, ranked by a topological order, and every pair related by the
// ranks. Pairs that are not edges are universal in the input, so any base is theirs. nullopt if
// the points have a cycle (the edges were not consistent, which the search rules out).
std::optional<Network> realise(const SparseNetwork& fixed, const Network& input) {
  const auto n = static_cast<NodeId>(fixed.size());
  std::vector<NodeId> root(2 * std::size_t{n});  // union-find over points 2i (start), 2i + 1 (end)
  for (NodeId p = 0; p < root.size(); ++p) root[p] = p;
  auto find = [&](NodeId p) {
    while (root[p] != p) p = root[p] = root[root[p]];
    return p;
  };
  std::vector<std::pair<NodeId, NodeId>> before;  // p < q
  for (NodeId i = 0; i < n; ++i) before.emplace_back(2 * i, 2 * i + 1);
  for (EdgeId e = 0; e < fixed.edge_count(); ++e) {
    const auto [i, j] = fixed.ends(e);
    const std::array<int, 4>& at = base_placements[static_cast<std::size_t>(fixed.label(e).first())];
    for (NodeId a = 0; a < 2; ++a) {
      for (NodeId b = 0; b < 2; ++b) {
        const NodeId p = 2 * i + a, q = 2 * j + b;
        const int x = at[a], y = at[2 + b];
        if (x == y) root[find(p)] = find(q);
        else if (x < y) before.emplace_back(p, q);
        else before.emplace_back(q, p);
      }
    }
  }
  std::vector<std::vector<NodeId>> after(root.size());
  std::vector<std::uint32_t> preceding(root.size(), 0);
  for (auto [p, q] : before) {
    p = find(p), q = find(q);
    if (p == q) return std::nullopt;
    after[p].push_back(q);
    ++preceding[q];
  }
  std::vector<std::uint32_t> rank(root.size(), 0);
  std::vector<NodeId> ready;
  for (NodeId p = 0; p < root.size(); ++p)
    if (find(p) == p && preceding[p] == 0) ready.push_back(p);
  std::uint32_t placed = 0, classes = 0;
  for (NodeId p = 0; p < root.size(); ++p) classes += find(p) == p ? 1 : 0;
  while (!ready.empty()) {
    const NodeId p = ready.back();
    ready.pop_back();
    rank[p] = placed++;
    for (NodeId q : after[p])
      if (--preceding[q] == 0) ready.push_back(q);
  }
  if (placed != classes) return std::nullopt;
  Network out = input;
  auto at = [&](NodeId point) { return static_cast<int>(rank[find(point)]); };
  for (NodeId i = 0; i < n; ++i) {
    for (NodeId j = i + 1; j < n; ++j) out.set(i, j, relate(at(2 * i), at(2 * i + 1), at(2 * j), at(2 * j + 1)));
  }
  return out;
}

// Decides consistency over the chordal completion: the searcher splits only its edges' labels,
// and partial path consistency decides once all of them are ORD-Horn (docs/temporal.md). For a
// scenario, each edge is then fixed to a base relation (partial path consistency still decides
// after each) and the rest read off a placement of the endpoints (`realise`).
std::optional<SearchResult> sparse_search(const Network& net, SparseNetwork sparse, bool want_scenario, SearchBudget& budget) {
  SearchResult result;
  Searcher<SparseNetwork, PartialPathConsistency> searcher(sparse, budget, result.stats);
  std::optional<Network> scenario;
  auto finish = [&](Verdict v) {
    result.verdict = v;
    result.stats.pc = searcher.pc().stats();
    if (scenario) {
      result.network = std::move(*scenario);
    } else {
      result.network = net;
      if (v == Verdict::consistent) sparse.narrow(result.network);
    }
    if (v == Verdict::unknown) result.limit_reached = budget.exhausted();
    return std::optional<SearchResult>(std::move(result));
  };
  if (const PcOutcome pc = searcher.pc().enforce(sparse); !pc.consistent) {
    if (pc.stopped) budget.stopped();
    return finish(pc.stopped ? Verdict::unknown : Verdict::inconsistent);
  }
  const Verdict v = searcher.solve(want_scenario);
  if (v != Verdict::consistent || !want_scenario) return finish(v);
  if (budget.stop().due()) {  // the placement relates every pair: not past the deadline
    budget.stopped();
    return finish(Verdict::unknown);
  }
  scenario = realise(sparse, net);
  // Partial path consistency decides ORD-Horn networks over a chordal graph, so the edges fixed
  // are consistent and their endpoints have no cycle.
  assert(scenario && "a consistent sparse scenario whose endpoints cannot be placed");
  if (!scenario) return std::nullopt;
  return finish(Verdict::consistent);
}

SearchResult run(const Network& net, const SearchLimits& limits, bool want_scenario) {
  SearchBudget budget(limits);
  const Propagation how = limits.strategy.propagation;
  if (how != Propagation::full && (how == Propagation::partial || net.size() >= 64)) {
    if (budget.stop().due()) return stopped_before_start(net, budget);
    const std::size_t pairs = net.size() * (net.size() - 1) / 2;
    SparseNetwork sparse(net, how == Propagation::partial ? ~std::size_t{0} : pairs / 5);
    if (sparse.size() == net.size()) {
      if (std::optional<SearchResult> r = sparse_search(net, std::move(sparse), want_scenario, budget)) return std::move(*r);
    }
  }
  std::vector<Edge> all;
  for (NodeId i = 0; i < net.size(); ++i)
    for (NodeId j = i + 1; j < net.size(); ++j)
      if (!net.get(i, j).is_universal()) all.emplace_back(i, j);
  return detail::search(net, all, want_scenario, budget);
}

}  // namespace

SearchResult decide_consistency(const Network& net, const SearchLimits& limits) { return run(net, limits, false); }

SearchResult find_scenario(const Network& net, const SearchLimits& limits) { return run(net, limits, true); }

SearchResult find_scenario_from(const Network& net, std::span<const Edge> changed, const SearchLimits& limits) {
  SearchBudget budget(limits);
  return detail::search(net, changed, true, budget);
}

}  // namespace aip::temporal
