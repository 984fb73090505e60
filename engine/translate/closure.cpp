// The closure method (§3.2): every primitive related to every other, then a breadth-first
// enumeration of every viable ordering, stage by stage, within the limits; the agent-dependent
// network keeps between primitives what some viable ordering realises.
#include <chrono>
#include <cstdint>
#include <deque>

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

// Every subset of the ready primitives of at most `capacity` elements, smallest first.
std::vector<std::vector<int>> all_stages(const OrderingSearch& search, const Progress& p) {
  const std::vector<int> ready = search.available(p);
  const int capacity = search.model().capacity;
  std::vector<std::vector<int>> out;
  // Iterative subset enumeration by size.
  for (int size = 1; size <= capacity && size <= static_cast<int>(ready.size()); ++size) {
    std::vector<std::size_t> idx(static_cast<std::size_t>(size));
    for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    while (true) {
      std::vector<int> stage;
      for (std::size_t i : idx) stage.push_back(ready[i]);
      out.push_back(std::move(stage));
      std::size_t k = idx.size();
      while (k > 0 && idx[k - 1] == ready.size() - idx.size() + k - 1) --k;
      if (k == 0) break;
      ++idx[k - 1];
      for (std::size_t i = k; i < idx.size(); ++i) idx[i] = idx[i - 1] + 1;
    }
  }
  return out;
}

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

// Breadth-first: every viable ordering, one level (one stage) at a time.
void breadth_first(OrderingSearch& search, const TranslateLimits& limits, const Deadline& deadline, AgentPlan& out) {
  std::deque<Progress> frontier;
  frontier.push_back(search.start());
  const std::vector<int>& primitives = search.model().primitives;
  const std::size_t n = primitives.size();
  std::vector<Relation> union_rel(n * n, Relation::empty());
  std::optional<Progress> first;  // the first viable ordering: the schedule
  // Stopping releases the frontier, tens of thousands of partial orderings, which takes a tenth
  // of the time spent building them: the deadline is read that much early. What releasing one
  // costs is measured on the partial orderings the search is done with, one in 16.
  using Clock = std::chrono::steady_clock;
  std::optional<Progress> done_with;
  std::chrono::nanoseconds release_sum{0};
  std::size_t popped = 0, timed = 0;
  auto release_ahead = [&] {
    return timed == 0 ? std::chrono::nanoseconds{0}
                      : release_sum / static_cast<std::int64_t>(timed) * static_cast<std::int64_t>(frontier.size());
  };
  while (!frontier.empty()) {
    if (done_with && ++popped % 16 == 0) {
      const auto t0 = Clock::now();
      done_with.reset();
      release_sum += Clock::now() - t0;
      ++timed;
    }
    done_with.emplace(std::move(frontier.front()));
    frontier.pop_front();
    Progress& p = *done_with;
    if (p.done == n) {
      if (auto g = search.goal_holds(p)) {
        search.note_failure(p, *g);
        continue;
      }
      ++out.stats.orderings;
      record(search, p, union_rel);
      if (!first) first = p;
      if (out.orderings.size() < limits.max_orderings) out.orderings.push_back(p.stages);
      else {
        limit_reached(out, fmt::format("more viable orderings than the limit of {} (raise it with --max-orderings)",
                                       limits.max_orderings));
        break;
      }
      continue;
    }
    bool extended = false;
    for (const std::vector<int>& stage : all_stages(search, p)) {
      if (limits.progress) limits.progress->fetch_add(1, std::memory_order_relaxed);
      if (++out.stats.nodes > limits.max_nodes) {
        limit_reached(out, fmt::format("the search tried {} partial orderings (raise the limit with --max-nodes)", limits.max_nodes));
        frontier.clear();
        break;
      }
      if (auto why = deadline.passed(release_ahead())) {
        limit_reached(out, std::move(*why));
        frontier.clear();
        break;
      }
      StageDraft draft;
      if (auto f = search.check_stage(p, stage, &draft)) {
        search.note_failure(p, *f);
        continue;
      }
      Progress q = p;
      if (auto f = search.apply(q, stage, draft, nullptr)) {
        search.note_failure(p, *f);
        continue;
      }
      extended = true;
      frontier.push_back(std::move(q));
      if (frontier.size() > limits.max_frontier) {
        limit_reached(out, fmt::format("more than {} partial orderings at once (raise the limit with --max-frontier)",
                                       limits.max_frontier));
        frontier.clear();
        break;
      }
    }
    if (!extended) ++out.stats.backtracks;
  }
  if (out.orderings.empty()) {
    if (!out.limit) search.reject(out);
    return;
  }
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
  breadth_first(search, limits, deadline, out);
  // No ordering with the objects held as the plan holds them: again, setting some down.
  if (search.retry_with_set_down(out)) breadth_first(search, limits, deadline, out);
}

}  // namespace aip::translate::detail
