// Delete-relaxation heuristics over the grounded task: h_add (the sum of the atoms' additive
// costs) and h_FF (the size of a relaxed plan read off h_add's best supporters), with the
// relaxed plan's actions applicable in the state as preferred operators.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "aip/statespace/ground.hpp"
#include "aip/statespace/state.hpp"

namespace aip::statespace {

enum class HeuristicKind : std::uint8_t { add, ff };

inline constexpr std::int64_t dead_end = std::numeric_limits<std::int64_t>::max();

class RelaxedHeuristic {
 public:
  /// Precondition: `task` outlives the heuristic. Negative preconditions are ignored (relaxed).
  RelaxedHeuristic(const GroundTask& task, HeuristicKind kind);

  /// The estimate for state `s`, or `dead_end` when some goal atom is unreachable even with
  /// deletes ignored (then no plan exists from `s`). With `preferred` given, it receives the
  /// relaxed plan's actions whose preconditions hold in `s` (for h_add as for h_FF).
  [[nodiscard]] std::int64_t evaluate(const Word* s, std::vector<ActionId>* preferred);

 private:
  void explore(const Word* s);
  void mark(AtomId a, const Word* s, std::vector<ActionId>* preferred, std::int64_t& count);

  const GroundTask& task_;
  HeuristicKind kind_;
  std::vector<std::vector<ActionId>> pre_of_;  // per atom: actions that need it
  std::vector<ActionId> no_pre_;               // actions with no precondition
  std::vector<std::int64_t> atom_cost_;
  std::vector<ActionId> supporter_;
  std::vector<std::uint32_t> unmet_;           // per action: preconditions not yet reached
  std::vector<std::int64_t> action_cost_;
  std::vector<std::uint32_t> marked_;          // per action: the evaluation that marked it
  std::uint32_t epoch_ = 0;
  std::vector<std::vector<AtomId>> buckets_;
};

}  // namespace aip::statespace
