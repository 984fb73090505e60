// The additive costs of atoms and of their negations from the initial state (h_add, unit
// costs), computed once: the partial-order search ranks open conditions by them.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "aip/statespace/ground.hpp"

namespace aip::pocl::detail {

using statespace::ActionId;
using statespace::AtomId;

inline constexpr std::int64_t unreachable = std::numeric_limits<std::int64_t>::max() / 4;

struct Costs {
  std::vector<std::int64_t> positive;  ///< per atom: h_add of making it true
  std::vector<std::int64_t> negative;  ///< per atom: of making it false (0 if false at the start)
  std::vector<std::int64_t> action;    ///< per action: 1 + h_add of its preconditions

  [[nodiscard]] std::int64_t of(AtomId a, bool negated) const { return negated ? negative[a] : positive[a]; }
};

/// h_add over `task` from its initial state. A negation costs the cheapest action that deletes
/// the atom (negative preconditions ignored, as the relaxation does).
[[nodiscard]] Costs additive_costs(const statespace::GroundTask& task);

/// The actions that make each atom true (`adders`), and false (`deleters`: deleting without
/// adding, as PDDL applies deletes before adds).
struct Achievers {
  std::vector<std::vector<ActionId>> adders;
  std::vector<std::vector<ActionId>> deleters;
};
[[nodiscard]] Achievers achievers(const statespace::GroundTask& task);

/// True if action `a` of `task` deletes atom `p` and does not add it back.
[[nodiscard]] bool deletes(const statespace::GroundAction& a, AtomId p);
/// True if action `a` adds atom `p`.
[[nodiscard]] bool adds(const statespace::GroundAction& a, AtomId p);

}  // namespace aip::pocl::detail
