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
  if (!m_.move && !set_down_) return sim_.stage_holds(p.world, steps, p.span, p.last_arm, draft);
  StageDraft own;
  StageDraft& d = draft ? *draft : own;
  if (set_down_) return check_with_stowage(p, steps, d);
  return check_in(p.world, steps, p.span, p.last_arm, d);
}

// Steps as one stage on `world`: their conditions on arms of their own, then a mobile agent's
// move to where they are worked from and what it holds on the way. `d` gets the arms, the
// writes and the arrival; what else it holds is kept.
std::optional<Failure> OrderingSearch::check_in(const Overlay& world, const std::vector<int>& steps,
                                                const std::vector<std::pair<int, int>>& span,
                                                const std::map<ConstId, int>& last_arm, StageDraft& d) const {
  if (auto f = sim_.stage_holds(world, steps, span, last_arm, &d)) return f;
  return m_.move ? check_moves(world, steps, d) : std::nullopt;
}

// Does inserted step `in` on `world`: the agent's arrival before it, then its writes.
void OrderingSearch::play(Overlay& world, const Inserted& in, Journal* journal) const {
  if (in.arrival) world.set(m_.agent_location(), {*in.arrival, -1}, journal);
  for (const auto& [f, v] : in.writes) world.set(f, {v, in.step}, journal);
}

// With objects the agent may set down: the stage as it is (after taking up again what it works
// on), else after setting down one object a hand holds, else all of them. The first failure is
// the reason when no set-down helps.
std::optional<Failure> OrderingSearch::check_with_stowage(const Progress& p, const std::vector<int>& steps, StageDraft& d) const {
  std::optional<Failure> first = check_world(p, steps, {}, d);
  if (!first || !first->reason) return first;
  std::vector<ConstId> candidates;
  for (ConstId o : sim_.held(p.world)) {
    if (!m_.stowage.count(o)) continue;
    if (std::any_of(steps.begin(), steps.end(), [&](int x) { return m_.patient(x) == o; })) continue;
    candidates.push_back(o);
  }
  std::vector<std::vector<ConstId>> tries;
  for (ConstId o : candidates) tries.push_back({o});
  if (candidates.size() > 1) tries.push_back(candidates);
  for (const std::vector<ConstId>& set_down : tries) {
    StageDraft t;
    if (!check_world(p, steps, set_down, t)) {
      d = std::move(t);
      return std::nullopt;
    }
  }
  return first;
}

// The stage's world check with the inserted steps before it: each object of `set_down` carried
// to its stowage and released, then each stowed object a step of the stage works on grasped and
// carried back to where it was set down from; each inserted step is checked as a stage of its
// own (its conditions on some arm, the agent's move to it, what it holds kept within reach).
std::optional<Failure> OrderingSearch::check_world(const Progress& p, const std::vector<int>& steps,
                                                   const std::vector<ConstId>& set_down, StageDraft& d) const {
  d = StageDraft{};
  std::vector<std::pair<ConstId, int>> take_up;  // the object and the step of the stage on it
  for (int x : steps) {
    const std::optional<ConstId> o = m_.patient(x);
    if (o && p.stowed.count(*o) && std::none_of(take_up.begin(), take_up.end(), [&](const auto& t) { return t.first == *o; })) {
      take_up.emplace_back(*o, x);
    }
  }
  if (set_down.empty() && take_up.empty()) return check_in(p.world, steps, p.span, p.last_arm, d);
  // The inserted steps are done on a copy of the world.
  Overlay world = p.world;
  std::map<ConstId, int> last_arm = p.last_arm;
  auto insert = [&](int s) -> std::optional<Failure> {
    StageDraft one;
    if (auto f = check_in(world, {s}, p.span, last_arm, one)) return f;
    const Inserted& in =
        d.inserted.emplace_back(Inserted{s, std::move(one.arms.front()), std::move(one.writes.front()), one.arrival, one.move});
    play(world, in, nullptr);
    if (const std::optional<ConstId> o = m_.patient(s); o && !in.arms.empty()) last_arm[*o] = in.arms.front();
    return std::nullopt;
  };
  for (ConstId o : set_down) {
    const Stowage& st = m_.stowage.at(o);
    // It comes back to where it is: a place a carry back was modelled for.
    const std::optional<ConstId> at = sim_.place_of_object(world, o);
    if (!at || !st.carry_back.count(*at)) return Failure::not_ready();
    if (auto f = insert(st.carry_there)) return f;
    if (auto f = insert(st.release)) return f;
    d.stowing.emplace_back(o, *at);
  }
  for (const auto& [o, x] : take_up) {
    const Stowage& st = m_.stowage.at(o);
    for (int s : {st.grasp, st.carry_back.at(p.stowed.at(o))}) {
      if (auto f = insert(s)) {
        // The reason is the plan's step that needs the object back.
        f->message = fmt::format("{} needs {} back from its stowage at {}, but {}", m_.name(x), sim_.value_text(o),
                                 sim_.value_text(st.place), f->message);
        f->step = x;
        return f;
      }
    }
    d.stowing.emplace_back(o, std::nullopt);
  }
  return check_in(world, steps, p.span, last_arm, d);
}

// A mobile agent goes where the stage is worked from, and what it holds stays within its reach
// wherever it goes: a move translation inserts before the stage, and each step of the stage that
// moves the agent, keeps every held object that does not go with it within reach.
std::optional<Failure> OrderingSearch::check_moves(const Overlay& world, const std::vector<int>& steps, StageDraft& d) const {
  const std::optional<ConstId> here = sim_.agent_place(world);
  const std::optional<ConstId> there = sim_.work_place(world, steps);
  d.arrival.reset();
  d.move = false;
  if (there && (!here || !sim_.within_reach(*here, *there))) {
    if (here) {
      if (auto f = sim_.keeps_hold(world, *there, -1, steps.front(), {})) return f;
      d.move = true;
    }
    d.arrival = there;
  }
  const planner::Fluent place = m_.agent_location();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!m_.of(steps[i]).moves_agent) continue;
    for (const auto& [f, to] : d.writes[i]) {
      if (!(f == place)) continue;
      // What goes with it: the objects the stage puts at the same place.
      std::vector<ConstId> carried;
      for (const Writes& w : d.writes) {
        for (const auto& [g, v] : w) {
          if (g.attr == *m_.location && v == to && g.args.size() == 1 && !g.args[0].is_var()) carried.push_back(g.args[0].id);
        }
      }
      if (auto fail = sim_.keeps_hold(world, to, steps[i], -1, carried)) return fail;
    }
  }
  return std::nullopt;
}

std::optional<Failure> OrderingSearch::apply(Progress& p, const std::vector<int>& stage, const StageDraft& draft,
                                             Undo* undo) {
  const int at = static_cast<int>(p.stages.size());
  const std::vector<std::vector<int>>& arms = draft.arms;
  if (undo) {
    undo->stage = stage;
    undo->journal = journal_.size();
  }
  // The arm that last worked on the object of step `x`, kept for undo.
  auto worked = [&](int x, const std::vector<int>& on) {
    const std::optional<ConstId> o = m_.patient(x);
    if (!o || on.empty()) return;
    auto it = p.last_arm.find(*o);
    if (undo) undo->last_arms.emplace_back(*o, it == p.last_arm.end() ? std::nullopt : std::optional<int>(it->second));
    p.last_arm[*o] = on.front();
  };
  // The steps inserted before the stage, in order.
  for (const Inserted& in : draft.inserted) {
    play(p.world, in, undo ? &journal_ : nullptr);
    worked(in.step, in.arms);
  }
  for (const auto& [o, to] : draft.stowing) {
    auto it = p.stowed.find(o);
    if (undo) undo->stowed.emplace_back(o, it == p.stowed.end() ? std::nullopt : std::optional<ConstId>(it->second));
    if (to) p.stowed[o] = *to;
    else p.stowed.erase(o);
  }
  p.inserted.push_back(draft.inserted);
  std::vector<int> closed;
  std::vector<int> steps;
  for (std::size_t i = 0; i < stage.size(); ++i) {
    const int a = stage[i];
    p.scheduled[static_cast<std::size_t>(a)] = 1;
    for (int b : blocks_[static_cast<std::size_t>(a)]) --p.pending[static_cast<std::size_t>(b)];
    const int x = primitive(a);
    steps.push_back(x);
    p.arms[static_cast<std::size_t>(a)] = arms[i];
    worked(x, arms[i]);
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
  if (draft.arrival) {
    p.world.set(m_.agent_location(), {*draft.arrival, -1}, undo ? &journal_ : nullptr);
    p.arrivals.emplace_back(Arrival{*draft.arrival, draft.move});
  } else {
    p.arrivals.emplace_back();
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
  for (auto it = u.stowed.rbegin(); it != u.stowed.rend(); ++it) {
    if (it->second) p.stowed[it->first] = *it->second;
    else p.stowed.erase(it->first);
  }
  p.inserted.pop_back();
  p.world.undo(journal_, u.journal);
  p.stages.pop_back();
  p.arrivals.pop_back();
  p.done -= u.stage.size();
}

void OrderingSearch::note_failure(const Progress& p, const Failure& f, FailureRank rank) {
  if (!f.reason) return;
  const Kept k{f, rank, noted_++};
  // Keeps the `most` first of `kept` (by `before`); with `unique`, one of each message.
  auto keep = [&](std::vector<Kept>& kept, std::size_t most, bool unique) {
    if (unique) {
      auto same = std::find_if(kept.begin(), kept.end(), [&](const Kept& g) { return g.failure.message == f.message; });
      if (same != kept.end()) {
        if (k.before(*same)) *same = k;
        return;
      }
    }
    kept.push_back(k);
    if (kept.size() > most) {
      kept.erase(std::max_element(kept.begin(), kept.end(), [](const Kept& a, const Kept& b) { return a.before(b); }));
    }
  };
  // Two steps tried together that cannot be: a choice of the search, not a reason, unless
  // nothing else is found.
  if (f.kind == Rejection::Kind::simultaneity) {
    keep(simultaneous_, 4, false);
    return;
  }
  if (p.done > deepest_) {
    deepest_ = p.done;
    failures_.clear();
  }
  if (p.done == deepest_) keep(failures_, 8, true);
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
  // The writes of each stage, replayed from the initial state; the steps inserted before it and
  // a mobile agent's arrivals with them.
  Overlay world(initial_);
  std::vector<std::vector<StateWrite>> writes;
  std::vector<std::vector<std::vector<StateWrite>>> inserted(p.stages.size());
  for (std::size_t k = 0; k < p.stages.size(); ++k) {
    for (const Inserted& in : p.inserted[k]) {
      play(world, in, nullptr);
      std::vector<StateWrite> own;
      for (const auto& [f, v] : in.writes) own.push_back({in.step, f, v});
      inserted[k].push_back(std::move(own));
    }
    if (k < p.arrivals.size() && p.arrivals[k]) {
      world.set(m_.agent_location(), {p.arrivals[k]->place, -1}, nullptr);
    }
    std::vector<StateWrite> stage_writes;
    for (int x : p.stages[k]) {
      for (auto& [f, v] : sim_.effects(world, x, p.arms[index[static_cast<std::size_t>(x)]])) stage_writes.push_back({x, std::move(f), v});
    }
    for (const StateWrite& w : stage_writes) world.set(w.fluent, {w.value, w.step}, nullptr);
    writes.push_back(std::move(stage_writes));
  }
  out.writes = std::move(writes);
  insert_steps(p, out, inserted);
}

// The steps the search decided on become steps of the agent's plan, each a stage of its own
// before the stage it was inserted for: the moves, the set-downs and the take-ups. Each is a
// subtask of that stage's first step's parent, named after the plan's own steps of its
// primitive (`move-to-N`, `carry-to-N`: N past every number the plan gives one); every later
// stage moves up, and the new steps are related to the others as the stages say.
void OrderingSearch::insert_steps(const Progress& p, AgentPlan& out,
                                  std::vector<std::vector<std::vector<StateWrite>>>& inserted) const {
  // Per stage k of the search's ordering, the stages inserted before it (a move before an
  // inserted step is a stage too), and the stage shifted[k] it becomes in the refined one.
  std::vector<int> before(p.stages.size(), 0), shifted(p.stages.size(), 0);
  std::size_t count = 0;
  for (std::size_t k = 0; k < p.stages.size(); ++k) {
    before[k] = p.arrivals[k] && p.arrivals[k]->move ? 1 : 0;
    for (const Inserted& in : p.inserted[k]) before[k] += in.move ? 2 : 1;
    count += static_cast<std::size_t>(before[k]);
    shifted[k] = static_cast<int>(k + count);
  }
  if (count == 0) return;
  for (auto& sp : out.span) {
    if (sp.first >= 0) sp = {shifted[static_cast<std::size_t>(sp.first)], shifted[static_cast<std::size_t>(sp.second)]};
  }
  // Per primitive name, the last number the plan gives a step of it.
  std::map<std::string, int> numbers;
  auto next_name = [&](const std::string& primitive) {
    auto [it, fresh] = numbers.emplace(primitive, 0);
    if (fresh) {
      const std::string prefix = primitive + "-";
      for (const planner::PlanStep& s : out.plan.steps) {
        if (s.name.rfind(prefix, 0) != 0) continue;
        const std::string rest = s.name.substr(prefix.size());
        if (!rest.empty() && rest.size() < 9 && std::all_of(rest.begin(), rest.end(), [](char c) { return c >= '0' && c <= '9'; })) {
          it->second = std::max(it->second, std::stoi(rest));
        }
      }
    }
    return fmt::format("{}-{}", primitive, ++it->second);
  };
  Ordering stages;
  std::vector<std::vector<StateWrite>> writes;
  const planner::Fluent place = m_.location ? m_.agent_location() : planner::Fluent{};
  for (temporal::Network* net : {&out.plan.network, &out.network}) net->reserve(net->size() + count);
  for (std::size_t k = 0; k < p.stages.size(); ++k) {
    const int first = p.stages[k].front();
    int at = shifted[k] - before[k];
    // One new step: its plan step, its stage, its writes, its relations in both networks.
    auto add = [&](planner::PlanStep step, std::vector<int> arms, std::vector<StateWrite> own) {
      step.name = next_name(step.primitive->name);
      step.parent = m_.step(first).parent;
      const int s = static_cast<int>(out.plan.steps.size());
      out.plan.steps.push_back(std::move(step));
      out.span.emplace_back(at, at);
      for (int t = out.plan.steps.back().parent; t >= 0; t = out.plan.steps[static_cast<std::size_t>(t)].parent) {
        auto& sp = out.span[static_cast<std::size_t>(t)];
        sp.first = std::min(sp.first, at);
      }
      out.arm.push_back(arms.empty() ? 0 : arms.front());
      out.arms.push_back(arms.empty() ? std::vector<int>{0} : arms);
      if (!out.begin_set.empty()) out.begin_set.emplace_back();
      if (!out.end_set.empty()) out.end_set.emplace_back();
      stages.push_back({s});
      for (StateWrite& w : own) w.step = s;
      writes.push_back(std::move(own));
      for (temporal::Network* net : {&out.plan.network, &out.network}) {
        const temporal::NodeId n = net->add_node(out.plan.steps.back().name);
        const auto f = static_cast<NodeId>(first);
        for (NodeId j = 0; j < n; ++j) {
          const auto sj = j < out.span.size() ? out.span[j] : std::pair<int, int>{-1, -1};
          if (j < 2) net->set(n, j, net->get(f, j));  // the initial state and the goal, as for the step it precedes
          else if (sj.first >= 0) net->set(n, j, span_relation({at, at}, sj));
        }
      }
      ++at;
    };
    auto move = [&](ConstId to) {
      planner::PlanStep step;
      step.primitive = m_.move;
      step.args = {planner::Term::constant(to)};
      add(std::move(step), {}, {StateWrite{-1, place, to}});
    };
    for (std::size_t i = 0; i < p.inserted[k].size(); ++i) {
      const Inserted& in = p.inserted[k][i];
      if (in.move && in.arrival) move(*in.arrival);
      add(m_.step(in.step), in.arms, std::move(inserted[k][i]));
    }
    if (p.arrivals[k] && p.arrivals[k]->move) move(p.arrivals[k]->place);
    stages.push_back(p.stages[k]);
    writes.push_back(std::move(out.writes[k]));
  }
  out.stages = std::move(stages);
  out.writes = std::move(writes);
}

bool OrderingSearch::retry_with_set_down(AgentPlan& out) {
  if (out.accepted || out.limit || set_down_ || m_.stowage.empty()) return false;
  out.rejections.clear();
  set_down_ = true;
  deepest_ = 0;
  failures_.clear();
  simultaneous_.clear();
  return true;
}

void OrderingSearch::reject(AgentPlan& out) {
  std::vector<Kept>& kept = failures_.empty() ? simultaneous_ : failures_;
  std::sort(kept.begin(), kept.end(), [](const Kept& a, const Kept& b) { return a.before(b); });
  std::vector<Failure> reasons;
  for (Kept& k : kept) reasons.push_back(std::move(k.failure));
  kept.clear();
  if (reasons.empty()) reasons.push_back({Rejection::Kind::functional, -1, -1, "no order of the steps works for the agent", nullptr});
  // A step translation would have inserted is no step of the plan a rejection can point at.
  auto planned = [&](int s) { return s >= 0 && !m_.is_inserted(s) ? s : -1; };
  for (const Failure& f : reasons) {
    Rejection r;
    r.kind = f.kind;
    r.step = planned(f.step);
    r.other = planned(f.other);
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
