// A fixed agent's pose, the world-to-agent frame, and the reach of a fixed agent checked over
// every position the objects it handles take in the plan.
#include "aip/translate/pose.hpp"

#include <cmath>
#include <map>
#include <set>

#include <fmt/format.h>

#include "aip/translate/detail/reach.hpp"
#include "aip/translate/detail/step_constraints.hpp"

namespace aip::translate {

using planner::ConstId;

std::optional<Point> point_of(const model::Value& v) {
  if (v.kind != model::Value::Kind::position || v.position.size() != 3) return std::nullopt;
  return Point{v.position[0].si, v.position[1].si, v.position[2].si};
}

std::optional<Pose> fixed_pose(const model::Model& m, const model::Instance& agent) {
  const model::Value* base = model::role_value(m, agent, model::Role::base);
  const std::optional<Point> at = base ? point_of(*base) : std::nullopt;
  if (!at) return std::nullopt;
  Pose p;
  p.base = *at;
  auto quantity = [&](model::Role r) {
    const model::Value* v = model::role_value(m, agent, r);
    return v && v->kind == model::Value::Kind::quantity ? v->quantity.si : 0.0;
  };
  p.heading = quantity(model::Role::heading);
  p.shoulder_height = quantity(model::Role::shoulder_height);
  return p;
}

Point to_agent_frame(const Pose& pose, const Point& world) {
  const double dx = world[0] - pose.base[0], dy = world[1] - pose.base[1];
  const double c = std::cos(pose.heading), s = std::sin(pose.heading);
  return {c * dx + s * dy, -s * dx + c * dy, world[2] - pose.base[2]};
}

double distance_from_shoulder(const Pose& pose, const Point& world) {
  const Point s = pose.shoulder();
  return std::hypot(world[0] - s[0], world[1] - s[1], world[2] - s[2]);
}

namespace detail {

// An agent bolted to its mount reaches an object wherever the object is while the agent works on
// it, and the agent is what moves the objects it handles: so every position such an object takes
// in the plan (its initial point or place, and every point or place a step's effect gives it) is
// one the arm must reach, held objects included. Checked once over the plan, not per ordering.
std::vector<Rejection> reach_rejections(planner::Domain& d, const planner::World& world, const PlanModel& model,
                                        const model::Instance& agent) {
  std::vector<Rejection> out;
  const std::optional<Pose> pose = fixed_pose(d.model, agent);
  if (!pose) return out;
  const std::optional<std::string_view> coordinates = d.model.role(model::Role::coordinates);
  const std::optional<std::string_view> location = d.model.role(model::Role::location);
  const std::optional<std::string_view> base = d.model.role(model::Role::base);
  if (!coordinates || !model.reach) return out;  // listed by unchecked_roles
  const planner::Symbol coords = d.symbols.intern(std::string(*coordinates));
  const std::optional<planner::Symbol> loc =
      location ? std::optional<planner::Symbol>(d.symbols.intern(std::string(*location))) : std::nullopt;
  auto point_const = [&](ConstId c) { return point_of(d.constants.value(c)); };
  // The object whose value gives a point: the object itself, or the place it is at.
  struct Seen {
    Point at;
    const model::Instance* given_by = nullptr;
  };
  auto place_point = [&](ConstId place) -> std::optional<Seen> {
    const model::Instance* p = d.constants.value(place).object;
    const model::Value* v = p ? model::role_value(d.model, *p, model::Role::coordinates) : nullptr;
    const std::optional<Point> at = v ? point_of(*v) : std::nullopt;
    return at ? std::optional<Seen>(Seen{*at, p}) : std::nullopt;
  };
  // What the plan's steps write of each object's point or place, in plan order: one pass.
  std::map<ConstId, std::vector<std::pair<bool, ConstId>>> written;  // (a place?, the value)
  for (int s : model.primitives) {
    for (const auto& [f, v] : model.of(s).effects) {
      if (f.args.empty() || f.args[0].is_var()) continue;
      if (f.attr == coords) written[f.args[0].id].emplace_back(false, v);
      else if (loc && f.attr == *loc) written[f.args[0].id].emplace_back(true, v);
    }
  }
  auto positions = [&](ConstId o) {
    std::vector<Seen> at;
    const model::Instance* inst = d.constants.value(o).object;
    if (auto c = world.initial.get(planner::Fluent{coords, {planner::Term::constant(o)}})) {
      if (auto p = point_const(*c)) at.push_back({*p, inst});
    }
    if (loc) {
      if (auto l = world.initial.get(planner::Fluent{*loc, {planner::Term::constant(o)}})) {
        if (auto p = place_point(*l)) at.push_back(*p);
      }
    }
    if (auto it = written.find(o); it != written.end()) {
      for (const auto& [is_place, v] : it->second) {
        if (!is_place) {
          if (auto p = point_const(v)) at.push_back({*p, inst});
        } else if (auto p = place_point(v)) {
          at.push_back(*p);
        }
      }
    }
    return at;
  };
  std::set<ConstId> checked;
  for (int s : model.primitives) {
    for (const planner::Term& t : bound_args(*model.plan, model.step(s))) {
      if (t.is_var() || d.constants.value(t.id).kind != model::Value::Kind::object || !checked.insert(t.id).second) continue;
      const Seen* farthest = nullptr;
      double most = 0;
      const std::vector<Seen> at = positions(t.id);
      for (const Seen& p : at) {
        const double r = distance_from_shoulder(*pose, p.at);
        if (r > *model.reach && r > most) most = r, farthest = &p;
      }
      if (!farthest) continue;
      Rejection rej;
      rej.kind = Rejection::Kind::physical;
      rej.step = s;
      const std::string what = d.constants.value(t.id).object->name;
      const std::string where = farthest->given_by->name == what ? "" : fmt::format(" (at {})", farthest->given_by->name);
      rej.message = fmt::format("{} cannot {}: {}{} is {:.2f} m from the shoulder of {}, mounted at ({:.2f} m, {:.2f} m, "
                                "{:.2f} m), farther than its reach of {:.2f} m",
                                agent.name, model.of(s).call, what, where, most, agent.name, pose->base[0], pose->base[1],
                                pose->base[2], *model.reach);
      rej.object = farthest->given_by;
      rej.object_property = std::string(*coordinates);
      if (base) rej.agent_property = std::string(*base);
      out.push_back(std::move(rej));
    }
  }
  return out;
}

}  // namespace detail

}  // namespace aip::translate
