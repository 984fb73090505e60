// Orderings in stages: the readiness of primitives, the check of a stage, adding and undoing it,
// and the agent's plan made of the ordering found or the reasons none was.
#include "aip/translate/detail/ordering.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "aip/translate/detail/relations.hpp"

namespace aip::translate::detail {

using planner::ConstId;
using temporal::NodeId;
using temporal::Relation;

OrderingSearch::OrderingSearch(const PlanModel& m, const Simulation& sim, const temporal::Network& network,
                               const planner::State& initial)
    : m_(m), sim_(sim), network_(network), initial_(initial) {
  const std::size_t n = m_.primitives.size();
  blocks_.assign(n, {});
  blockers_.assign(n, {});
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = 0; b < n; ++b) {
      if (a == b || !cannot_follow(m_.primitives[a], m_.primitives[b])) continue;
      blocks_[b].push_back(static_cast<int>(a));
      blockers_[a].push_back(static_cast<int>(b));
    }
  }
  // The constraints between steps that primitives' stages do not settle by themselves: those
  // with a higher-level step on one side.
  const std::size_t steps = m_.plan->steps.size();
  constraints_.assign(steps, {});
  for (std::size_t x = 2; x < steps; ++x) {
    for (std::size_t y = x + 1; y < steps; ++y) {
      if (m_.plan->steps[x].primitive && m_.plan->steps[y].primitive) continue;
      if (rel(static_cast<int>(x), static_cast<int>(y)).is_universal() || m_.related(static_cast<int>(x), static_cast<int>(y))) continue;
      constraints_[x].push_back(static_cast<int>(y));
      constraints_[y].push_back(static_cast<int>(x));
    }
  }
}

Relation OrderingSearch::rel(int x, int y) const { return network_.get(static_cast<NodeId>(x), static_cast<NodeId>(y)); }

bool OrderingSearch::cannot_follow(int x, int y) const { return (rel(x, y) & before_or_meets()).is_empty(); }

Progress OrderingSearch::start() const {
  Progress p(initial_);
  const std::size_t n = m_.primitives.size();
  p.scheduled.assign(n, 0);
  p.pending.assign(n, 0);
  p.remaining.assign(m_.plan->steps.size(), 0);
  p.span.assign(m_.plan->steps.size(), {-1, -1});
  p.arms.assign(n, {});
  for (std::size_t a = 0; a < n; ++a) {
    p.pending[a] = static_cast<int>(blockers_[a].size());
    for (int t : m_.ancestors[static_cast<std::size_t>(m_.primitives[a])]) ++p.remaining[static_cast<std::size_t>(t)];
  }
  return p;
}

std::vector<int> OrderingSearch::available(const Progress& p) const {
  std::vector<int> out;
  for (std::size_t a = 0; a < m_.primitives.size(); ++a) {
    if (!p.scheduled[a] && p.pending[a] < m_.capacity) out.push_back(static_cast<int>(a));
  }
  return out;
}

std::vector<int> OrderingSearch::partners(const Progress& p, int a) const {
  std::vector<int> out;
  if (p.pending[static_cast<std::size_t>(a)] == 0) return out;
  for (int b : blockers_[static_cast<std::size_t>(a)]) {
    if (!p.scheduled[static_cast<std::size_t>(b)]) out.push_back(b);
  }
  return out;
}

std::optional<Failure> OrderingSearch::check_stage(const Progress& p, const std::vector<int>& stage,
                                                   StageDraft* draft) const {
  int hands = 0;
  for (int a : stage) hands += m_.of(primitive(a)).hands;
  if (hands > m_.capacity) return Failure::not_ready();
  for (int a : stage) {
    int inside = 0;
    for (int b : stage) {
      if (b != a && cannot_follow(primitive(a), primitive(b))) ++inside;
    }
    if (p.scheduled[static_cast<std::size_t>(a)] || p.pending[static_cast<std::size_t>(a)] != inside) {
      return Failure::not_ready(primitive(a));
    }
    for (int b : stage) {
      if (b <= a) continue;
      const int x = primitive(a), y = primitive(b);
      if ((rel(x, y) & overlapping()).is_empty()) {
        return Failure{Rejection::Kind::simultaneity, x, y,
                       fmt::format("{} and {} cannot be done at the same time", m_.name(x), m_.name(y)), nullptr};
      }
      if (auto f = sim_.apart(p.world, x, y)) return f;
    }
  }
  // The world: every condition holds as the stage starts, on arms of its own for each step.
  std::vector<int> steps;
  for (int a : stage) steps.push_back(primitive(a));
  return sim_.stage_holds(p.world, steps, p.span, p.last_arm, draft);
}

std::optional<Failure> OrderingSearch::apply(Progress& p, const std::vector<int>& stage, const StageDraft& draft,
                                             Undo* undo) {
  const int at = static_cast<int>(p.stages.size());
  const std::vector<std::vector<int>>& arms = draft.arms;
  std::vector<int> closed;
  std::vector<int> steps;
  for (std::size_t i = 0; i < stage.size(); ++i) {
    const int a = stage[i];
    p.scheduled[static_cast<std::size_t>(a)] = 1;
    for (int b : blocks_[static_cast<std::size_t>(a)]) --p.pending[static_cast<std::size_t>(b)];
    const int x = primitive(a);
    steps.push_back(x);
    p.arms[static_cast<std::size_t>(a)] = arms[i];
    if (const std::optional<ConstId> o = m_.patient(x); o && !arms[i].empty()) {
      auto it = p.last_arm.find(*o);
      if (undo) undo->last_arms.emplace_back(*o, it == p.last_arm.end() ? std::nullopt : std::optional<int>(it->second));
      p.last_arm[*o] = arms[i].front();
    }
    if (undo) undo->spans.emplace_back(x, p.span[static_cast<std::size_t>(x)]);
    p.span[static_cast<std::size_t>(x)] = {at, at};
    closed.push_back(x);
    for (int t : m_.ancestors[static_cast<std::size_t>(x)]) {
      auto& sp = p.span[static_cast<std::size_t>(t)];
      if (undo) undo->spans.emplace_back(t, sp);
      if (sp.first < 0) sp.first = at;
      sp.second = at;
      if (--p.remaining[static_cast<std::size_t>(t)] == 0) closed.push_back(t);
    }
  }
  if (undo) {
    undo->stage = stage;
    undo->journal = journal_.size();
  }
  for (std::size_t i = 0; i < stage.size(); ++i) {
    for (const auto& [f, v] : draft.writes[i]) p.world.set(f, {v, primitive(stage[i])}, undo ? &journal_ : nullptr);
  }
  p.stages.push_back(steps);
  p.done += stage.size();
  // The constraints of a higher-level step are settled once both sides are done.
  for (int x : closed) {
    for (int y : constraints_[static_cast<std::size_t>(x)]) {
      const auto sy = p.span[static_cast<std::size_t>(y)];
      const bool y_done = m_.is_primitive(y) ? sy.first >= 0 : sy.first >= 0 && p.remaining[static_cast<std::size_t>(y)] == 0;
      if (!y_done) continue;
      const Relation possible = span_relation(p.span[static_cast<std::size_t>(x)], sy);
      if (!(rel(x, y) & possible).is_empty()) continue;
      return Failure{Rejection::Kind::functional, x, y,
                     fmt::format("{} and {} would be {} where the plan says {}", m_.name(x), m_.name(y),
                                 temporal::to_string(possible), temporal::to_string(rel(x, y))),
                     nullptr};
    }
  }
  return std::nullopt;
}

void OrderingSearch::revert(Progress& p, Undo& u) {
  for (int a : u.stage) {
    p.scheduled[static_cast<std::size_t>(a)] = 0;
    for (int b : blocks_[static_cast<std::size_t>(a)]) ++p.pending[static_cast<std::size_t>(b)];
    for (int t : m_.ancestors[static_cast<std::size_t>(primitive(a))]) ++p.remaining[static_cast<std::size_t>(t)];
  }
  for (auto it = u.spans.rbegin(); it != u.spans.rend(); ++it) p.span[static_cast<std::size_t>(it->first)] = it->second;
  for (auto it = u.last_arms.rbegin(); it != u.last_arms.rend(); ++it) {
    if (it->second) p.last_arm[it->first] = *it->second;
    else p.last_arm.erase(it->first);
  }
  p.world.undo(journal_, u.journal);
  p.stages.pop_back();
  p.done -= u.stage.size();
}

void OrderingSearch::note_failure(const Progress& p, const Failure& f) {
  if (!f.reason) return;
  // Two steps tried together that cannot be: a choice of the search, not a reason, unless
  // nothing else is found.
  if (f.kind == Rejection::Kind::simultaneity) {
    if (simultaneous_.size() < 4) simultaneous_.push_back(f);
    return;
  }
  if (p.done > deepest_) {
    deepest_ = p.done;
    failures_.clear();
  }
  if (p.done == deepest_ && failures_.size() < 8 &&
      std::none_of(failures_.begin(), failures_.end(), [&](const Failure& g) { return g.message == f.message; })) {
    failures_.push_back(f);
  }
}

void OrderingSearch::accept(const Progress& p, AgentPlan& out) const {
  // Each step on the arms the search chose (the arm that last worked on its object when free,
  // else the first free one).
  out.accepted = true;
  out.stages = p.stages;
  out.span = p.span;
  std::vector<std::size_t> index(m_.plan->steps.size(), 0);
  for (std::size_t a = 0; a < m_.primitives.size(); ++a) {
    const auto x = static_cast<std::size_t>(m_.primitives[a]);
    out.arm[x] = p.arms[a].empty() ? 0 : p.arms[a].front();
    out.arms[x] = p.arms[a].empty() ? std::vector<int>{0} : p.arms[a];
    index[x] = a;
  }
  // The writes of each stage, replayed from the initial state.
  Overlay world(initial_);
  for (const std::vector<int>& stage : p.stages) {
    std::vector<StateWrite> writes;
    for (int x : stage) {
      for (auto& [f, v] : sim_.effects(world, x, p.arms[index[static_cast<std::size_t>(x)]])) writes.push_back({x, std::move(f), v});
    }
    for (const StateWrite& w : writes) world.set(w.fluent, {w.value, w.step}, nullptr);
    out.writes.push_back(std::move(writes));
  }
}

void OrderingSearch::reject(AgentPlan& out) {
  if (failures_.empty()) failures_ = simultaneous_;
  if (failures_.empty()) failures_.push_back({Rejection::Kind::functional, -1, -1, "no order of the steps works for the agent", nullptr});
  for (const Failure& f : failures_) {
    Rejection r;
    r.kind = f.kind;
    r.step = f.step;
    r.other = f.other;
    r.message = f.message;
    r.condition = f.condition;
    out.rejections.push_back(std::move(r));
  }
}

void limit_reached(AgentPlan& out, std::string what) {
  out.limit = true;
  Rejection r;
  r.kind = Rejection::Kind::limit;
  r.message = std::move(what);
  out.rejections.push_back(std::move(r));
}

}  // namespace aip::translate::detail
