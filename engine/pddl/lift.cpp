// Deordering by causal links: for each condition the step that last wrote its fluent before
// (its producer), each other writer kept outside the link, and writers of one fluent in order.
#include "aip/pddl/lift.hpp"

#include <unordered_map>

namespace aip::pddl {

Lifted lift(const planner::GroundPlan& plan) {
  const std::size_t n = plan.steps.size();
  std::vector<std::vector<bool>> before(n, std::vector<bool>(n, false));
  // Per fluent, the steps that write it, in plan order.
  std::unordered_map<planner::Fluent, std::vector<std::size_t>, planner::FluentHash> writers;
  for (std::size_t i = 0; i < n; ++i) {
    for (const auto& [f, v] : plan.steps[i].effects) {
      auto& w = writers[f];
      if (w.empty() || w.back() != i) w.push_back(i);
    }
  }
  for (const auto& [f, w] : writers) {
    for (std::size_t a = 0; a + 1 < w.size(); ++a) before[w[a]][w[a + 1]] = true;  // (c), by transitivity
  }
  for (std::size_t j = 0; j < n; ++j) {
    for (const planner::GroundCondition& c : plan.steps[j].conditions) {
      if (c.binding) continue;
      auto it = writers.find(c.fluent);
      if (it == writers.end()) continue;  // only the initial state gives it, and nothing changes it
      for (std::size_t k : it->second) {
        if (k == j) continue;  // a step reads at its start what it writes at its end
        if (k < j) before[k][j] = true;  // the producer, or a writer before it: (a), (b)
        else before[j][k] = true;        // a later writer waits until j has ended: (b)
      }
    }
  }
  // The transitive closure: the network states every implied order, as path consistency would.
  for (std::size_t k = 0; k < n; ++k) {
    for (std::size_t i = 0; i < n; ++i) {
      if (!before[i][k]) continue;
      for (std::size_t j = 0; j < n; ++j) {
        if (before[k][j]) before[i][j] = true;
      }
    }
  }
  Lifted out;
  out.network = temporal::Network(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (!before[i][j]) continue;
      out.network.set(static_cast<temporal::NodeId>(i), static_cast<temporal::NodeId>(j), temporal::Base::before);
      ++out.ordered;
    }
  }
  return out;
}

}  // namespace aip::pddl
