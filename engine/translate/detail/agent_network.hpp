// The agent-dependent network before any ordering is tried: the plan's network narrowed where a
// one-armed agent cannot do two things at once, the narrowing carried through the hierarchy by
// path consistency. Both methods prune with it (endpoint level by level, closure pair by pair).
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include <vector>

#include "aip/temporal/network.hpp"
#include "aip/translate/detail/step_model.hpp"
#include "aip/translate/translate.hpp"

namespace aip::translate::detail {

/// Narrows `out.network` (the plan's, to start with) for the agent, recording each narrowing in
/// `out.pruned` and, when a relation is left empty, the rejection in `out.rejections`.
class NetworkPruning {
 public:
  NetworkPruning(const PlanModel& m, AgentPlan& out) : m_(m), out_(out) {}

  /// Narrows the relation of x to y to `keep` for a one-armed agent; false (and the agent
  /// rejected) if nothing is left.
  bool narrow(int x, int y, temporal::Relation keep);

  /// Path consistency from the pruned pairs: what the pruning implies elsewhere in the plan;
  /// false (and the agent rejected) if it leaves a relation empty.
  bool propagate();

 private:
  void reject_simultaneity(int x, int y, temporal::Relation was);

  const PlanModel& m_;
  AgentPlan& out_;
  std::vector<temporal::Edge> changed_;
};

}  // namespace aip::translate::detail
