// Forward state-space search over a grounded task: greedy best-first search with deferred
// (lazy) evaluation and preferred operators in a boosted dual queue, as Fast Downward's
// lama-first configuration does (without its landmark heuristic).
#pragma once

#include <cstdint>
#include <vector>

#include "aip/statespace/ground.hpp"
#include "aip/statespace/limits.hpp"
#include "aip/statespace/relaxed.hpp"

namespace aip::statespace {

struct SearchOptions {
  HeuristicKind heuristic = HeuristicKind::ff;
  bool preferred_operators = true;  ///< a second queue of successors by preferred operators
  std::int64_t boost = 1000;        ///< expansions the preferred queue gets ahead on progress
  Limits limits;
};

struct SearchStats {
  std::uint64_t expanded = 0;   ///< states whose successors were generated
  std::uint64_t evaluated = 0;  ///< heuristic evaluations
  std::uint64_t generated = 0;  ///< queue entries made
  std::uint64_t states = 0;     ///< distinct states met
  std::int64_t initial_h = 0;
};

enum class Outcome : std::uint8_t {
  plan,        ///< `plan` leads from the initial state to a goal state
  unsolvable,  ///< every state reachable from the initial one was met, none is a goal (or a
               ///< goal atom is unreachable even with deletes ignored)
  limit,       ///< `limit` stopped the search
};

struct SearchResult {
  Outcome outcome = Outcome::limit;
  Limit limit = Limit::none;
  std::vector<ActionId> plan;
  SearchStats stats;
};

/// Searches for a plan of `task`. A state is registered (closed) when it is taken from a
/// queue; dead ends (h = ∞) are dropped, which keeps "unsolvable" sound.
[[nodiscard]] SearchResult search(const GroundTask& task, const SearchOptions& options);

/// True if `a` is applicable in `s`.
[[nodiscard]] bool applicable(const GroundAction& a, const Word* s);
/// True if `s` satisfies the goal of `task`.
[[nodiscard]] bool is_goal(const GroundTask& task, const Word* s);

}  // namespace aip::statespace
