// The closure method (§3.2): every primitive related to every other, then an enumeration of
// every viable ordering, stage by stage, within the limits; the agent-dependent
// network keeps between primitives what some viable ordering realises.
#include <algorithm>
#include <cstdint>

#include <fmt/format.h>

#include "aip/translate/detail/agent_network.hpp"
#include "aip/translate/detail/methods.hpp"
#include "aip/translate/detail/ordering.hpp"
#include "aip/translate/detail/relations.hpp"

namespace aip::translate::detail {

using temporal::NodeId;
using temporal::Relation;

namespace {

// Every primitive related to every other (the plan's network relates them across the hierarchy
// already, closed by path consistency); with one arm, none of them may overlap.
bool relate_primitives(const PlanModel& m, NetworkPruning& pruning) {
  if (m.capacity > 1) return true;
  const Relation apart = before_or_meets() | after_or_met();
  for (std::size_t a = 0; a < m.primitives.size(); ++a) {
    for (std::size_t b = a + 1; b < m.primitives.size(); ++b) {
      if (!pruning.narrow(m.primitives[a], m.primitives[b], apart)) return false;
    }
  }
  return true;
}

// The candidate stages of a partial ordering: every subset of its ready primitives of at most
// `capacity` elements, smallest first, made one at a time (a depth-first enumeration keeps one
// of these per stage of the ordering it is building, so they hold the ready list, not its
// subsets).
class Stages {
 public:
  Stages(const OrderingSearch& search, const Progress& p)
      : ready_(search.available(p)), capacity_(static_cast<std::size_t>(search.model().capacity)) {}

  /// The next stage into `stage`; false when there is none left.
  bool next(std::vector<int>& stage) {
    if (!advance()) return false;
    stage.clear();
    for (std::size_t i : idx_) stage.push_back(ready_[i]);
    return true;
  }

 private:
  // idx_ to the next subset: the next of its size in lexicographic order, else the first of the
  // next size.
  bool advance() {
    const std::size_t r = ready_.size();
    if (!idx_.empty()) {
      std::size_t k = idx_.size();
      while (k > 0 && idx_[k - 1] == r - idx_.size() + k - 1) --k;
      if (k > 0) {
        ++idx_[k - 1];
        for (std::size_t i = k; i < idx_.size(); ++i) idx_[i] = idx_[i - 1] + 1;
        return true;
      }
    }
    const std::size_t size = idx_.size() + 1;
    if (size > capacity_ || size > r) return false;
    idx_.resize(size);
    for (std::size_t i = 0; i < size; ++i) idx_[i] = i;
    return true;
  }

  std::vector<int> ready_;
  std::size_t capacity_;
  std::vector<std::size_t> idx_;
};

// Adds to `union_rel` (per pair of primitive indices) the relations ordering `p` realises.
void record(const OrderingSearch& search, const Progress& p, std::vector<Relation>& union_rel) {
  const std::vector<int>& primitives = search.model().primitives;
  const std::size_t n = primitives.size();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const auto sa = p.span[static_cast<std::size_t>(primitives[a])], sb = p.span[static_cast<std::size_t>(primitives[b])];
      union_rel[a * n + b] = union_rel[a * n + b] | (span_relation(sa, sb) & search.rel(primitives[a], primitives[b]));
    }
  }
}

// Every viable ordering, depth-first: one partial ordering, extended stage by stage in place
// and taken back (`apply`, `revert`), so memory is one ordering and the candidate stages along
// it, and a limit or deadline stops it at once. What it finds is what a breadth-first
// enumeration (one level, one stage count, at a time) finds, and it reports it so: the
// orderings listed by stage count, then in the order found; the schedule the first with the
// fewest stages; the failures kept those a breadth-first one meets first (each is ranked by the
// stage count of the partial ordering it was met on, then by the order partial orderings are
// first reached, which within one stage count is the breadth-first order).
void enumerate(OrderingSearch& search, const TranslateLimits& limits, const Deadline& deadline, AgentPlan& out) {
  const std::vector<int>& primitives = search.model().primitives;
  const std::size_t n = primitives.size();
  std::vector<Relation> union_rel(n * n, Relation::empty());
  std::optional<Progress> first;  // the first viable ordering with the fewest stages: the schedule
  std::vector<Ordering> found;
  std::uint64_t visits = 0;
  Progress p = search.start();
  struct Frame {
    Stages options;
    std::uint64_t visit = 0;
    Undo undo;
    bool applied = false;
    bool extended = false;
  };
  std::vector<Frame> stack;
  std::vector<int> stage;
  stack.push_back({Stages(search, p), visits++, {}, false, false});
  // A complete ordering: the goal, then what it realises.
  auto complete = [&](std::uint64_t visit) -> bool {
    if (auto g = search.goal_holds(p)) {
      search.note_failure(p, *g, {p.stages.size(), visit});
      return true;
    }
    ++out.stats.orderings;
    record(search, p, union_rel);
    if (!first || p.stages.size() < first->stages.size()) first = p;
    if (found.size() < limits.max_orderings) {
      found.push_back(p.stages);
      return true;
    }
    limit_reached(out, fmt::format("more viable orderings than the limit of {} (raise it with --max-orderings)",
                                   limits.max_orderings));
    return false;
  };
  if (n == 0) complete(0);
  else {
    while (!stack.empty()) {
      Frame& top = stack.back();
      if (top.applied) {
        search.revert(p, top.undo);
        top.applied = false;
      }
      if (!top.options.next(stage)) {
        if (!top.extended) ++out.stats.backtracks;
        stack.pop_back();
        continue;
      }
      if (limits.progress) limits.progress->fetch_add(1, std::memory_order_relaxed);
      if (++out.stats.nodes > limits.max_nodes) {
        limit_reached(out, fmt::format("the search tried {} partial orderings (raise the limit with --max-nodes)", limits.max_nodes));
        break;
      }
      if (auto why = deadline.passed()) {
        limit_reached(out, std::move(*why));
        break;
      }
      const FailureRank here{p.stages.size(), top.visit};
      StageDraft draft;
      if (auto f = search.check_stage(p, stage, &draft)) {
        search.note_failure(p, *f, here);
        continue;
      }
      Undo u;
      if (auto f = search.apply(p, stage, draft, &u)) {
        search.note_failure(p, *f, here);
        search.revert(p, u);
        continue;
      }
      top.extended = true;
      top.undo = std::move(u);
      top.applied = true;
      const std::uint64_t visit = visits++;
      if (p.done == n) {
        if (!complete(visit)) break;
        continue;
      }
      if (stack.size() >= limits.max_frontier) {
        limit_reached(out, fmt::format("more than {} partial orderings at once (raise the limit with --max-frontier)",
                                       limits.max_frontier));
        break;
      }
      stack.push_back({Stages(search, p), visit, {}, false, false});
    }
  }
  if (found.empty()) {
    if (!out.limit) search.reject(out);
    return;
  }
  std::stable_sort(found.begin(), found.end(), [](const Ordering& a, const Ordering& b) { return a.size() < b.size(); });
  out.orderings = std::move(found);
  // The agent-dependent network: between primitives, what some viable ordering realises.
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const NodeId x = static_cast<NodeId>(primitives[a]), y = static_cast<NodeId>(primitives[b]);
      out.network.set(x, y, out.network.get(x, y) & union_rel[a * n + b]);
    }
  }
  search.accept(*first, out);
}

}  // namespace

void derive_by_closure(const PlanModel& m, const Simulation& sim, const planner::State& initial,
                       const TranslateLimits& limits, const Deadline& deadline, AgentPlan& out) {
  NetworkPruning pruning(m, out);
  if (!relate_primitives(m, pruning) || !pruning.propagate()) return;
  OrderingSearch search(m, sim, out.network, initial);
  enumerate(search, limits, deadline, out);
  // No ordering with the objects held as the plan holds them: again, setting some down.
  if (search.retry_with_set_down(out)) enumerate(search, limits, deadline, out);
}

}  // namespace aip::translate::detail
