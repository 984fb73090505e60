// Physical validation of one agent against a plan's objects.
#include "aip/translate/physical.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "aip/translate/detail/physical.hpp"
#include "aip/translate/detail/step_constraints.hpp"
#include "aip/translate/detail/step_model.hpp"

namespace aip::translate {

using planner::ConstId;

std::string_view to_string(Rejection::Kind k) {
  switch (k) {
    case Rejection::Kind::capability: return "capability";
    case Rejection::Kind::physical: return "physical";
    case Rejection::Kind::binding: return "binding";
    case Rejection::Kind::simultaneity: return "simultaneity";
    case Rejection::Kind::functional: return "functional";
    case Rejection::Kind::limit: return "limit";
  }
  return "?";
}

std::set<std::string> written_attributes(const model::Model& m) {
  std::set<std::string> out;
  for (const model::Characteristic& c : m.characteristics) {
    for (const model::Constraint& k : c.constraints) {
      for (const auto* block : {&k.conditions.main_effects, &k.conditions.side_effects}) {
        for (const model::Condition& e : *block) {
          if (!e.lhs.attrs.empty()) out.insert(e.lhs.attrs.back());
        }
      }
    }
  }
  return out;
}

bool reads_written(const model::Path& p, const std::set<std::string>& written) {
  return std::any_of(p.attrs.begin(), p.attrs.end(), [&](const std::string& a) { return written.count(a) > 0; });
}

std::vector<Rejection> physical_rejections(planner::Domain& d, const planner::World& world, const planner::Plan& plan,
                                           const model::Instance& agent) {
  return detail::physical_rejections(d, world, plan, agent, written_attributes(d.model));
}

std::vector<Rejection> detail::physical_rejections(planner::Domain& d, const planner::World& world,
                                                   const planner::Plan& plan, const model::Instance& agent,
                                                   const std::set<std::string>& written) {
  std::vector<Rejection> out;
  const ConstId self = d.constants.object(&agent);
  const std::optional<std::string_view> payload = d.model.role(model::Role::payload);
  const std::optional<std::string_view> hands_needed = d.model.role(model::Role::hands_needed);
  const int arms = capacity(d.model, agent);
  for (std::size_t i = 2; i < plan.steps.size(); ++i) {
    const planner::PlanStep& s = plan.steps[i];
    if (!s.primitive) continue;
    const std::string call = planner::call_text(d, plan, s);
    // The arms that carry the step's object share its load: the payload is per arm, and an
    // object that needs several hands is carried with that many (as many as the agent has).
    int hands = 1;
    const std::vector<planner::Term> args = detail::bound_args(plan, s);
    if (hands_needed && !args.empty() && !args[0].is_var()) {
      const std::optional<ConstId> h = planner::path_value(d, world.initial, args[0].id, {std::string(*hands_needed)});
      if (h && d.constants.value(*h).kind == model::Value::Kind::quantity) {
        hands = std::clamp(static_cast<int>(d.constants.value(*h).quantity.si), 1, arms);
      }
    }
    auto shared = [&](const model::Path& p) {
      return hands > 1 && payload && p.root.kind == model::Term::Kind::self && p.attrs.size() == 1 && p.attrs[0] == *payload;
    };
    if (std::find(agent.can.begin(), agent.can.end(), s.primitive) == agent.can.end()) {
      Rejection r;
      r.kind = Rejection::Kind::capability;
      r.step = static_cast<int>(i);
      r.message = fmt::format("{} cannot {}: it does not perform {}", agent.name, call, s.primitive->name);
      out.push_back(std::move(r));
      continue;
    }
    for (const detail::StepConstraint& sc : detail::step_constraints(agent, s.primitive, detail::bound_args(plan, s))) {
      const model::Constraint& k = *sc.constraint;
      auto root = [&](const model::Path& p) { return detail::path_root(d, p, self, sc); };
      // These properties never change: their values are the initial state's.
      auto value = [&](const model::Path& p) -> std::optional<ConstId> {
        const std::optional<ConstId> r = root(p);
        std::optional<ConstId> v = r ? planner::path_value(d, world.initial, *r, p.attrs) : std::nullopt;
        if (v && shared(p) && d.constants.value(*v).kind == model::Value::Kind::quantity) {
          model::Value all = d.constants.value(*v);
          all.quantity.si *= hands;
          v = d.constants.intern(all);
        }
        return v;
      };
      // `pump-27.mass = 14 kg`: the path with its root as bound, and its value.
      auto shown = [&](const model::Path& p, ConstId v) {
        std::string text = model::to_string(p);
        if (const std::optional<ConstId> r = root(p); r && p.root.kind != model::Term::Kind::value) {
          text = model::to_string(d.constants.value(*r));
          for (const std::string& attr : p.attrs) text += "." + attr;
        }
        if (shared(p)) {
          model::Value one = d.constants.value(v);
          one.quantity.si /= hands;
          return fmt::format("{} = {} per arm × {} hands", text, model::to_string(one), hands);
        }
        return text + " = " + model::to_string(d.constants.value(v));
      };
      for (const model::Condition& cond : k.conditions.preconditions) {
        if (reads_written(cond.lhs, written) || reads_written(cond.rhs, written)) continue;  // functional
        const std::optional<ConstId> lhs = value(cond.lhs), rhs = value(cond.rhs);
        // An unknown value is the object model's gap, not a rejection.
        if (!lhs || !rhs || planner::satisfies(d.constants, *lhs, cond.op, *rhs)) continue;
        std::string compared = shown(cond.lhs, *lhs);
        if (!cond.rhs.attrs.empty()) compared += ", " + shown(cond.rhs, *rhs);
        Rejection rej;
        rej.kind = Rejection::Kind::physical;
        rej.step = static_cast<int>(i);
        rej.condition = &cond;
        rej.message = fmt::format("{} cannot {}: {} fails ({})", agent.name, call, model::to_string(cond), compared);
        // Which side is the agent's capacity and which the object's property.
        for (const model::Path* side : {&cond.lhs, &cond.rhs}) {
          if (side->attrs.empty()) continue;
          if (side->root.kind == model::Term::Kind::self) {
            rej.agent_property = side->attrs.front();
          } else if (const std::optional<ConstId> r = root(*side); r && !rej.object) {
            const model::Value& v = d.constants.value(*r);
            if (v.kind == model::Value::Kind::object) {
              rej.object = v.object;
              rej.object_property = side->attrs.front();
            }
          }
        }
        out.push_back(std::move(rej));
      }
    }
  }
  return out;
}

}  // namespace aip::translate
