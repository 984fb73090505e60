// Lifting a totally ordered plan into a partial order: only the orderings its causal links,
// their protection and the order of writes to one fluent need are kept (deordering), so that
// a plan found by the forward search serves the least-commitment .aip pipeline.
#pragma once

#include <cstddef>
#include <vector>

#include "aip/planner/check.hpp"

namespace aip::pddl {

struct Lifted {
  temporal::Network network;  ///< over the steps: `<` where an order is needed, universal elsewhere
  std::size_t ordered = 0;    ///< pairs ordered (the total order has n(n-1)/2)
};

/// Keeps, of the steps' total order (the order of `plan.steps`), step i before step j when
/// (a) i is the last step before j writing a fluent j reads (i gives j its value), (b) i writes
/// a fluent that j reads and j's producer of it comes after i, or j reads it and i writes it
/// later (the link is protected from every other writer), (c) both write one fluent (its final
/// value and every intermediate one stay as in the total order); and, for the goal, the last
/// writer of each fluent it reads comes after every other writer of it (c covers that). Every
/// linearisation of the result executes as the total order does on each condition, so a plan
/// the checker accepts in total order is accepted in the partial one.
[[nodiscard]] Lifted lift(const planner::GroundPlan& plan);

}  // namespace aip::pddl
