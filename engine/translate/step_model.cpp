// The step model of a plan for one agent: the plan's ground conditions and effects per step, the
// agent's functional rules on each primitive, the arms each needs, and the hierarchy.
#include "aip/translate/detail/step_model.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "aip/planner/expansion.hpp"
#include "aip/translate/detail/physical.hpp"
#include "aip/translate/detail/step_constraints.hpp"
#include "aip/translate/physical.hpp"
#include "aip/translate/pose.hpp"

namespace aip::translate::detail {

using planner::ConstId;
using planner::Fluent;
using planner::Symbol;
using planner::Term;

bool PlanModel::related(int x, int y) const {
  const auto& ax = ancestors[static_cast<std::size_t>(x)];
  const auto& ay = ancestors[static_cast<std::size_t>(y)];
  return std::find(ax.begin(), ax.end(), y) != ax.end() || std::find(ay.begin(), ay.end(), x) != ay.end();
}

std::string PlanModel::name(int s) const {
  if (is_inserted(s)) return fmt::format("an inserted {}", of(s).call);
  return fmt::format("{} {}", step(s).name, of(s).call);
}

int capacity(const model::Model& m, const model::Instance& agent) {
  const model::Value* v = model::role_value(m, agent, model::Role::arms);
  if (!v || v->kind != model::Value::Kind::quantity) return 1;
  return std::max(1, static_cast<int>(v->quantity.si));
}

namespace {

// Each arm has its own copy of the state its characteristic declares (what it holds); the rest
// of the agent's state (where it is) is the agent's.
std::set<Symbol> per_arm_properties(planner::Domain& d, const model::Instance& agent, const std::set<std::string>& written) {
  std::set<Symbol> out;
  const std::optional<std::string_view> arms = d.model.role(model::Role::arms);
  if (!arms) return out;
  const auto& arm_kinds = d.declaring(*arms);  // the characteristics that declare the arms
  for (const model::Property* q : agent.properties) {
    if (written.count(q->name) && std::find(arm_kinds.begin(), arm_kinds.end(), q->declared_in) != arm_kinds.end()) {
      out.insert(d.symbols.intern(q->name));
    }
  }
  return out;
}

// The agent's functional conditions and effects on a step of `primitive` with arguments `args`.
void model_agent_rules(planner::Domain& d, const model::Instance& agent, ConstId self, const model::Primitive* primitive,
                       const std::vector<Term>& args, const std::set<std::string>& written,
                       const std::set<Symbol>& per_arm, StepModel& m) {
  for (const StepConstraint& sc : step_constraints(agent, primitive, args)) {
    const model::Constraint& k = *sc.constraint;
    auto rooted = [&](const model::Path& p) {
      RootedPath r;
      r.path = &p;
      for (const std::string& a : p.attrs) r.attrs.push_back(d.symbols.intern(a));
      r.per_arm = p.root.kind == model::Term::Kind::self && !r.attrs.empty() && per_arm.count(r.attrs[0]) > 0;
      r.root = path_root(d, p, self, sc);
      return r;
    };
    for (const auto* block : {&k.conditions.subgoals, &k.conditions.preconditions}) {
      for (const model::Condition& cond : *block) {
        if (!reads_written(cond.lhs, written) && !reads_written(cond.rhs, written)) continue;  // physical: checked already
        m.agent_conditions.push_back({&cond, rooted(cond.lhs), rooted(cond.rhs)});
      }
    }
    for (const auto* block : {&k.conditions.main_effects, &k.conditions.side_effects}) {
      for (const model::Condition& e : *block) {
        m.agent_effects.push_back({&e, rooted(e.lhs), rooted(e.rhs)});
        const RootedPath& w = m.agent_effects.back().lhs;
        if (e.lhs.root.kind == model::Term::Kind::self && w.attrs.size() == 1 && !w.per_arm) m.moves_agent = true;
      }
    }
  }
}

// The agent's own move: the primitive it performs of one place parameter that an agent constraint
// makes its `location` (stdlib: move-to). Only a mobile agent has one: a mounted agent goes nowhere.
const model::Primitive* own_move(const model::Model& m, const model::Instance& agent) {
  const std::optional<std::string_view> location = m.role(model::Role::location);
  if (!location || fixed_pose(m, agent)) return nullptr;
  for (const model::Characteristic* c : agent.linearization) {
    for (const model::Constraint& k : c->constraints) {
      if (!k.primitive || k.primitive->params.size() != 1 || k.params.size() != 1) continue;
      if (std::find(agent.can.begin(), agent.can.end(), k.primitive) == agent.can.end()) continue;
      for (const model::Condition& e : k.conditions.main_effects) {
        if (e.lhs.root.kind == model::Term::Kind::self && e.lhs.attrs.size() == 1 && e.lhs.attrs[0] == *location &&
            e.op == model::Op::eq && e.rhs.attrs.empty() && e.rhs.root.kind == model::Term::Kind::variable &&
            e.rhs.root.variable == k.params[0]) {
          return k.primitive;
        }
      }
    }
  }
  return nullptr;
}

// The agent's own primitives for setting an object down and taking it up, found from its
// constraints (stdlib `arm`), never by name: a grasp of one object makes `holding` that object;
// a release of one object it holds makes `holding` nil; a carry of an object it holds to a place
// makes its `location` that place.
struct Handling {
  const model::Primitive* grasp = nullptr;
  const model::Primitive* release = nullptr;
  const model::Primitive* carry = nullptr;
};

Handling own_handling(const model::Model& m, const model::Instance& agent) {
  const std::optional<std::string_view> holding = m.role(model::Role::holding);
  const std::optional<std::string_view> location = m.role(model::Role::location);
  Handling out;
  if (!holding || !location) return out;
  auto own = [](const model::Path& p, std::string_view attr) {
    return p.root.kind == model::Term::Kind::self && p.attrs.size() == 1 && p.attrs[0] == attr;
  };
  auto param = [](const model::Path& p, const model::Constraint& k, std::size_t i) {
    return p.attrs.empty() && p.root.kind == model::Term::Kind::variable && i < k.params.size() && p.root.variable == k.params[i];
  };
  auto nil = [](const model::Path& p) {
    return p.attrs.empty() && p.root.kind == model::Term::Kind::value && p.root.value.kind == model::Value::Kind::nil;
  };
  for (const model::Primitive* prim : agent.can) {
    bool gives = false, frees = false, needs_held = false, takes_agent = false;
    for (const StepConstraint& sc : step_constraints(agent, prim, {})) {
      const model::Constraint& k = *sc.constraint;
      for (const model::Condition& c : k.conditions.preconditions) {
        if (c.op == model::Op::eq && own(c.lhs, *holding) && param(c.rhs, k, 0)) needs_held = true;
      }
      for (const model::Condition& e : k.conditions.main_effects) {
        if (e.op == model::Op::eq && own(e.lhs, *holding) && param(e.rhs, k, 0)) gives = true;
        if (e.op == model::Op::eq && own(e.lhs, *holding) && nil(e.rhs)) frees = true;
      }
      for (const auto* block : {&k.conditions.main_effects, &k.conditions.side_effects}) {
        for (const model::Condition& e : *block) {
          if (e.op == model::Op::eq && own(e.lhs, *location) && param(e.rhs, k, 1)) takes_agent = true;
        }
      }
    }
    const std::size_t n = prim->params.size();
    if (n == 1 && gives && !out.grasp) out.grasp = prim;
    if (n == 1 && frees && needs_held && !out.release) out.release = prim;
    if (n == 2 && needs_held && takes_agent && !out.carry) out.carry = prim;
  }
  return out;
}

// A step translation may insert: `prim` on constant `args`, with the conditions and effects the
// object model gives it, expanded as the planner expands a primitive and bound to constants; a
// value it reads (`Place?.coordinates`) is bound as the world starts and stays one of its
// conditions, so a step done after that value has changed fails its check rather than write a
// stale one. Nullopt if a read has no value or a condition is quantified: it is not offered.
std::optional<planner::PlanStep> insertable(planner::Domain& d, const planner::World& world, const model::Primitive& prim,
                                            const std::vector<ConstId>& args) {
  const std::vector<std::optional<ConstId>> bound(args.begin(), args.end());
  planner::Expansion e = planner::expand_primitive(d, prim, bound);
  if (!e.error.empty() || e.nodes.empty() || !e.nodes[0].quantified.empty()) return std::nullopt;
  const planner::ExpansionNode& n = e.nodes[0];
  std::vector<std::optional<ConstId>> value(e.vars.vars.size());
  auto ground = [&](const Term& t) -> std::optional<Term> {
    if (!t.is_var()) return t;
    if (t.id < value.size() && value[t.id]) return Term::constant(*value[t.id]);
    return std::nullopt;
  };
  auto ground_fluent = [&](const Fluent& f) -> std::optional<Fluent> {
    Fluent g{f.attr, {}};
    for (const Term& t : f.args) {
      const std::optional<Term> x = ground(t);
      if (!x) return std::nullopt;
      g.args.push_back(*x);
    }
    return g;
  };
  // The reads, in as many passes as a chain of them takes (`a.b.c` reads a.b, then its c).
  std::vector<const planner::Literal*> conditions;
  for (const auto* block : {&n.subgoals, &n.preconditions}) {
    for (const planner::Literal& l : *block) conditions.push_back(&l);
  }
  for (bool more = true; more;) {
    more = false;
    for (const planner::Literal* l : conditions) {
      if (l->binding || l->op != planner::Op::eq || !l->value.is_var() || ground(l->value)) continue;
      const std::optional<Fluent> f = ground_fluent(l->fluent);
      if (!f) continue;
      const std::optional<ConstId> have = world.initial.get(*f);
      if (!have) return std::nullopt;
      value[l->value.id] = *have;
      more = true;
    }
  }
  planner::PlanStep step;
  step.name = prim.name;
  step.primitive = &prim;
  for (ConstId a : args) step.args.push_back(Term::constant(a));
  for (const auto* block : {&n.subgoals, &n.preconditions}) {
    for (const planner::Literal& l : *block) {
      planner::Literal g = l;
      const std::optional<Fluent> f = ground_fluent(l.fluent);
      const std::optional<Term> v = ground(l.value);
      if (!f || !v) return std::nullopt;
      g.fluent = *f;
      g.value = *v;
      (block == &n.subgoals ? step.subgoals : step.preconditions).push_back(std::move(g));
    }
  }
  for (const planner::Effect& x : n.effects) {
    const std::optional<Fluent> f = ground_fluent(x.fluent);
    const std::optional<Term> v = ground(x.value);
    if (!f || !v) return std::nullopt;
    planner::Effect g = x;
    g.fluent = *f;
    g.value = *v;
    step.effects.push_back(std::move(g));
  }
  return step;
}

// Whether a fixed agent reaches place `p` from its shoulder (a mobile one goes there).
bool reaches_place(planner::Domain& d, const model::Instance& agent, const std::optional<double>& reach, ConstId p) {
  const std::optional<Pose> pose = fixed_pose(d.model, agent);
  if (!pose) return true;
  const model::Instance* place = d.constants.value(p).object;
  const model::Value* c = place ? model::role_value(d.model, *place, model::Role::coordinates) : nullptr;
  const std::optional<Point> at = c ? point_of(*c) : std::nullopt;
  return at && reach && distance_from_shoulder(*pose, *at) <= *reach;
}

// Step `s` of `plan` as the simulation reads it: its ground conditions and effects (`g`, as
// `planner::ground` makes them), its call and object, and for a primitive the arms it takes (its
// object's hands-needed) and the agent's rules on it.
StepModel model_step(planner::Domain& d, const planner::World& world, const model::Instance& agent, const planner::Plan& plan,
                     const planner::PlanStep& s, planner::GroundStep&& g, const std::set<std::string>& written,
                     const PlanModel& out, const std::optional<Symbol>& hands_needed) {
  StepModel m;
  m.conditions = std::move(g.conditions);
  m.effects = std::move(g.effects);
  m.call = planner::call_text(d, plan, s);
  const std::vector<Term> args = bound_args(plan, s);
  if (!args.empty() && !args[0].is_var()) m.patient = args[0].id;
  if (!s.primitive) return m;
  if (m.patient && hands_needed) {
    if (auto h = world.initial.get(Fluent{*hands_needed, {args[0]}})) {
      const model::Value& hv = d.constants.value(*h);
      if (hv.kind == model::Value::Kind::quantity) m.hands = std::clamp(static_cast<int>(hv.quantity.si), 1, out.capacity);
    }
  }
  model_agent_rules(d, agent, out.self, s.primitive, args, written, out.per_arm, m);
  return m;
}

// The set-downs the agent can make (docs/translation.md, "Setting a held object down"): for each
// object a primitive of the plan acts on that has a stowage, the agent's carry there, release and
// grasp, and a carry back to each place it may have been taken from; each physically possible
// for the agent (payload, grip, reach from a mount), or the object is not offered.
void model_stowage(planner::Domain& d, const planner::World& world, const model::Instance& agent,
                   const std::set<std::string>& written, const std::optional<Symbol>& hands_needed, PlanModel& out) {
  const Handling h = own_handling(d.model, agent);
  if (!h.grasp || !h.release || !h.carry || !d.model.role(model::Role::stowage) || !out.location || !out.holding) return;
  std::vector<ConstId> objects;
  for (int x : out.primitives) {
    const std::optional<ConstId> o = out.steps[static_cast<std::size_t>(x)].patient;
    if (o && std::find(objects.begin(), objects.end(), *o) == objects.end()) objects.push_back(*o);
  }
  auto is_place = [&](ConstId c) { return d.constants.value(c).kind == model::Value::Kind::object; };
  for (ConstId o : objects) {
    const model::Instance* inst = d.constants.value(o).object;
    const model::Value* v = inst ? model::role_value(d.model, *inst, model::Role::stowage) : nullptr;
    if (!v || v->kind != model::Value::Kind::object || !v->object) continue;
    const ConstId place = d.constants.object(v->object);
    if (!reaches_place(d, agent, out.reach, place)) continue;
    // Where it may be as it is set down: where it is, and where a step of the plan puts it.
    std::vector<ConstId> from;
    const Fluent where{*out.location, {Term::constant(o)}};
    if (auto at = world.initial.get(where); at && is_place(*at)) from.push_back(*at);
    for (int x : out.primitives) {
      for (const auto& [f, to] : out.steps[static_cast<std::size_t>(x)].effects) {
        if (f == where && is_place(to) && std::find(from.begin(), from.end(), to) == from.end()) from.push_back(to);
      }
    }
    // The steps, after the initial state and the goal: a plan of their own, which physical
    // validation and grounding read as they read the plan's.
    planner::Plan made;
    made.steps.resize(2);
    auto make = [&](const model::Primitive& prim, const std::vector<ConstId>& args) {
      std::optional<planner::PlanStep> s = insertable(d, world, prim, args);
      if (s) made.steps.push_back(std::move(*s));
      return s.has_value();
    };
    if (!make(*h.carry, {o, place}) || !make(*h.release, {o}) || !make(*h.grasp, {o})) continue;
    std::vector<ConstId> back;
    for (ConstId p : from) {
      if (p != place && reaches_place(d, agent, out.reach, p) && make(*h.carry, {o, p})) back.push_back(p);
    }
    // The agent's figures against the object's, as for the plan's own steps: steps 2 to 4 (the
    // carry there, the release, the grasp) must pass; a carry back that fails is left out.
    const std::vector<Rejection> why = physical_rejections(d, world, made, agent, written);
    auto fails = [&](std::size_t i) { return std::any_of(why.begin(), why.end(), [&](const Rejection& r) { return r.step == static_cast<int>(i); }); };
    if (fails(2) || fails(3) || fails(4)) continue;
    planner::GroundPlan g = planner::ground(d, made, nullptr);
    Stowage st;
    st.place = place;
    for (std::size_t i = 2; i < made.steps.size(); ++i) {
      if (fails(i)) continue;
      const int s = static_cast<int>(out.steps.size());
      out.steps.push_back(model_step(d, world, agent, made, made.steps[i], std::move(g.steps[i]), written, out, hands_needed));
      out.inserted.push_back(std::move(made.steps[i]));
      out.ancestors.emplace_back();
      if (i == 2) st.carry_there = s;
      else if (i == 3) st.release = s;
      else if (i == 4) st.grasp = s;
      else st.carry_back[back[i - 5]] = s;
    }
    if (!st.carry_back.empty()) out.stowage.emplace(o, std::move(st));
  }
}

}  // namespace

std::vector<std::string> unchecked_roles(const model::Model& lib, const PlanModel& model) {
  std::vector<std::string> out;
  auto need = [&](model::Role r, std::string_view check) {
    if (lib.role(r)) return;
    out.push_back(fmt::format("{} not checked: no property plays role '{}' (bind one with `role {} = PROPERTY`)", check,
                              model::role_name(r), model::role_name(r)));
  };
  need(model::Role::arms, "the agent's arms are taken as one, its concurrency");
  if (fixed_pose(lib, *model.agent)) {
    // A mounted agent: the reach from its shoulder to every object it handles.
    need(model::Role::coordinates, "the reach from the mount is");
    if (!model.reach) out.push_back(fmt::format("the reach from the mount is not checked: {} gives no reach", model.agent->name));
  }
  if (model.capacity > 1) {
    // Two hands at once: each within reach of the other's object, each object's hands counted.
    for (model::Role r : {model::Role::location, model::Role::coordinates, model::Role::reach}) {
      need(r, "two hands at once are");
    }
    need(model::Role::hands_needed, "the hands an object needs are");
  }
  return out;
}

PlanModel model_plan(planner::Domain& d, const planner::World& world, const planner::Plan& plan,
                     const model::Instance& agent, const std::set<std::string>& written) {
  PlanModel out;
  out.plan = &plan;
  out.planned = plan.steps.size();
  out.agent = &agent;
  planner::GroundPlan g = planner::ground(d, plan, &out.goals);
  out.steps.resize(plan.steps.size());
  const ConstId self = d.constants.object(&agent);
  out.capacity = capacity(d.model, agent);
  if (out.capacity > 1) out.per_arm = per_arm_properties(d, agent, written);
  for (int a = 0; a < out.capacity; ++a) {
    model::Value v;
    v.kind = model::Value::Kind::quantity;
    v.quantity.si = a;
    out.arm_consts.push_back(d.constants.intern(v));
  }
  // The properties read by meaning, as the library's roles name them; a check that needs one
  // the library does not bind is listed as not made (`unchecked`), never skipped silently.
  auto role = [&](model::Role r) -> std::optional<Symbol> {
    const std::optional<std::string_view> name = d.model.role(r);
    return name ? std::optional<Symbol>(d.symbols.intern(std::string(*name))) : std::nullopt;
  };
  const std::optional<Symbol> hands_needed = role(model::Role::hands_needed);
  out.location = role(model::Role::location);
  out.coordinates = role(model::Role::coordinates);
  out.holding = role(model::Role::holding);
  out.self = self;
  out.move = own_move(d.model, agent);
  if (out.location) out.parts = &d.parts();
  if (const model::Value* r = model::role_value(d.model, agent, model::Role::reach); r && r->kind == model::Value::Kind::quantity) {
    out.reach = r->quantity.si;
  }
  for (std::size_t i = 2; i < plan.steps.size(); ++i) {
    out.steps[i] = model_step(d, world, agent, plan, plan.steps[i], std::move(g.steps[i]), written, out, hands_needed);
    if (plan.steps[i].primitive) out.primitives.push_back(static_cast<int>(i));
  }
  // Subtasks by parent (index parent + 1: the top steps first), and ancestors, nearest first.
  out.children.assign(plan.steps.size() + 1, {});
  for (std::size_t i = 2; i < plan.steps.size(); ++i) {
    out.children[static_cast<std::size_t>(plan.steps[i].parent + 1)].push_back(static_cast<int>(i));
  }
  out.ancestors.resize(plan.steps.size());
  for (std::size_t i = 2; i < plan.steps.size(); ++i) {
    for (int p = plan.steps[i].parent, guard = 0; p >= 0 && guard < 100'000;
         p = plan.steps[static_cast<std::size_t>(p)].parent, ++guard) {
      out.ancestors[i].push_back(p);
    }
  }
  for (std::size_t i = 0; i < out.children.size(); ++i) {
    if (!out.children[i].empty()) out.levels.push_back(static_cast<int>(i) - 1);
  }
  auto depth = [&](int t) { return t < 0 ? 0 : out.ancestors[static_cast<std::size_t>(t)].size() + 1; };
  std::stable_sort(out.levels.begin(), out.levels.end(), [&](int a, int b) { return depth(a) > depth(b); });
  model_stowage(d, world, agent, written, hands_needed, out);
  return out;
}

}  // namespace aip::translate::detail
