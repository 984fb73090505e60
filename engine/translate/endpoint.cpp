// The endpoint method (§3.2): begin- and end-sets level by level, the pruning a one-armed agent
// needs, and a depth-first search for one ordering that finishes what it began.
#include <algorithm>

#include <fmt/format.h>

#include "aip/translate/detail/agent_network.hpp"
#include "aip/translate/detail/methods.hpp"
#include "aip/translate/detail/ordering.hpp"
#include "aip/translate/detail/relations.hpp"

namespace aip::translate::detail {

using temporal::Base;
using temporal::NodeId;
using temporal::Relation;

namespace {

// begin- and end-sets, from the primitives up: the subtasks that can start (finish) a task and,
// for a higher-level subtask, its own sets.
void endpoint_sets(const PlanModel& m, AgentPlan& out) {
  const std::size_t n = m.plan->steps.size();
  out.begin_set.assign(n, {});
  out.end_set.assign(n, {});
  const Relation starts = Relation(Base::starts) | Base::equal, finishes = Relation(Base::finishes) | Base::equal;
  for (int parent : m.levels) {
    if (parent < 0) continue;
    const auto t = static_cast<std::size_t>(parent);
    for (int child : m.children_of(parent)) {
      const auto c = static_cast<std::size_t>(child);
      const Relation r = out.network.get(static_cast<NodeId>(child), static_cast<NodeId>(parent));
      auto add = [&](std::vector<int>& into, const std::vector<int>& from) {
        if (m.is_primitive(child)) into.push_back(child);
        else into.insert(into.end(), from.begin(), from.end());
      };
      if (!(r & starts).is_empty()) add(out.begin_set[t], out.begin_set[c]);
      if (!(r & finishes).is_empty()) add(out.end_set[t], out.end_set[c]);
    }
  }
}

// With one arm, two steps cannot start or finish together (their first or last primitives would
// run at once), and a primitive can overlap nothing: the relations between siblings that say so
// are pruned, level by level from the primitives up, and a relation left empty rejects the agent.
bool prune_for_capacity(const PlanModel& m, NetworkPruning& pruning) {
  if (m.capacity > 1) return true;
  const Relation together = Relation(Base::starts) | Base::started_by | Base::finishes | Base::finished_by | Base::equal;
  const Relation within = Relation(Base::during);
  for (int parent : m.levels) {
    const std::vector<int>& kids = m.children_of(parent);
    for (std::size_t i = 0; i < kids.size(); ++i) {
      for (std::size_t j = i + 1; j < kids.size(); ++j) {
        const int x = kids[i], y = kids[j];
        const bool px = m.is_primitive(x), py = m.is_primitive(y);
        Relation keep = ~together;
        if (px && py) keep = before_or_meets() | after_or_met();
        else if (px) keep = before_or_meets() | after_or_met() | within;
        else if (py) keep = before_or_meets() | after_or_met() | within.converse();
        if (!pruning.narrow(x, y, keep)) return false;
      }
    }
  }
  return true;
}

// The candidate stages at a point of the depth-first search, best first. Preferred are the
// primitives of the higher-level step most recently started (an agent finishes what it has
// begun: the transitions between begin- and end-sets), then those of its own order in the plan.
std::vector<std::vector<int>> candidates(const OrderingSearch& search, const Progress& p) {
  const PlanModel& m = search.model();
  const std::vector<int> ready = search.available(p);
  auto affinity = [&](int a) {
    int best = -1;
    for (int t : m.ancestors[static_cast<std::size_t>(search.primitive(a))]) {
      const auto sp = p.span[static_cast<std::size_t>(t)];
      if (sp.first >= 0) best = std::max(best, sp.first * 1024 + static_cast<int>(m.ancestors[static_cast<std::size_t>(t)].size()));
    }
    return best;
  };
  std::vector<std::pair<int, int>> keyed;
  for (int a : ready) keyed.emplace_back(-affinity(a), a);
  std::stable_sort(keyed.begin(), keyed.end());
  std::vector<std::vector<int>> out;
  auto add = [&](std::vector<int> stage) {
    std::sort(stage.begin(), stage.end());
    if (static_cast<int>(stage.size()) <= m.capacity && std::find(out.begin(), out.end(), stage) == out.end()) {
      out.push_back(std::move(stage));
    }
  };
  constexpr std::size_t seeds_filled = 4, partners_tried = 8;
  for (std::size_t i = 0; i < keyed.size(); ++i) {
    const int a = keyed[i].second;
    std::vector<int> seed{a};
    for (int b : search.partners(p, a)) seed.push_back(b);
    if (static_cast<int>(seed.size()) > m.capacity) continue;
    // With arms to spare, the fullest stage first: the seed and the next primitives it can share one with.
    if (m.capacity > 1 && i < seeds_filled) {
      std::vector<int> stage = seed;
      std::size_t tried = 0;
      for (const auto& [k2, b] : keyed) {
        if (static_cast<int>(stage.size()) >= m.capacity || tried >= partners_tried) break;
        if (std::find(stage.begin(), stage.end(), b) != stage.end()) continue;
        ++tried;
        stage.push_back(b);
        if (search.check_stage(p, stage)) stage.pop_back();
      }
      if (stage.size() > seed.size()) add(stage);
    }
    add(seed);
  }
  return out;
}

void depth_first(OrderingSearch& search, const TranslateLimits& limits, const Deadline& deadline, AgentPlan& out) {
  Progress p = search.start();
  struct Frame {
    std::vector<std::vector<int>> options;
    std::size_t next = 0;
    Undo undo;
    bool applied = false;
  };
  std::vector<Frame> stack;
  stack.push_back({candidates(search, p), 0, {}, false});
  const auto deadline_nodes = limits.max_nodes;
  while (!stack.empty()) {
    Frame& top = stack.back();
    if (top.applied) {
      search.revert(p, top.undo);
      top.applied = false;
      ++out.stats.backtracks;
    }
    if (top.next >= top.options.size()) {
      stack.pop_back();
      continue;
    }
    if (limits.progress) limits.progress->fetch_add(1, std::memory_order_relaxed);
    if (++out.stats.nodes > deadline_nodes) {
      limit_reached(out, fmt::format("the search tried {} partial orderings (raise the limit with --max-nodes)", deadline_nodes));
      return;
    }
    if (auto why = deadline.passed()) {
      limit_reached(out, std::move(*why));
      return;
    }
    const std::vector<int> stage = top.options[top.next++];
    StageDraft draft;
    if (auto f = search.check_stage(p, stage, &draft)) {
      search.note_failure(p, *f);
      continue;
    }
    Undo u;
    std::optional<Failure> f = search.apply(p, stage, draft, &u);
    if (!f && p.done == search.model().primitives.size()) {
      f = search.goal_holds(p);
      if (!f) {
        search.accept(p, out);
        return;
      }
    }
    if (f) {
      search.note_failure(p, *f);
      search.revert(p, u);
      continue;
    }
    top.undo = std::move(u);
    top.applied = true;
    stack.push_back({candidates(search, p), 0, {}, false});
  }
  search.reject(out);
}

}  // namespace

void derive_by_endpoint(const PlanModel& m, const Simulation& sim, const planner::State& initial,
                        const TranslateLimits& limits, const Deadline& deadline, AgentPlan& out) {
  endpoint_sets(m, out);
  NetworkPruning pruning(m, out);
  if (!prune_for_capacity(m, pruning) || !pruning.propagate()) return;
  OrderingSearch search(m, sim, out.network, initial);
  depth_first(search, limits, deadline, out);
  // No ordering with the objects held as the plan holds them: again, setting some down.
  if (search.retry_with_set_down(out)) depth_first(search, limits, deadline, out);
}

}  // namespace aip::translate::detail
