// Narrowing the plan's network for what a one-armed agent cannot do at once.
#include "aip/translate/detail/agent_network.hpp"

#include <fmt/format.h>

#include "aip/temporal/path_consistency.hpp"

namespace aip::translate::detail {

using temporal::NodeId;
using temporal::Relation;

bool NetworkPruning::narrow(int x, int y, Relation keep) {
  const Relation was = out_.network.get(static_cast<NodeId>(x), static_cast<NodeId>(y)), now = was & keep;
  if (now == was) return true;
  out_.network.set(static_cast<NodeId>(x), static_cast<NodeId>(y), now);
  changed_.emplace_back(static_cast<NodeId>(x), static_cast<NodeId>(y));
  out_.pruned.push_back({x, y, was, now, fmt::format("{} has one arm", out_.agent->name)});
  if (!now.is_empty()) return true;
  reject_simultaneity(x, y, was);
  return false;
}

bool NetworkPruning::propagate() {
  if (changed_.empty()) return true;
  temporal::PathConsistency pc;
  const temporal::PcOutcome o = pc.propagate(out_.network, changed_);
  if (o.consistent) return true;
  const int x = static_cast<int>(o.empty_edge.first), y = static_cast<int>(o.empty_edge.second);
  reject_simultaneity(x, y, m_.plan->network.get(o.empty_edge.first, o.empty_edge.second));
  return false;
}

void NetworkPruning::reject_simultaneity(int x, int y, Relation was) {
  Rejection r;
  r.kind = Rejection::Kind::simultaneity;
  r.step = x;
  r.other = y;
  r.message = fmt::format("{} has {} arm{}: the plan needs {} and {} at the same time ({} {} {})", out_.agent->name,
                          out_.capacity, out_.capacity == 1 ? "" : "s", m_.name(x), m_.name(y), m_.step(x).name,
                          temporal::to_string(was), m_.step(y).name);
  out_.rejections.push_back(std::move(r));
}

}  // namespace aip::translate::detail
