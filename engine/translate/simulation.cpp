// Functional simulation of a stage: the agent's and each arm's state as the stage starts, the
// conditions of its steps, and the writes they make.
#include "aip/translate/detail/simulation.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace aip::translate::detail {

using planner::ConstId;
using planner::Fluent;
using planner::Term;

// The state with some writes on top, for conditions read while another step acts.
struct Simulation::View {
  const Overlay& base;
  const Writes* extra;
  [[nodiscard]] std::optional<ConstId> get(const Fluent& f) const {
    if (extra) {
      for (const auto& [g, v] : *extra) {
        if (g == f) return v;
      }
    }
    if (auto v = base.get(f)) return v;
    // An arm's own state starts as the agent's.
    if (f.args.size() > 1) return get(Fluent{f.attr, {f.args[0]}});
    return std::nullopt;
  }
};

std::optional<Failure> Simulation::apart(const Overlay& world, int x, int y) const {
  // The agent is in one place: while it moves, its other hand cannot work where it was or where
  // it goes.
  for (const auto& [mover, other] : {std::pair{x, y}, std::pair{y, x}}) {
    if (m_.of(mover).moves_agent) {
      return Failure{Rejection::Kind::simultaneity, mover, other,
                     fmt::format("{} moves {}, so {} cannot be done at the same time", m_.name(mover), m_.agent->name,
                                 m_.name(other)),
                     nullptr};
    }
  }
  // ... and works in one place: steps on objects at places farther apart than its reach are not
  // done at once.
  const std::optional<ConstId> at_x = place_of(world, x), at_y = place_of(world, y);
  if (at_x && at_y && !within_reach(*at_x, *at_y)) {
    return Failure{Rejection::Kind::simultaneity, x, y,
                   fmt::format("{} works at {} and {} at {}, farther apart than {} reaches, so they cannot be done at the same time",
                               m_.name(x), value_text(at_x), m_.name(y), value_text(at_y), m_.agent->name),
                   nullptr};
  }
  return std::nullopt;
}

std::optional<Failure> Simulation::stage_holds(const Overlay& world, const std::vector<int>& steps,
                                               const std::vector<std::pair<int, int>>& span,
                                               const std::map<ConstId, int>& last_arm, StageDraft* draft) const {
  // Every condition holds as the stage starts, on arms of its own for each step; a higher-level
  // step two of them start is checked once.
  std::vector<std::vector<int>> chosen;
  std::vector<bool> busy(static_cast<std::size_t>(m_.capacity), false);
  std::vector<int> starting;
  for (int x : steps) {
    for (int t : m_.ancestors[static_cast<std::size_t>(x)]) {
      if (span[static_cast<std::size_t>(t)].first >= 0) continue;  // started already
      if (std::find(starting.begin(), starting.end(), t) != starting.end()) continue;
      if (auto f = conditions_hold(world, t, nullptr, -1)) return f;
      starting.push_back(t);
    }
    std::vector<int> mine;
    std::optional<Failure> first;
    for (int arm : arm_preference(last_arm, x)) {
      if (busy[static_cast<std::size_t>(arm)]) continue;
      if (auto f = conditions_hold(world, x, nullptr, arm)) {
        if (!first) first = f;
        continue;
      }
      mine.push_back(arm);
      busy[static_cast<std::size_t>(arm)] = true;
      if (static_cast<int>(mine.size()) == m_.of(x).hands) break;
    }
    if (static_cast<int>(mine.size()) < m_.of(x).hands) {
      if (first && m_.capacity > 1 && !m_.per_arm.empty() && first->condition) first->message += " on every free arm";
      return first ? first : Failure::not_ready(x);
    }
    chosen.push_back(std::move(mine));
  }
  // No step of the stage undoes another's condition, and no two write different values to one
  // fluent. The writes are kept for the stage's application.
  std::vector<Writes> writes;
  if (steps.size() > 1 || draft) {
    for (std::size_t i = 0; i < steps.size(); ++i) writes.push_back(effects(world, steps[i], chosen[i]));
  }
  if (steps.size() > 1) {
    for (std::size_t i = 0; i < steps.size(); ++i) {
      for (std::size_t j = 0; j < steps.size(); ++j) {
        if (i == j) continue;
        const int x = steps[i], y = steps[j];
        for (const auto& [f, v] : writes[j]) {
          for (const auto& [g, u] : writes[i]) {
            if (i < j && f == g && u != v) {
              return Failure{Rejection::Kind::functional, x, y,
                             fmt::format("{} and {} would write {} at once", m_.name(x), m_.name(y), fluent_text(f)), nullptr};
            }
          }
        }
        for (int arm : chosen[i]) {
          if (auto f = conditions_hold(world, x, &writes[j], arm)) {
            f->other = y;
            f->message += fmt::format(", once {} is done at the same time", m_.name(y));
            return f;
          }
        }
      }
    }
  }
  if (draft) {
    draft->arms = std::move(chosen);
    draft->writes = std::move(writes);
  }
  return std::nullopt;
}

// The arms to try a step on: the one that last worked on its object first, then in order.
std::vector<int> Simulation::arm_preference(const std::map<ConstId, int>& last_arm, int s) const {
  std::vector<int> out;
  if (const std::optional<ConstId> o = m_.patient(s)) {
    if (auto it = last_arm.find(*o); it != last_arm.end()) out.push_back(it->second);
  }
  for (int a = 0; a < m_.capacity; ++a) {
    if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
  }
  return out;
}

// Where step `s`'s patient is as the ordering stands: its `location`, if that is a place.
std::optional<ConstId> Simulation::place_of(const Overlay& world, int s) const {
  const std::optional<ConstId> o = m_.patient(s);
  return o ? place_of_object(world, *o) : std::nullopt;
}

std::optional<ConstId> Simulation::place_of_object(const Overlay& world, ConstId o) const {
  if (!m_.location) return std::nullopt;
  const std::optional<ConstId> at = world.get(Fluent{*m_.location, {Term::constant(o)}});
  if (!at || d_.constants.value(*at).kind != model::Value::Kind::object) return std::nullopt;
  return at;
}

// What arm `arm` holds: its own `holding` when each arm has one, else the agent's.
Fluent Simulation::holding_fluent(int arm) const {
  if (m_.per_arm.count(*m_.holding)) {
    return Fluent{*m_.holding, {Term::constant(m_.self), Term::constant(m_.arm_consts[static_cast<std::size_t>(arm)])}};
  }
  return Fluent{*m_.holding, {Term::constant(m_.self)}};
}

std::vector<ConstId> Simulation::held(const Overlay& world) const {
  std::vector<ConstId> out;
  if (!m_.holding) return out;
  const View v{world, nullptr};
  for (int arm = 0; arm < m_.capacity; ++arm) {
    const std::optional<ConstId> o = v.get(holding_fluent(arm));
    if (o && d_.constants.value(*o).kind == model::Value::Kind::object && std::find(out.begin(), out.end(), *o) == out.end()) {
      out.push_back(*o);
    }
  }
  return out;
}

// Whether the agent can work at places a and b at once: both hands within one arm's reach of
// each other (the places' coordinates no farther apart than the agent's `reach`); without
// coordinates or a reach, only at one place.
bool Simulation::within_reach(ConstId a, ConstId b) const {
  if (a == b) return true;
  const std::optional<double> r = distance(a, b);
  return r && m_.reach && *r <= *m_.reach;
}

// The distance between two places' points, if both have one.
std::optional<double> Simulation::distance(ConstId a, ConstId b) const {
  auto coordinates = [&](ConstId c) -> const model::Value* {
    const model::Instance* o = d_.constants.value(c).object;
    const model::Value* v = o ? model::role_value(d_.model, *o, model::Role::coordinates) : nullptr;
    return v && v->kind == model::Value::Kind::position ? v : nullptr;
  };
  const model::Value* pa = coordinates(a);
  const model::Value* pb = coordinates(b);
  if (!pa || !pb) return std::nullopt;
  double squared = 0;
  for (std::size_t i = 0; i < std::min(pa->position.size(), pb->position.size()); ++i) {
    const double dx = pa->position[i].si - pb->position[i].si;
    squared += dx * dx;
  }
  return std::sqrt(squared);
}

// The fluent of hop `i` of a path from `at`: an arm's own when the path starts at the agent with
// a per-arm property.
Fluent Simulation::hop(const RootedPath& p, std::size_t i, ConstId at, int arm) const {
  if (i == 0 && arm >= 0 && p.per_arm) {
    return Fluent{p.attrs[0], {Term::constant(at), Term::constant(m_.arm_consts[static_cast<std::size_t>(arm)])}};
  }
  return Fluent{p.attrs[i], {Term::constant(at)}};
}

std::optional<ConstId> Simulation::view_path(const View& v, const RootedPath& p, std::size_t count, int arm) const {
  std::optional<ConstId> at = p.root;
  for (std::size_t i = 0; i < count && at; ++i) at = v.get(hop(p, i, *at, arm));
  return at;
}

// Step `s`'s conditions (the plan's and the agent's, the agent's on `arm`) in the world, with
// `extra` written over it.
std::optional<Failure> Simulation::conditions_hold(const Overlay& world, int s, const Writes* extra, int arm) const {
  const View v{world, extra};
  const StepModel& m = m_.of(s);
  for (const planner::GroundCondition& c : m.conditions) {
    const std::optional<ConstId> have = c.binding ? std::optional<ConstId>(c.lhs) : v.get(c.fluent);
    if (have && planner::satisfies(d_.constants, *have, c.op, c.value)) continue;
    Failure f;
    f.step = s;
    f.other = c.binding ? -1 : world.writer(c.fluent);
    f.message = fmt::format("{} needs {}, but the value is {}", m_.name(s), c.text, value_text(have));
    if (f.other >= 0) f.message += fmt::format(" (written by {})", m_.name(f.other));
    return f;
  }
  for (const AgentRule& r : m.agent_conditions) {
    const std::optional<ConstId> lhs = view_path(v, r.lhs, r.lhs.attrs.size(), arm);
    const std::optional<ConstId> rhs = view_path(v, r.rhs, r.rhs.attrs.size(), arm);
    if (lhs && rhs && planner::satisfies(d_.constants, *lhs, r.condition->op, *rhs)) continue;
    Failure f;
    f.step = s;
    f.condition = r.condition;
    std::string shown;
    for (const RootedPath* side : {&r.lhs, &r.rhs}) {
      if (side->attrs.empty()) continue;
      const std::optional<ConstId> owner = view_path(v, *side, side->attrs.size() - 1, arm);
      const std::optional<ConstId> value = view_path(v, *side, side->attrs.size(), arm);
      std::string text = owner ? model::to_string(d_.constants.value(*owner)) + "." + d_.symbols.name(side->attrs.back())
                               : model::to_string(*side->path);
      text += " = " + value_text(value);
      if (owner) {
        const int w = world.writer(hop(*side, side->attrs.size() - 1, *owner, side->attrs.size() == 1 ? arm : -1));
        if (w >= 0) {
          text += fmt::format(" since {}", m_.name(w));
          if (f.other < 0) f.other = w;
        }
      }
      shown += (shown.empty() ? "" : ", ") + text;
    }
    f.message = fmt::format("{} cannot {} then: {} fails ({})", m_.agent->name, m.call, model::to_string(*r.condition), shown);
    return f;
  }
  return std::nullopt;
}

std::optional<ConstId> Simulation::work_place(const Overlay& world, const std::vector<int>& steps) const {
  for (int s : steps) {
    if (auto at = place_of(world, s)) return at;
  }
  return std::nullopt;
}

std::optional<ConstId> Simulation::agent_place(const Overlay& world) const {
  if (!m_.location) return std::nullopt;
  const std::optional<ConstId> at = world.get(m_.agent_location());
  if (!at || d_.constants.value(*at).kind != model::Value::Kind::object) return std::nullopt;
  return at;
}

std::optional<Failure> Simulation::keeps_hold(const Overlay& world, ConstId to, int mover, int before,
                                              const std::vector<ConstId>& carried) const {
  if (!m_.holding || !m_.location) return std::nullopt;
  const View v{world, nullptr};
  for (int arm = 0; arm < m_.capacity; ++arm) {
    const Fluent f = holding_fluent(arm);
    const std::optional<ConstId> held = v.get(f);
    if (!held || d_.constants.value(*held).kind != model::Value::Kind::object) continue;
    if (std::find(carried.begin(), carried.end(), *held) != carried.end()) continue;
    const std::optional<ConstId> at = world.get(Fluent{*m_.location, {Term::constant(*held)}});
    if (!at || d_.constants.value(*at).kind != model::Value::Kind::object || within_reach(to, *at)) continue;
    Failure out;
    out.kind = Rejection::Kind::functional;
    out.step = mover >= 0 ? mover : before;
    out.other = world.writer(f);
    const std::string going = mover >= 0 ? fmt::format("{} takes {} to {}", m_.name(mover), m_.agent->name, value_text(to))
                                         : fmt::format("{} is done at {}", m_.name(before), value_text(to));
    out.message = fmt::format("{}, but {} holds {} at {}{}, {}", going, m_.agent->name, value_text(held), value_text(at),
                              out.other >= 0 ? fmt::format(" (since {})", m_.name(out.other)) : "",
                              distance_text(to, *at));
    return out;
  }
  return std::nullopt;
}

// `1.43 m away, beyond its reach of 0.7 m`, or without the figures where a point is missing.
std::string Simulation::distance_text(ConstId a, ConstId b) const {
  const std::optional<double> r = distance(a, b);
  if (!r || !m_.reach) return fmt::format("and it does not reach from one to the other");
  return fmt::format("{:.2f} m away, beyond its reach of {:.2f} m", *r, *m_.reach);
}

void Simulation::carry_parts(const Overlay& world, Writes& out) const {
  if (!m_.parts || m_.parts->empty() || !m_.location) return;
  auto written = [&](const Fluent& f) {
    return std::any_of(out.begin(), out.end(), [&](const auto& w) { return w.first == f; });
  };
  const std::size_t n = out.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Fluent f = out[i].first;
    const ConstId value = out[i].second;
    if (f.args.size() != 1 || f.args[0].is_var()) continue;
    auto it = m_.parts->find(f.args[0].id);
    if (it == m_.parts->end()) continue;
    if (f.attr == *m_.location) {
      for (ConstId part : it->second) {
        const Fluent g{f.attr, {Term::constant(part)}};
        if (!written(g)) out.emplace_back(g, value);
      }
    } else if (m_.coordinates && f.attr == *m_.coordinates) {
      // Each part keeps its offset from the whole.
      const std::optional<ConstId> was = world.get(f);
      const model::Value to = d_.constants.value(value);  // a copy: interning below may move the pool
      if (!was || to.kind != model::Value::Kind::position) continue;
      const model::Value from = d_.constants.value(*was);
      if (from.kind != model::Value::Kind::position || from.position.size() != to.position.size()) continue;
      for (ConstId part : it->second) {
        const Fluent g{f.attr, {Term::constant(part)}};
        const std::optional<ConstId> at = world.get(g);
        if (!at || written(g)) continue;
        model::Value moved = d_.constants.value(*at);
        if (moved.kind != model::Value::Kind::position || moved.position.size() != to.position.size()) continue;
        for (std::size_t k = 0; k < moved.position.size(); ++k) moved.position[k].si += to.position[k].si - from.position[k].si;
        moved.where = {};
        out.emplace_back(g, d_.constants.intern(moved));
      }
    }
  }
}

Writes Simulation::effects(const Overlay& world, int s, const std::vector<int>& arms) const {
  const StepModel& m = m_.of(s);
  Writes out = m.effects;
  const View v{world, nullptr};
  for (const AgentRule& r : m.agent_effects) {
    if (r.lhs.attrs.empty()) continue;
    const std::vector<int> on = r.lhs.per_arm && !arms.empty() ? arms : std::vector<int>{-1};
    for (int arm : on) {
      const std::optional<ConstId> owner = view_path(v, r.lhs, r.lhs.attrs.size() - 1, arm);
      const std::optional<ConstId> value = view_path(v, r.rhs, r.rhs.attrs.size(), arm);
      if (owner && value) out.emplace_back(hop(r.lhs, r.lhs.attrs.size() - 1, *owner, r.lhs.attrs.size() == 1 ? arm : -1), *value);
    }
  }
  carry_parts(world, out);
  return out;
}

std::optional<Failure> Simulation::goal_holds(const Overlay& world) const {
  for (const planner::GroundCondition& c : m_.goals) {
    const std::optional<ConstId> have = c.binding ? std::optional<ConstId>(c.lhs) : world.get(c.fluent);
    if (have && planner::satisfies(d_.constants, *have, c.op, c.value)) continue;
    Failure f;
    f.other = c.binding ? -1 : world.writer(c.fluent);
    f.message = fmt::format("the goal {} does not hold at the end (the value is {})", c.text, value_text(have));
    return f;
  }
  return std::nullopt;
}

std::string Simulation::fluent_text(const Fluent& f) const {
  std::string out;
  if (!f.args.empty() && !f.args[0].is_var()) out = model::to_string(d_.constants.value(f.args[0].id)) + ".";
  out += d_.symbols.name(f.attr);
  if (f.args.size() > 1 && !f.args[1].is_var()) {
    out += fmt::format(" (arm {})", static_cast<int>(d_.constants.value(f.args[1].id).quantity.si) + 1);
  }
  return out;
}

std::string Simulation::value_text(std::optional<ConstId> v) const {
  return v ? model::to_string(d_.constants.value(*v)) : "unknown";
}

}  // namespace aip::translate::detail
