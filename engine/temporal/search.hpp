// Deciding consistency of Allen networks: backtracking over ORD-Horn splits with path
// consistency (full, or partial over a chordal completion) as forward checking (Nebel 1997),
// bounded by search nodes and time.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "aip/temporal/network.hpp"
#include "aip/temporal/path_consistency.hpp"

namespace aip::temporal {

/// When the consistency search starts again from the root (keeping what it learnt): after a
/// number of backtracks that grows geometrically, or by the Luby sequence (Luby, Sinclair and
/// Zuckerman 1993), or never. docs/temporal.md describes the search.
enum class Restarts : std::uint8_t { none, geometric, luby };

[[nodiscard]] std::string_view to_string(Restarts r);

/// What the consistency search propagates over: every pair of the network (path consistency),
/// or the edges of the chordal completion of its constraint graph (partial path consistency,
/// sparse.hpp); `automatic` takes the partial form for networks of at least 64 nodes whose
/// completion holds at most a fifth of the pairs, where it is the faster (docs/performance.md).
/// Every form gives the same verdict; a scenario found partially is another scenario than the
/// full form's, as good. Minimal networks (unique, whatever the form) and find_scenario_from
/// always use the full form.
enum class Propagation : std::uint8_t { automatic, full, partial };

[[nodiscard]] std::string_view to_string(Propagation p);

/// How the consistency search runs (not a bound: it changes no verdict, only the time to it).
struct SearchStrategy {
  Restarts restarts = Restarts::geometric;
  std::uint64_t cutoff = 25;  ///< backtracks before the first restart; the Luby sequence's unit (docs/temporal.md)
  double growth = 1.5;        ///< geometric: each run's cutoff is the last one's times this
  /// Ties between equally good pairs to split are broken by a generator seeded with this after
  /// the first restart (the first run breaks them by order, so a network decided before any
  /// restart gets the same answer as without restarts); a given seed gives the same search.
  std::uint64_t seed = 1;
  bool nogoods = true;  ///< record nogoods at each restart and propagate them afterwards
  Propagation propagation = Propagation::automatic;  ///< decide_consistency and find_scenario
};

/// Bounds on a search. A search that reaches one answers `unknown`, never a guess. The
/// strategy travels with them through every request that searches.
struct SearchLimits {
  SearchLimits(std::uint64_t nodes = 10'000'000, std::chrono::milliseconds time = std::chrono::milliseconds{0},
                        SearchStrategy how = {})
      : max_nodes(nodes), timeout(time), strategy(how) {}

  std::uint64_t max_nodes;            ///< search nodes (label choices tried)
  std::chrono::milliseconds timeout;  ///< wall-clock budget; 0 means none
  SearchStrategy strategy;
  /// Where set, a flag another thread or a signal handler raises to stop the search: it is read
  /// where the clock is, and the answer is `unknown` ("interrupted"). Must outlive the search.
  const std::atomic<bool>* cancel = nullptr;
  /// Where set, a counter each node searched is added to (relaxed), for a progress display that
  /// reads it from another thread; the library never prints. Must outlive the search.
  std::atomic<std::uint64_t>* progress = nullptr;
};

enum class Verdict : std::uint8_t { consistent, inconsistent, unknown };
[[nodiscard]] std::string_view to_string(Verdict v);

struct SearchStats {
  std::uint64_t nodes = 0;       ///< label choices tried
  std::uint64_t backtracks = 0;  ///< choices undone after all their parts failed
  std::uint64_t restarts = 0;    ///< runs started again from the root
  std::uint64_t nogoods = 0;     ///< nogoods recorded at those restarts
  PcStats pc;                    ///< work done by path consistency
};

struct SearchResult {
  Verdict verdict = Verdict::unknown;
  /// consistent: a scenario if one was asked for, else a refinement of the input whose labels
  /// are ORD-Horn and path-consistent (Propagation::full) or, with Propagation::partial, the
  /// input with the chordal completion's edges narrowed to ORD-Horn labels that are partially
  /// path-consistent; inconsistent or unknown: the input network.
  Network network;
  SearchStats stats;
  std::string limit_reached;  ///< for unknown: which limit stopped the search
};

/// Shared budget of one request: several searches (the minimal network runs many) draw on it.
class SearchBudget {
 public:
  explicit SearchBudget(const SearchLimits& limits);
  [[nodiscard]] const SearchStrategy& strategy() const { return strategy_; }
  /// Counts one node; false once a limit is reached (and `exhausted()` names it).
  bool spend();
  [[nodiscard]] const std::string& exhausted() const { return exhausted_; }
  /// The same deadline and flag for path consistency to read inside one propagation.
  [[nodiscard]] const Stop& stop() const { return stop_; }
  /// Marks the budget spent because `stop()` came due inside a propagation.
  void stopped() { exhausted_ = stop_.why(); }

 private:
  bool out_of_time();

  std::uint64_t nodes_left_;
  std::chrono::steady_clock::time_point deadline_;
  std::chrono::steady_clock::time_point last_look_;
  std::uint32_t stride_ = 1;    ///< nodes between two looks at the clock, adapted to their cost
  std::uint32_t until_look_ = 1;
  bool timed_;
  std::chrono::milliseconds timeout_;
  const std::atomic<bool>* cancel_;
  std::atomic<std::uint64_t>* progress_;
  SearchStrategy strategy_;
  Stop stop_;
  std::string exhausted_;
};

/// Decides whether some scenario (one base relation per pair) satisfies every label.
[[nodiscard]] SearchResult decide_consistency(const Network& net, const SearchLimits& limits = {});
/// As decide_consistency, and when consistent returns one scenario that satisfies every label.
[[nodiscard]] SearchResult find_scenario(const Network& net, const SearchLimits& limits = {});
/// As find_scenario on a network that is path-consistent except around the pairs `changed` (a
/// closed network with some labels narrowed since): the same answer, without closing the whole
/// network again (the closure of such a network is reached from those pairs alone).
[[nodiscard]] SearchResult find_scenario_from(const Network& net, std::span<const Edge> changed,
                                              const SearchLimits& limits = {});

namespace detail {
/// The i-th term (i ≥ 1) of the Luby sequence, 1 1 2 1 1 2 4 1 1 2 …: the restart cutoffs of
/// Restarts::luby in units of SearchStrategy::cutoff.
[[nodiscard]] std::uint64_t luby(std::uint64_t i);
/// The search proper, on a network that is path-consistent except around `changed`.
SearchResult search(Network net, std::span<const Edge> changed, bool want_scenario, SearchBudget& budget);
}  // namespace detail

}  // namespace aip::temporal
