// Partial-order causal-link planning over a grounded PDDL task, in the manner of VHPOP (Younes
// & Simmons, "VHPOP: Versatile Heuristic Partial Order Planner", JAIR 20, 2003): best-first
// search over partial plans ranked by the additive heuristic of their open conditions.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "aip/statespace/ground.hpp"
#include "aip/statespace/limits.hpp"
#include "aip/statespace/search.hpp"

namespace aip::pocl {

using statespace::ActionId;
using statespace::Limit;
using statespace::Outcome;

/// How the open condition to repair is chosen once no threat is left (threats always first).
enum class FlawOrder : std::uint8_t {
  most_cost,   ///< a condition with at most one repair first, else the costliest by h_add (VHPOP's MC_add)
  least_cost,  ///< the condition with fewest repairs (LCFR)
};

struct Options {
  /// f = steps + weight × h (weighted A*; 1 is A*). h is ADDR: the h_add of the distinct open
  /// conditions, 0 for one an existing step could support.
  std::int64_t weight = 1;
  FlawOrder flaws = FlawOrder::least_cost;
  /// max_nodes bounds expansions; max_states and max_state_bytes the partial plans kept in the
  /// open list; timeout the wall-clock time.
  statespace::Limits limits;
};

struct Stats {
  std::uint64_t expanded = 0;   ///< partial plans whose flaw was repaired
  std::uint64_t generated = 0;  ///< partial plans made (and put in the open list, unless dead)
  std::uint64_t dead = 0;       ///< plans dropped: an open condition or threat with no repair
  std::uint64_t open_peak = 0;  ///< the open list's largest size
  std::int64_t initial_h = 0;
};

struct Result {
  Outcome outcome = Outcome::limit;
  Limit limit = Limit::none;
  std::vector<ActionId> plan;  ///< a linearisation of the partial order
  /// The partial order over `plan`'s positions: (i, j), i < j, when step i must precede step j
  /// (the transitive reduction of the orderings among the steps).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> order;
  Stats stats;
};

/// Searches for a plan of `task`. `unsolvable` means the space of partial plans was exhausted
/// (every refinement ended in a plan with a flaw that has no repair), or a goal literal cannot
/// be reached even with deletes ignored. The space is finite only when no step can be added
/// without end, so for most unsolvable tasks the search stops at a limit instead.
[[nodiscard]] Result search(const statespace::GroundTask& task, const Options& options);

}  // namespace aip::pocl
