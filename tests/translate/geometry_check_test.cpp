// An independent geometric checker of accepted schedules, with its own reading of the world (the
// standard library's property names, its own distances, its own state replay): every shipped
// problem for every shipped agent, and random worlds with random mounts, positions and reaches.
// For every accepted schedule: each hand does one step at a time; nothing behind a cover in
// place is reached for; a fixed agent reaches, from its shoulder, every object a step handles and
// every object it holds, at every stage; a mobile agent's two hands at once work within its
// reach of each other, it works on each object from where it is (a place within its reach of
// the object's; where it is first not known, it starts where it first works), and everything it
// holds stays within its reach of where it is, at every stage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include <fmt/format.h>

#include "translate/support.hpp"

namespace aip::translate {
namespace {

using testing::translate_shipped;
using testing::translate_text;
using testing::Translated;

using P3 = std::array<double, 3>;

std::optional<P3> as_point(const model::Value& v) {
  if (v.kind != model::Value::Kind::position || v.position.size() != 3) return std::nullopt;
  return P3{v.position[0].si, v.position[1].si, v.position[2].si};
}

double quantity(const model::Instance& a, const char* name, double otherwise) {
  auto it = a.values.find(name);
  return it != a.values.end() && it->second.kind == model::Value::Kind::quantity ? it->second.quantity.si : otherwise;
}

double dist(const P3& a, const P3& b) { return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2])); }

class Checker {
 public:
  explicit Checker(const Translated& t) : d_(*t.domain), r_(t.result), state_(t.world.initial) {
    coordinates_ = d_.symbols.intern("coordinates");
    location_ = d_.symbols.intern("location");
    holding_ = d_.symbols.intern("holding");
    const model::Instance& a = *r_.agent;
    reach_ = quantity(a, "reach", 0);
    if (auto it = a.values.find("base"); it != a.values.end()) {
      if (auto b = as_point(it->second)) shoulder_ = P3{(*b)[0], (*b)[1], (*b)[2] + quantity(a, "shoulder-height", 0)};
    }
  }

  /// Every violation found, one line each; empty when the schedule keeps every rule.
  std::string run() {
    for (std::size_t k = 0; k < r_.stages.size(); ++k) {
      check_stage(k, r_.stages[k]);
      for (const StateWrite& w : r_.writes[k]) state_.set(w.fluent, w.value);
    }
    check_held(r_.stages.size());
    if (!shoulder_) check_held_nearby(r_.stages.size());
    return out_;
  }

 private:
  // A step's arguments as the plan binds them, the objects among them.
  std::vector<planner::ConstId> objects(int s) const {
    std::vector<planner::ConstId> out;
    for (planner::Term a : r_.plan.steps[static_cast<std::size_t>(s)].args) {
      while (a.is_var() && a.id < r_.plan.values.size() && !(r_.plan.values[a.id] == a)) a = r_.plan.values[a.id];
      if (!a.is_var() && d_.constants.value(a.id).kind == model::Value::Kind::object) out.push_back(a.id);
    }
    return out;
  }
  std::optional<planner::ConstId> get(planner::Symbol attr, planner::ConstId o) const {
    return state_.get(planner::Fluent{attr, {planner::Term::constant(o)}});
  }
  // Where an object is now: its point, else the point of the place it is at.
  std::optional<P3> where(planner::ConstId o) const {
    if (auto c = get(coordinates_, o)) {
      if (auto p = as_point(d_.constants.value(*c))) return p;
    }
    if (auto l = get(location_, o)) return where_place(*l);
    return std::nullopt;
  }
  std::optional<P3> where_place(planner::ConstId place) const {
    if (auto c = get(coordinates_, place)) return as_point(d_.constants.value(*c));
    return std::nullopt;
  }
  std::string name(planner::ConstId c) const { return model::to_string(d_.constants.value(c)); }

  void check_reach(std::size_t k, planner::ConstId o, const std::string& why) {
    const std::optional<P3> p = where(o);
    if (!p || !shoulder_) return;
    const double r = dist(*p, *shoulder_);
    if (r > reach_ + 1e-9) out_ += fmt::format("stage {}: {} {} is {:.3f} m from the shoulder, reach {:.3f} m\n", k, why, name(o), r, reach_);
  }

  // What the arms hold now: each arm's own `holding`, and the agent's.
  std::vector<planner::ConstId> held() const {
    std::vector<planner::ConstId> out;
    const planner::ConstId self = d_.constants.object(r_.agent);
    for (int arm = 0; arm < r_.capacity; ++arm) {
      model::Value v;
      v.kind = model::Value::Kind::quantity;
      v.quantity.si = arm;
      const planner::ConstId a = d_.constants.intern(v);
      for (const planner::Fluent& f : {planner::Fluent{holding_, {planner::Term::constant(self), planner::Term::constant(a)}},
                                       planner::Fluent{holding_, {planner::Term::constant(self)}}}) {
        const auto h = state_.get(f);
        if (h && d_.constants.value(*h).kind == model::Value::Kind::object) out.push_back(*h);
      }
    }
    return out;
  }

  // What the arms hold as stage k starts, within reach of a fixed agent's shoulder.
  void check_held(std::size_t k) {
    for (planner::ConstId h : held()) check_reach(k, h, "the held");
  }

  // Where a mobile agent is: the place of its `location`, or (not known yet) the one it first
  // works at, which the checker then takes as where it started.
  std::optional<planner::ConstId> agent_place() const {
    const auto at = get(location_, d_.constants.object(r_.agent));
    return at && d_.constants.value(*at).kind == model::Value::Kind::object ? at : std::nullopt;
  }

  // Every object a mobile agent holds is within its reach of where it is.
  void check_held_nearby(std::size_t k) {
    const std::optional<planner::ConstId> at = agent_place();
    if (!at) return;
    for (planner::ConstId h : held()) {
      if (const auto l = get(location_, h)) check_near(k, *at, *l, fmt::format("the held {}", name(h)));
    }
  }

  // A mobile agent at place `at` works on something at place `on`.
  void check_near(std::size_t k, planner::ConstId at, planner::ConstId on, const std::string& what) {
    if (at == on) return;
    const auto pa = where_place(at), po = where_place(on);
    if (!pa || !po) {
      out_ += fmt::format("stage {}: {} is at {}, the agent at {}\n", k, what, name(on), name(at));
    } else if (dist(*pa, *po) > reach_ + 1e-9) {
      out_ += fmt::format("stage {}: {} is at {}, {:.3f} m from the agent at {}, reach {:.3f} m\n", k, what, name(on),
                          dist(*pa, *po), name(at), reach_);
    }
  }

  void check_stage(std::size_t k, const std::vector<int>& stage) {
    // Each hand one step at a time, and no more hands than the agent has.
    std::set<int> hands;
    for (int s : stage) {
      for (int arm : r_.arms[static_cast<std::size_t>(s)]) {
        if (arm < 0 || arm >= r_.capacity) out_ += fmt::format("stage {}: step {} on arm {} of {}\n", k, s, arm, r_.capacity);
        if (!hands.insert(arm).second) out_ += fmt::format("stage {}: arm {} does two steps at once\n", k, arm);
      }
    }
    // Nothing behind a cover in place is reached for.
    static const std::set<std::string> reaching{"grasp", "push", "pull", "move-left", "move-right", "rotate-cw", "rotate-ccw"};
    const planner::Symbol attached = d_.symbols.intern("attached-p");
    for (int s : stage) {
      const planner::PlanStep& st = r_.plan.steps[static_cast<std::size_t>(s)];
      if (!st.primitive || !reaching.count(st.primitive->name)) continue;
      for (planner::ConstId o : objects(s)) {
        const model::Instance* inst = d_.constants.value(o).object;
        auto it = inst->values.find("access-cover");
        if (it == inst->values.end() || it->second.kind != model::Value::Kind::object) continue;
        const auto on = get(attached, d_.constants.object(it->second.object));
        if (on && model::to_string(d_.constants.value(*on)) == "yes") {
          out_ += fmt::format("stage {}: {} reaches {} behind {}, which is in place\n", k, st.primitive->name, inst->name,
                              it->second.object->name);
        }
      }
    }
    if (shoulder_) {
      for (int s : stage) {
        for (planner::ConstId o : objects(s)) check_reach(k, o, "the handled");
      }
      check_held(k);
      return;
    }
    // A mobile agent works on each object from where it is, and keeps what it holds near.
    for (int s : stage) {
      const auto o = objects(s);
      const auto l = o.empty() ? std::nullopt : get(location_, o[0]);
      if (!l || d_.constants.value(*l).kind != model::Value::Kind::object) continue;
      if (!agent_place()) state_.set(planner::Fluent{location_, {planner::Term::constant(d_.constants.object(r_.agent))}}, *l);
      check_near(k, *agent_place(), *l, fmt::format("the object of {}", r_.plan.steps[static_cast<std::size_t>(s)].name));
    }
    check_held_nearby(k);
    // A mobile agent is in one place: two hands at once work within its reach of each other.
    for (std::size_t i = 0; i < stage.size(); ++i) {
      for (std::size_t j = i + 1; j < stage.size(); ++j) {
        const auto oi = objects(stage[i]), oj = objects(stage[j]);
        if (oi.empty() || oj.empty()) continue;
        const auto li = get(location_, oi[0]), lj = get(location_, oj[0]);
        if (!li || !lj || *li == *lj) continue;
        const auto pi = where_place(*li), pj = where_place(*lj);
        if (pi && pj && dist(*pi, *pj) > reach_ + 1e-9) {
          out_ += fmt::format("stage {}: {} and {} are {:.3f} m apart at once, reach {:.3f} m\n", k, name(*li), name(*lj),
                              dist(*pi, *pj), reach_);
        }
      }
    }
  }

  planner::Domain& d_;
  const AgentPlan& r_;
  planner::State state_;
  planner::Symbol coordinates_ = 0, location_ = 0, holding_ = 0;
  double reach_ = 0;
  std::optional<P3> shoulder_;
  std::string out_;
};

TEST(GeometryCheck, EveryAcceptedScheduleOfEveryShippedProblemForEveryShippedAgentKeepsItsBody) {
  const std::vector<std::pair<std::string, std::string>> agents{{"puma-560.aip", "puma-560"}, {"dual-arm-robot.aip", "dual-arm-robot"},
      {"dexterous-robot.aip", "dexterous-robot"}, {"crew.aip", "crew-novice"}, {"crew.aip", "crew-expert"}, {"simulator.aip", "simulator"}};
  const std::vector<std::pair<std::string, std::string>> problems{
      {"examples/replace-pcb", "replace-board-7"},       {"examples/replace-pcb", "replace-board-7-by-task"},
      {"examples/replace-pcb", "replace-board-7-rack-off"}, {"examples/replace-pcb", "replace-boards-2-and-7"},
      {"examples/replace-pump", "replace-pump-27"},      {"examples/replace-pump", "replace-pump-27-by-task"},
      {"examples/change-filter", "change-bfe-3"},        {"examples/change-filter", "change-bfe-3-by-task"},
      {"examples/swap-oru", "swap-mbsu-1"},              {"examples/swap-oru", "swap-mbsu-1-by-task"}};
  int accepted = 0;
  for (const auto& [example, problem] : problems) {
    for (const auto& [file, agent] : agents) {
      auto t = translate_shipped(example, problem, file, agent);
      if (!t->result.accepted) continue;
      ++accepted;
      EXPECT_EQ(Checker(*t).run(), "") << problem << " for " << agent;
    }
  }
  EXPECT_GT(accepted, 20);
}

// A random world around a mounted arm and its oracle: the text, with the arm `arm-x` of random
// reach mounted at a random point, and the points every one of which it must reach from its
// shoulder for the translation to be accepted.
struct MountedWorld {
  std::string text;
  double reach = 0;
  P3 shoulder{};
  std::vector<P3> points;
  [[nodiscard]] bool all_in_reach() const {
    return std::all_of(points.begin(), points.end(), [&](const P3& p) { return dist(p, shoulder) <= reach; });
  }
};

// The imports and `arm-x`: one arm, a parallel gripper, mounted at `base`, performing `can`.
std::string arm_x(double reach, const P3& base, double heading, double up, const std::string& can) {
  return fmt::format(R"(import "stdlib/objects"
import "stdlib/agents"
agent arm-x : one-arm-robot, fixed-base, parallel-gripper {{
  payload = 5 kg   reach = {} m   force = 50 N   guarded-force = 5 N   torque = 5 Nm
  base = ({} m, {} m, {} m)   heading = {} deg   shoulder-height = {} m
  can {{ {} }}
}}
)",
                     reach, base[0], base[1], base[2], heading, up, can);
}

// Objects at random points, each to be carried to a random place, the mount, its heading and
// the reach random too. Accepted means the checker finds nothing; rejected for reach means some
// position really is out of reach.
MountedWorld random_world(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> coord(-1.5, 1.5), r(0.4, 1.6), h(0, 360), sh(0, 0.8);
  MountedWorld w;
  w.reach = r(rng);
  const P3 base{coord(rng), coord(rng), 0.5 * coord(rng)};
  const double up = sh(rng);
  const P3& shoulder = w.shoulder = {base[0], base[1], base[2] + up};
  std::string& text = w.text = arm_x(w.reach, base, h(rng), up, "grasp, release, carry-to");
  std::vector<P3>& points = w.points;
  std::string calls, links;
  for (int i = 0; i < n; ++i) {
    const P3 from{shoulder[0] + coord(rng) * 0.8, shoulder[1] + coord(rng) * 0.8, shoulder[2] + coord(rng) * 0.5};
    const P3 to{shoulder[0] + coord(rng) * 0.8, shoulder[1] + coord(rng) * 0.8, shoulder[2] + coord(rng) * 0.5};
    points.push_back(from);
    points.push_back(to);
    text += fmt::format("object from-{0} : location {{ coordinates = ({1} m, {2} m, {3} m) }}\n"
                        "object to-{0} : location {{ coordinates = ({4} m, {5} m, {6} m) }}\n"
                        "object w-{0} : physical-object {{ location = from-{0}   coordinates = ({1} m, {2} m, {3} m)   "
                        "mass = 0.1 kg   grip-width = 20 mm }}\n",
                        i, from[0], from[1], from[2], to[0], to[1], to[2]);
    calls += fmt::format("  take-{0} : grasp(w-{0})\n  carry-{0} : carry-to(w-{0}, to-{0})\n  drop-{0} : release(w-{0})\n", i);
    links += fmt::format("  take-{0} [<, m] carry-{0}   carry-{0} [<, m] drop-{0}\n", i);
    if (i > 0) links += fmt::format("  drop-{} [<, m] take-{}\n", i - 1, i);
  }
  text += "task tidy() {\n" + calls + links + "}\nproblem tidy-up { perform tidy() }\n";
  return w;
}

TEST(GeometryCheck, RandomWorldsAroundAMountedArmAreAcceptedExactlyWhenEveryPositionIsInReach) {
  std::mt19937 rng(14);
  int accepted = 0, rejected = 0;
  for (int round = 0; round < 40; ++round) {
    const MountedWorld w = random_world(rng, 1 + round % 3);
    const std::string& text = w.text;
    auto t = translate_text(text, "tidy-up", "arm-x");
    EXPECT_EQ(t->result.accepted, w.all_in_reach()) << text << t->reasons();
    if (t->result.accepted) {
      ++accepted;
      EXPECT_EQ(Checker(*t).run(), "") << text;
    } else {
      ++rejected;
      EXPECT_TRUE(t->says("farther than its reach")) << t->reasons();
    }
  }
  EXPECT_GT(accepted, 3);
  EXPECT_GT(rejected, 3);
}

// A random world for a one-armed mounted arm: a lid held while a knob is turned, which one hand
// can do only by setting the lid down at its stowage and taking it up again; the mount, the reach
// and every point random. Accepted exactly when the lid, its place, the knob and the stowage are
// all within reach of the shoulder; a stowage out of reach leaves the hand full.
MountedWorld random_set_down_world(std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(-1, 1), r(0.5, 1.2), h(0, 360);
  MountedWorld w;
  w.reach = r(rng);
  const P3 base{coord(rng), coord(rng), 0};
  w.shoulder = {base[0], base[1], 0.5};
  w.text = arm_x(w.reach, base, h(rng), 0.5, "grasp, release, carry-to, rotate-cw");
  auto near = [&] { return P3{w.shoulder[0] + coord(rng) * 0.9, w.shoulder[1] + coord(rng) * 0.9, w.shoulder[2] + coord(rng) * 0.4}; };
  const P3 bench = near(), knob = near(), tray = near();
  w.points = {bench, knob, tray};
  auto point = [](const P3& p) { return fmt::format("({} m, {} m, {} m)", p[0], p[1], p[2]); };
  w.text += testing::lid_and_knob(point(bench), point(knob), point(tray));
  return w;
}

TEST(GeometryCheck, RandomWorldsForAOneArmedArmSettingALidDownAreAcceptedExactlyWhenTheStowageIsInReach) {
  std::mt19937 rng(1415);
  int accepted = 0, for_stowage = 0;
  for (int round = 0; round < 60; ++round) {
    const MountedWorld w = random_set_down_world(rng);
    const std::string& text = w.text;
    auto t = translate_text(text, "lid-and-knob", "arm-x");
    EXPECT_EQ(t->result.accepted, w.all_in_reach()) << text << t->reasons();
    if (t->result.accepted) {
      ++accepted;
      EXPECT_EQ(Checker(*t).run(), "") << text;
      EXPECT_EQ(t->result.stages.size(), 7U) << text;  // grasp, set down (2), turn, take up (2), release
    } else if (dist(w.points[0], w.shoulder) <= w.reach && dist(w.points[1], w.shoulder) <= w.reach) {
      // Only the stowage is out of reach: the hand is still full when the knob is turned.
      ++for_stowage;
      EXPECT_TRUE(t->says("self.holding = nil fails")) << text << t->reasons();
    }
  }
  EXPECT_GT(accepted, 5);
  EXPECT_GT(for_stowage, 3);
}

// A random world for a mobile two-armed agent of random reach: unrelated turns of objects at
// random places, which it may do two at once only within its reach of each other.
std::string random_mobile_world(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> coord(0, 2), r(0.3, 2.5);  // at least reach-needed
  std::string text = fmt::format(R"(import "stdlib/objects"
import "stdlib/agents"
agent hands-x : two-arm-robot, end-effector {{
  payload = 5 kg   reach = {} m   force = 50 N   guarded-force = 5 N   torque = 5 Nm
  min-grip = 1 mm   max-grip = 100 mm
  can {{ rotate-cw, move-to }}
}}
)",
                                 r(rng));
  std::string calls;
  for (int i = 0; i < n; ++i) {
    text += fmt::format("object at-{0} : location {{ coordinates = ({1} m, {2} m, {3} m) }}\n"
                        "object k-{0} : physical-object {{ location = at-{0}   mass = 0.1 kg   grip-width = 20 mm }}\n",
                        i, coord(rng), coord(rng), coord(rng));
    calls += fmt::format("  turn-{0} : rotate-cw(k-{0}, 90 deg)\n", i);
  }
  return text + "task turns() {\n" + calls + "}\nproblem turn-all { perform turns() }\n";
}

TEST(GeometryCheck, RandomWorldsForAMobileTwoArmedAgentKeepBothHandsWithinItsReach) {
  std::mt19937 rng(1414);
  int paired = 0;
  for (int round = 0; round < 30; ++round) {
    const std::string text = random_mobile_world(rng, 2 + round % 4);
    auto t = translate_text(text, "turn-all", "hands-x");
    ASSERT_TRUE(t->result.accepted) << text << t->reasons();  // one at a time always works
    EXPECT_EQ(Checker(*t).run(), "") << text;
    for (const auto& stage : t->result.stages) paired += stage.size() > 1 ? 1 : 0;
  }
  EXPECT_GT(paired, 5);  // the agent did use both hands where it could
}

// A random world for a two-armed mobile agent: it holds a door open at one place with one hand
// and, with the other, carries objects between random places. Accepted exactly when every place
// it must go to is within its reach of the door; then the checker finds nothing, and the agent
// got a move before every step away from where it was.
std::string random_hold_world(std::mt19937& rng, int n, double& reach, std::vector<P3>& places, P3& door) {
  std::uniform_real_distribution<double> coord(0, 1.2), r(0.4, 1.2);
  reach = r(rng);
  door = {coord(rng), coord(rng), coord(rng)};
  std::string text = fmt::format(R"(import "stdlib/objects"
import "stdlib/agents"
agent hands-x : two-arm-robot, end-effector {{
  payload = 5 kg   reach = {} m   force = 50 N   guarded-force = 5 N   torque = 5 Nm
  min-grip = 1 mm   max-grip = 100 mm
  can {{ grasp, release, carry-to, move-to }}
}}
object door-site : location {{ coordinates = ({} m, {} m, {} m) }}
object door : physical-object {{ location = door-site   mass = 0.3 kg   grip-width = 20 mm }}
)",
                                 reach, door[0], door[1], door[2]);
  std::string calls = "  hold : grasp(door)\n", links;
  std::string last = "hold";
  places.clear();
  for (int i = 0; i < n; ++i) {
    const P3 from{coord(rng), coord(rng), coord(rng)}, to{coord(rng), coord(rng), coord(rng)};
    places.push_back(from);
    places.push_back(to);
    text += fmt::format("object from-{0} : location {{ coordinates = ({1} m, {2} m, {3} m) }}\n"
                        "object to-{0} : location {{ coordinates = ({4} m, {5} m, {6} m) }}\n"
                        "object w-{0} : physical-object {{ location = from-{0}   mass = 0.1 kg   grip-width = 20 mm }}\n",
                        i, from[0], from[1], from[2], to[0], to[1], to[2]);
    calls += fmt::format("  take-{0} : grasp(w-{0})\n  carry-{0} : carry-to(w-{0}, to-{0})\n  drop-{0} : release(w-{0})\n", i);
    links += fmt::format("  {1} [<, m] take-{0}   take-{0} [<, m] carry-{0}   carry-{0} [<, m] drop-{0}\n", i, last);
    last = fmt::format("drop-{}", i);
  }
  calls += "  let-go : release(door)\n";
  links += fmt::format("  {} [<, m] let-go\n", last);
  return text + "task chores() {\n" + calls + links + "}\nproblem do-chores { perform chores() }\n";
}

TEST(GeometryCheck, RandomWorldsForAMobileAgentHoldingADoorAreAcceptedExactlyWhenEveryPlaceIsWithinReachOfIt) {
  std::mt19937 rng(7);
  int accepted = 0, rejected = 0, moves = 0;
  for (int round = 0; round < 40; ++round) {
    double reach = 0;
    std::vector<P3> places;
    P3 door{};
    const std::string text = random_hold_world(rng, 1 + round % 3, reach, places, door);
    auto t = translate_text(text, "do-chores", "hands-x");
    bool near = true;
    for (const P3& p : places) near = near && dist(p, door) <= reach;
    EXPECT_EQ(t->result.accepted, near) << text << t->reasons();
    if (t->result.accepted) {
      ++accepted;
      EXPECT_EQ(Checker(*t).run(), "") << text;
      moves += static_cast<int>(t->result.plan.steps.size() - t->planned.plan.steps.size());
    } else {
      ++rejected;
      EXPECT_TRUE(t->says("holds door at door-site")) << t->reasons();
    }
  }
  EXPECT_GT(accepted, 3);
  EXPECT_GT(rejected, 3);
  EXPECT_GT(moves, 3);  // places within reach of the door but not of each other need a move
}

// The checker is not blind to a mobile agent away from its work: the schedule with its inserted
// move taken out breaks the rule it checks.
TEST(GeometryCheck, TheCheckerFindsAStepAwayFromTheAgentWhenTheMoveIsTakenOut) {
  const std::string text = R"(import "stdlib/objects"
import "agents/crew"
object site-a : location { coordinates = (0 m, 0 m, 1 m) }
object site-b : location { coordinates = (2 m, 0 m, 1 m) }
object knob-a : physical-object { location = site-a   mass = 0.1 kg   grip-width = 20 mm }
object knob-b : physical-object { location = site-b   mass = 0.1 kg   grip-width = 20 mm }
task turns() { a : rotate-cw(knob-a, 90 deg)  b : rotate-cw(knob-b, 90 deg)  a [<, m] b }
problem turn-both { perform turns() }
)";
  auto t = translate_text(text, "turn-both", "crew-novice");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  ASSERT_EQ(t->result.stages.size(), 3U);
  EXPECT_EQ(Checker(*t).run(), "");
  t->result.stages.erase(t->result.stages.begin() + 1);
  t->result.writes.erase(t->result.writes.begin() + 1);
  EXPECT_EQ(Checker(*t).run(), "stage 1: the object of rotate-cw-2 is at site-b, 2.000 m from the agent at site-a, reach 0.700 m\n");
}

}  // namespace
}  // namespace aip::translate
