// h_add from the initial state by a fixpoint over the actions (run once a task, so its simple
// Bellman-Ford form costs nothing that matters beside the search).
#include <algorithm>

#include "aip/pocl/detail/costs.hpp"

namespace aip::pocl::detail {

bool adds(const statespace::GroundAction& a, AtomId p) { return std::find(a.add.begin(), a.add.end(), p) != a.add.end(); }

bool deletes(const statespace::GroundAction& a, AtomId p) {
  return std::find(a.del.begin(), a.del.end(), p) != a.del.end() && !adds(a, p);
}

Costs additive_costs(const statespace::GroundTask& task) {
  Costs c;
  c.positive.assign(task.atoms.size(), unreachable);
  c.negative.assign(task.atoms.size(), 0);
  c.action.assign(task.actions.size(), unreachable);
  for (AtomId p : task.init) {
    c.positive[p] = 0;
    c.negative[p] = unreachable;
  }
  for (bool changed = true; changed;) {
    changed = false;
    for (ActionId a = 0; a < task.actions.size(); ++a) {
      std::int64_t sum = 1;
      for (AtomId p : task.actions[a].pre) sum = std::min(unreachable, sum + c.positive[p]);
      if (sum >= c.action[a]) continue;
      c.action[a] = sum;
      changed = true;
      for (AtomId q : task.actions[a].add) c.positive[q] = std::min(c.positive[q], sum);
    }
  }
  for (ActionId a = 0; a < task.actions.size(); ++a) {
    for (AtomId q : task.actions[a].del) {
      if (deletes(task.actions[a], q)) c.negative[q] = std::min(c.negative[q], c.action[a]);
    }
  }
  return c;
}

Achievers achievers(const statespace::GroundTask& task) {
  Achievers r;
  r.adders.resize(task.atoms.size());
  r.deleters.resize(task.atoms.size());
  for (ActionId a = 0; a < task.actions.size(); ++a) {
    for (AtomId q : task.actions[a].add) r.adders[q].push_back(a);
    for (AtomId q : task.actions[a].del) {
      if (deletes(task.actions[a], q)) r.deleters[q].push_back(a);
    }
  }
  return r;
}

}  // namespace aip::pocl::detail
