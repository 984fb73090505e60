// Plan translation: binding, physical and functional validation, and the agent-dependent network
// by the endpoint and the closure method.
#include "aip/translate/translate.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <deque>
#include <map>
#include <optional>
#include <set>
#include <unordered_map>

#include <fmt/format.h>

#include "aip/temporal/path_consistency.hpp"

namespace aip::translate {

using planner::ConstId;
using planner::Fluent;
using planner::Symbol;
using planner::Term;
using temporal::Base;
using temporal::NodeId;
using temporal::Relation;

std::string_view to_string(Method m) { return m == Method::closure ? "closure" : "endpoint"; }

namespace {

constexpr Relation before_or_meets() { return Relation(Base::before) | Base::meets; }
constexpr Relation after_or_met() { return Relation(Base::after) | Base::met_by; }
constexpr Relation overlapping() { return ~(before_or_meets() | after_or_met()); }

}  // namespace

Relation span_relation(std::pair<int, int> a, std::pair<int, int> b) {
  if (a.second < b.first) return before_or_meets();
  if (b.second < a.first) return after_or_met();
  // They share a stage. Compare the starts and the ends; within one stage either may be first.
  auto cmp = [](int x, int y) {
    std::array<bool, 3> out{x < y, x == y, x > y};  // <, =, >
    if (x == y) out = {true, true, true};
    return out;
  };
  const auto s = cmp(a.first, b.first), e = cmp(a.second, b.second);
  // Overlapping intervals by (start, end) comparison: rows start <, =, >; columns end <, =, >.
  constexpr std::array<std::array<Base, 3>, 3> table{{{Base::overlaps, Base::finished_by, Base::contains},
                                                      {Base::starts, Base::equal, Base::started_by},
                                                      {Base::during, Base::finishes, Base::overlapped_by}}};
  Relation out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      if (s[static_cast<std::size_t>(i)] && e[static_cast<std::size_t>(j)]) out = out | table[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
    }
  }
  return out;
}

namespace {

using Clock = std::chrono::steady_clock;

// ------------------------------------------------------------------------------------------------
// The world as a translation simulates it: the initial state and the writes of the steps done.

struct Write {
  ConstId value = 0;
  int writer = -1;  ///< the plan step whose effect it is
};

class Overlay {
 public:
  explicit Overlay(const planner::State& base) : base_(&base) {}
  [[nodiscard]] std::optional<ConstId> get(const Fluent& f) const {
    if (auto it = writes_.find(f); it != writes_.end()) return it->second.value;
    return base_->get(f);
  }
  [[nodiscard]] int writer(const Fluent& f) const {
    auto it = writes_.find(f);
    return it == writes_.end() ? -1 : it->second.writer;
  }
  /// Sets `f`; with a journal, the old write is kept for undo.
  void set(const Fluent& f, Write w, std::vector<std::pair<Fluent, std::optional<Write>>>* journal) {
    auto it = writes_.find(f);
    if (journal) journal->emplace_back(f, it == writes_.end() ? std::nullopt : std::optional<Write>(it->second));
    if (it == writes_.end()) writes_.emplace(f, w);
    else it->second = w;
  }
  void undo(std::vector<std::pair<Fluent, std::optional<Write>>>& journal, std::size_t mark) {
    while (journal.size() > mark) {
      auto& [f, old] = journal.back();
      if (old) writes_[f] = *old;
      else writes_.erase(f);
      journal.pop_back();
    }
  }

 private:
  const planner::State* base_;
  std::unordered_map<Fluent, Write, planner::FluentHash> writes_;
};

// A path of an agent constraint with its root resolved for one step: `self.holding`,
// `O?.location` with O? the step's object, a value.
struct RootedPath {
  std::optional<ConstId> root;  ///< nullopt: a variable the step does not bind
  std::vector<Symbol> attrs;
  const model::Path* path = nullptr;
  bool per_arm = false;  ///< starts at the agent with a property each arm has its own of
};

// One of the agent's functional conditions or effects on one step.
struct AgentRule {
  const model::Condition* condition = nullptr;
  RootedPath lhs, rhs;
};

// Everything the simulation needs of one plan step.
struct StepModel {
  std::vector<planner::GroundCondition> conditions;  ///< the plan's, at its start
  std::vector<std::pair<Fluent, ConstId>> effects;  ///< the plan's, at its end
  std::vector<AgentRule> agent_conditions;          ///< the agent's functional preconditions
  std::vector<AgentRule> agent_effects;
  std::string call;
  int hands = 1;  ///< arms it occupies: its object's hands-needed
  /// It writes state of the whole agent (`self.location`): it moves the agent, so nothing else
  /// can be done during it.
  bool moves_agent = false;
};

// A failed attempt to extend an ordering: what failed, for the rejection.
struct Failure {
  Rejection::Kind kind = Rejection::Kind::functional;
  int step = -1, other = -1;
  std::string message;
  const model::Condition* condition = nullptr;
  bool reason = true;  ///< false: a stage the search should not have built, no reason to give

  static Failure not_ready(int step = -1) { return {Rejection::Kind::functional, step, -1, {}, nullptr, false}; }
};

// ------------------------------------------------------------------------------------------------
// The shared machinery: what an ordering must satisfy, and its state as it is built.

struct Progress {
  explicit Progress(const planner::State& base) : world(base) {}
  std::vector<char> scheduled;             ///< per primitive index
  std::vector<int> pending;                ///< per primitive index: unscheduled steps that cannot follow it
  std::vector<int> remaining;              ///< per plan step: unscheduled primitives under it
  std::vector<std::pair<int, int>> span;   ///< per plan step
  std::vector<std::vector<int>> arms;      ///< per primitive index: the arms it is done with
  std::map<ConstId, int> last_arm;         ///< per object: the arm that last worked on it
  Overlay world;
  Ordering stages;
  std::size_t done = 0;
};

class Translator {
 public:
  Translator(planner::Domain& d, const planner::World& w, AgentPlan& out, const TranslateOptions& o)
      : d_(d), w_(w), out_(out), options_(o), plan_(out.plan) {}

  void run() {
    const auto start = Clock::now();
    const model::Instance& agent = *out_.agent;
    out_.arm.assign(plan_.steps.size(), -1);
    out_.arms.assign(plan_.steps.size(), {});
    out_.span.assign(plan_.steps.size(), {-1, -1});
    bind();
    if (!out_.rejections.empty()) return finish(start);
    for (Rejection& r : physical_rejections(d_, w_, plan_, agent)) out_.rejections.push_back(std::move(r));
    if (!out_.rejections.empty()) return finish(start);
    model_steps();
    out_.network = plan_.network;
    if (options_.method == Method::endpoint) {
      endpoint_sets();
      if (prune_for_capacity() && propagate()) depth_first();
    } else {
      if (relate_primitives() && propagate()) breadth_first();
    }
    finish(start);
  }

 private:
  // ----------------------------------------------------------------------------------------------
  // Binding

  // Every variable's object. A class the plan left free is bound again here: to the first object
  // (in the world's order) its restriction and separations allow and the agent can handle, the
  // others named as alternatives.
  void bind() {
    const std::size_t n = plan_.vars.vars.size();
    std::map<planner::VarId, ConstId> chosen;
    auto restriction = [&](planner::VarId v) { return plan_.vars.vars[v].restriction; };
    for (planner::VarId v = 0; v < n && v < plan_.classes.size(); ++v) {
      const Term c = plan_.classes[v];
      if (!c.is_var() || chosen.count(c.id)) continue;
      std::vector<ConstId> fits;
      for (const model::Instance* x : w_.objects) {
        if (fits.size() >= options_.limits.max_candidates) break;
        const model::Characteristic* r = restriction(c.id);
        if (r && !x->has(r)) continue;
        const ConstId k = d_.constants.object(x);
        const bool apart = std::all_of(plan_.distinct.begin(), plan_.distinct.end(), [&](const auto& p) {
          const Term other = p.first == c ? p.second : p.second == c ? p.first : Term::var(c.id);
          if (other == Term::var(c.id)) return true;
          if (!other.is_var()) return other.id != k;
          auto it = chosen.find(other.id);
          return it == chosen.end() || it->second != k;
        });
        if (apart) fits.push_back(k);
      }
      if (fits.empty()) {
        Rejection r;
        r.kind = Rejection::Kind::binding;
        r.message = fmt::format("no object of the world can be {}", plan_.vars.vars[c.id].name);
        out_.rejections.push_back(std::move(r));
        return;
      }
      // The first that the agent can handle: physical validation of the plan with it.
      std::size_t pick = 0;
      for (std::size_t i = 0; i < fits.size(); ++i) {
        set_class(c.id, fits[i]);
        if (physical_rejections(d_, w_, plan_, *out_.agent).empty()) {
          pick = i;
          break;
        }
      }
      set_class(c.id, fits[pick]);
      chosen[c.id] = fits[pick];
      Binding b;
      b.var = c.id;
      b.name = plan_.vars.vars[c.id].name;
      b.value = fits[pick];
      b.free = true;
      for (std::size_t i = 0; i < fits.size(); ++i) {
        if (i != pick) b.alternatives.push_back(fits[i]);
      }
      out_.bindings.push_back(std::move(b));
    }
    // The variables the plan bound, in their order.
    for (planner::VarId v = 0; v < n && v < plan_.values.size(); ++v) {
      const Term c = v < plan_.classes.size() ? plan_.classes[v] : plan_.values[v];
      if (c.is_var() || plan_.vars.vars[v].derived) continue;
      if (plan_.values[v].is_var() || d_.constants.value(plan_.values[v].id).kind != model::Value::Kind::object) continue;
      Binding b;
      b.var = v;
      b.name = plan_.vars.vars[v].name;
      b.value = plan_.values[v].id;
      out_.bindings.push_back(std::move(b));
    }
  }

  void set_class(planner::VarId rep, ConstId value) {
    for (std::size_t v = 0; v < plan_.classes.size() && v < plan_.values.size(); ++v) {
      if (plan_.classes[v] == Term::var(rep)) plan_.values[v] = Term::constant(value);
    }
  }

  // ----------------------------------------------------------------------------------------------
  // The steps as the simulation sees them

  void model_steps() {
    const model::Instance& agent = *out_.agent;
    const std::set<std::string> written = written_attributes(d_.model);
    const planner::GroundPlan g = planner::ground(d_, plan_, &goals_);
    steps_.resize(plan_.steps.size());
    const ConstId self = d_.constants.object(&agent);
    out_.capacity = capacity(agent);
    // Each arm has its own copy of the state its characteristic declares (what it holds); the
    // rest of the agent's state (where it is) is the agent's.
    if (out_.capacity > 1) {
      const auto& arm_kinds = d_.declaring("arms");  // the characteristics that declare `arms`
      for (const model::Property* q : agent.properties) {
        if (written.count(q->name) && std::find(arm_kinds.begin(), arm_kinds.end(), q->declared_in) != arm_kinds.end()) {
          per_arm_.insert(d_.symbols.intern(q->name));
        }
      }
    }
    for (int a = 0; a < out_.capacity; ++a) {
      model::Value v;
      v.kind = model::Value::Kind::quantity;
      v.quantity.si = a;
      arm_consts_.push_back(d_.constants.intern(v));
    }
    const Symbol hands_needed = d_.symbols.intern("hands-needed");
    location_ = d_.symbols.intern("location");
    if (auto r = agent.values.find("reach"); r != agent.values.end() && r->second.kind == model::Value::Kind::quantity) {
      reach_ = r->second.quantity.si;
    }
    for (std::size_t i = 2; i < plan_.steps.size(); ++i) {
      const planner::PlanStep& s = plan_.steps[i];
      StepModel& m = steps_[i];
      m.conditions = g.steps[i].conditions;
      m.effects = g.steps[i].effects;
      m.call = planner::call_text(d_, plan_, s);
      if (!s.primitive) continue;
      primitives_.push_back(static_cast<int>(i));
      std::vector<Term> args;
      for (const Term& t : s.args) args.push_back(t.is_var() && t.id < plan_.values.size() ? plan_.values[t.id] : t);
      if (!args.empty() && !args[0].is_var()) {
        if (auto h = w_.initial.get(Fluent{hands_needed, {args[0]}})) {
          const model::Value& hv = d_.constants.value(*h);
          if (hv.kind == model::Value::Kind::quantity) m.hands = std::clamp(static_cast<int>(hv.quantity.si), 1, out_.capacity);
        }
      }
      for (const model::Characteristic* c : agent.linearization) {
        for (const model::Constraint& k : c->constraints) {
          if (k.primitive != s.primitive) continue;
          std::map<std::string, ConstId> names;
          for (std::size_t p = 0; p < k.params.size() && p < args.size(); ++p) {
            if (!args[p].is_var()) names[k.params[p]] = args[p].id;
          }
          auto rooted = [&](const model::Path& p) {
            RootedPath r;
            r.path = &p;
            for (const std::string& a : p.attrs) r.attrs.push_back(d_.symbols.intern(a));
            r.per_arm = p.root.kind == model::Term::Kind::self && !r.attrs.empty() && per_arm_.count(r.attrs[0]) > 0;
            switch (p.root.kind) {
              case model::Term::Kind::self: r.root = self; break;
              case model::Term::Kind::object: r.root = d_.constants.object(p.root.object); break;
              case model::Term::Kind::value: r.root = d_.constants.intern(p.root.value); break;
              case model::Term::Kind::variable:
                if (auto it = names.find(p.root.variable); it != names.end()) r.root = it->second;
                break;
            }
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
    }
    // Subtasks by parent (index parent + 1: the top steps first), and ancestors, nearest first.
    children_.assign(plan_.steps.size() + 1, {});
    for (std::size_t i = 2; i < plan_.steps.size(); ++i) children_[static_cast<std::size_t>(plan_.steps[i].parent + 1)].push_back(static_cast<int>(i));
    ancestors_.resize(plan_.steps.size());
    for (std::size_t i = 2; i < plan_.steps.size(); ++i) {
      for (int p = plan_.steps[i].parent, guard = 0; p >= 0 && guard < 100'000; p = plan_.steps[static_cast<std::size_t>(p)].parent, ++guard) {
        ancestors_[i].push_back(p);
      }
    }
  }

  int capacity(const model::Instance& agent) const {
    auto it = agent.values.find("arms");
    if (it == agent.values.end() || it->second.kind != model::Value::Kind::quantity) return 1;
    return std::max(1, static_cast<int>(it->second.quantity.si));
  }

  bool related(int x, int y) const {
    const auto& ax = ancestors_[static_cast<std::size_t>(x)];
    const auto& ay = ancestors_[static_cast<std::size_t>(y)];
    return std::find(ax.begin(), ax.end(), y) != ax.end() || std::find(ay.begin(), ay.end(), x) != ay.end();
  }

  Relation rel(int x, int y) const { return out_.network.get(static_cast<NodeId>(x), static_cast<NodeId>(y)); }

  // ----------------------------------------------------------------------------------------------
  // The agent-dependent network

  // The parents (-1: the top), deepest first: the order in which the paper's method works up
  // from the level above the primitives.
  std::vector<int> levels() const {
    std::vector<int> out;
    for (std::size_t i = 0; i < children_.size(); ++i) {
      if (!children_[i].empty()) out.push_back(static_cast<int>(i) - 1);
    }
    auto depth = [&](int t) { return t < 0 ? 0 : ancestors_[static_cast<std::size_t>(t)].size() + 1; };
    std::stable_sort(out.begin(), out.end(), [&](int a, int b) { return depth(a) > depth(b); });
    return out;
  }

  const std::vector<int>& children(int parent) const { return children_[static_cast<std::size_t>(parent + 1)]; }

  // begin- and end-sets, from the primitives up: the subtasks that can start (finish) a task and,
  // for a higher-level subtask, its own sets.
  void endpoint_sets() {
    const std::size_t n = plan_.steps.size();
    out_.begin_set.assign(n, {});
    out_.end_set.assign(n, {});
    const Relation starts = Relation(Base::starts) | Base::equal, finishes = Relation(Base::finishes) | Base::equal;
    for (int parent : levels()) {
      if (parent < 0) continue;
      const auto t = static_cast<std::size_t>(parent);
      for (int child : children(parent)) {
        const auto c = static_cast<std::size_t>(child);
        const Relation r = rel(child, parent);
        auto add = [&](std::vector<int>& into, const std::vector<int>& from) {
          if (plan_.steps[c].primitive) into.push_back(static_cast<int>(c));
          else into.insert(into.end(), from.begin(), from.end());
        };
        if (!(r & starts).is_empty()) add(out_.begin_set[t], out_.begin_set[c]);
        if (!(r & finishes).is_empty()) add(out_.end_set[t], out_.end_set[c]);
      }
    }
  }

  // With one arm, two steps cannot start or finish together (their first or last primitives would
  // run at once), and a primitive can overlap nothing: the relations between siblings that say so
  // are pruned, level by level from the primitives up, and a relation left empty rejects the agent.
  bool prune_for_capacity() {
    if (out_.capacity > 1) return true;
    const Relation together = Relation(Base::starts) | Base::started_by | Base::finishes | Base::finished_by | Base::equal;
    const Relation within = Relation(Base::during);
    for (int parent : levels()) {
      const std::vector<int>& kids = children(parent);
      for (std::size_t i = 0; i < kids.size(); ++i) {
        for (std::size_t j = i + 1; j < kids.size(); ++j) {
          const int x = kids[i], y = kids[j];
          const bool px = plan_.steps[static_cast<std::size_t>(x)].primitive != nullptr;
          const bool py = plan_.steps[static_cast<std::size_t>(y)].primitive != nullptr;
          Relation keep = ~together;
          if (px && py) keep = before_or_meets() | after_or_met();
          else if (px) keep = before_or_meets() | after_or_met() | within;
          else if (py) keep = before_or_meets() | after_or_met() | within.converse();
          if (!narrow(x, y, keep)) return false;
        }
      }
    }
    return true;
  }

  // Closure: every primitive related to every other (the plan's network relates them across the
  // hierarchy already, closed by path consistency); with one arm, none of them may overlap.
  bool relate_primitives() {
    if (out_.capacity > 1) return true;
    const Relation apart = before_or_meets() | after_or_met();
    for (std::size_t a = 0; a < primitives_.size(); ++a) {
      for (std::size_t b = a + 1; b < primitives_.size(); ++b) {
        const int x = primitives_[a], y = primitives_[b];
        if (!narrow(x, y, apart)) return false;
      }
    }
    return true;
  }

  // Narrows the relation of x to y to `keep` for a one-armed agent; false (and the agent
  // rejected) if nothing is left.
  bool narrow(int x, int y, Relation keep) {
    const Relation was = rel(x, y), now = was & keep;
    if (now == was) return true;
    out_.network.set(static_cast<NodeId>(x), static_cast<NodeId>(y), now);
    changed_.emplace_back(static_cast<NodeId>(x), static_cast<NodeId>(y));
    out_.pruned.push_back({x, y, was, now, fmt::format("{} has one arm", out_.agent->name)});
    if (!now.is_empty()) return true;
    reject_simultaneity(x, y, was);
    return false;
  }

  void reject_simultaneity(int x, int y, Relation was) {
    Rejection r;
    r.kind = Rejection::Kind::simultaneity;
    r.step = x;
    r.other = y;
    r.message = fmt::format("{} has {} arm{}: the plan needs {} and {} at the same time ({} {} {})", out_.agent->name,
                            out_.capacity, out_.capacity == 1 ? "" : "s", name(x), name(y), plan_.steps[static_cast<std::size_t>(x)].name,
                            temporal::to_string(was), plan_.steps[static_cast<std::size_t>(y)].name);
    out_.rejections.push_back(std::move(r));
  }

  // Path consistency from the pruned pairs: what the pruning implies elsewhere in the plan.
  bool propagate() {
    if (changed_.empty()) return true;
    temporal::PathConsistency pc;
    const temporal::PcOutcome o = pc.propagate(out_.network, changed_);
    if (o.consistent) return true;
    const int x = static_cast<int>(o.empty_edge.first), y = static_cast<int>(o.empty_edge.second);
    reject_simultaneity(x, y, plan_.network.get(o.empty_edge.first, o.empty_edge.second));
    return false;
  }

  std::string name(int s) const {
    const planner::PlanStep& st = plan_.steps[static_cast<std::size_t>(s)];
    return fmt::format("{} {}", st.name, steps_[static_cast<std::size_t>(s)].call);
  }

  // ----------------------------------------------------------------------------------------------
  // Orderings

  Progress start_progress() const {
    Progress p(w_.initial);
    const std::size_t n = primitives_.size();
    p.scheduled.assign(n, 0);
    p.pending.assign(n, 0);
    p.remaining.assign(plan_.steps.size(), 0);
    p.span.assign(plan_.steps.size(), {-1, -1});
    p.arms.assign(n, {});
    for (std::size_t a = 0; a < n; ++a) {
      p.pending[a] = static_cast<int>(blockers_[a].size());
      for (int t : ancestors_[static_cast<std::size_t>(primitives_[a])]) ++p.remaining[static_cast<std::size_t>(t)];
    }
    return p;
  }

  // True if `y` cannot be in a later stage than `x`.
  bool cannot_follow(int x, int y) const { return (rel(x, y) & before_or_meets()).is_empty(); }

  void precompute() {
    const std::size_t n = primitives_.size();
    blocks_.assign(n, {});
    blockers_.assign(n, {});
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = 0; b < n; ++b) {
        if (a == b || !cannot_follow(primitives_[a], primitives_[b])) continue;
        blocks_[b].push_back(static_cast<int>(a));
        blockers_[a].push_back(static_cast<int>(b));
      }
    }
    // The constraints between steps that primitives' stages do not settle by themselves: those
    // with a higher-level step on one side.
    constraints_.assign(plan_.steps.size(), {});
    for (std::size_t x = 2; x < plan_.steps.size(); ++x) {
      for (std::size_t y = x + 1; y < plan_.steps.size(); ++y) {
        if (plan_.steps[x].primitive && plan_.steps[y].primitive) continue;
        if (rel(static_cast<int>(x), static_cast<int>(y)).is_universal() || related(static_cast<int>(x), static_cast<int>(y))) continue;
        constraints_[x].push_back(static_cast<int>(y));
        constraints_[y].push_back(static_cast<int>(x));
      }
    }
  }

  // The primitives that may be in the next stage: those whose steps that cannot follow them are
  // done, or few enough to share the stage with them.
  std::vector<int> available(const Progress& p) const {
    std::vector<int> out;
    for (std::size_t a = 0; a < primitives_.size(); ++a) {
      if (!p.scheduled[a] && p.pending[a] < out_.capacity) out.push_back(static_cast<int>(a));
    }
    return out;
  }

  // The unscheduled primitives that cannot follow `a`: they must share its stage.
  std::vector<int> partners(const Progress& p, int a) const {
    std::vector<int> out;
    if (p.pending[static_cast<std::size_t>(a)] == 0) return out;
    for (int b : blockers_[static_cast<std::size_t>(a)]) {
      if (!p.scheduled[static_cast<std::size_t>(b)]) out.push_back(b);
    }
    return out;
  }

  // Whether `stage` (primitive indices) can be the next stage; nullopt if it can. `arms` receives
  // the arms each of its steps is done with.
  std::optional<Failure> check_stage(const Progress& p, const std::vector<int>& stage,
                                     std::vector<std::vector<int>>* arms = nullptr) const {
    int hands = 0;
    for (int a : stage) hands += steps_[static_cast<std::size_t>(primitives_[static_cast<std::size_t>(a)])].hands;
    if (hands > out_.capacity) return Failure::not_ready();
    for (int a : stage) {
      int inside = 0;
      for (int b : stage) {
        if (b != a && cannot_follow(primitives_[static_cast<std::size_t>(a)], primitives_[static_cast<std::size_t>(b)])) ++inside;
      }
      if (p.scheduled[static_cast<std::size_t>(a)] || p.pending[static_cast<std::size_t>(a)] != inside) {
        return Failure::not_ready(primitives_[static_cast<std::size_t>(a)]);
      }
      for (int b : stage) {
        if (b <= a) continue;
        const int x = primitives_[static_cast<std::size_t>(a)], y = primitives_[static_cast<std::size_t>(b)];
        if ((rel(x, y) & overlapping()).is_empty()) {
          return Failure{Rejection::Kind::simultaneity, x, y, fmt::format("{} and {} cannot be done at the same time", name(x), name(y)), nullptr};
        }
        // The agent is in one place: while it moves, its other hand cannot work where it was
        // or where it goes.
        for (const auto& [mover, other] : {std::pair{x, y}, std::pair{y, x}}) {
          if (steps_[static_cast<std::size_t>(mover)].moves_agent) {
            return Failure{Rejection::Kind::simultaneity, mover, other,
                           fmt::format("{} moves {}, so {} cannot be done at the same time", name(mover), out_.agent->name, name(other)),
                           nullptr};
          }
        }
        // ... and works in one place: steps on objects at places farther apart than its reach
        // are not done at once.
        const std::optional<ConstId> at_x = place_of(p, x), at_y = place_of(p, y);
        if (at_x && at_y && !within_reach(*at_x, *at_y)) {
          return Failure{Rejection::Kind::simultaneity, x, y,
                         fmt::format("{} works at {} and {} at {}, farther apart than {} reaches, so they cannot be done at the same time",
                                     name(x), value_text(at_x), name(y), value_text(at_y), out_.agent->name),
                         nullptr};
        }
      }
    }
    // The world: every condition holds as the stage starts, on arms of its own for each step.
    std::vector<std::vector<int>> chosen;
    std::vector<bool> busy(static_cast<std::size_t>(out_.capacity), false);
    for (int a : stage) {
      const int x = primitives_[static_cast<std::size_t>(a)];
      for (int t : ancestors_[static_cast<std::size_t>(x)]) {
        if (p.span[static_cast<std::size_t>(t)].first >= 0) continue;  // started already
        if (auto f = conditions_hold(p.world, t, nullptr, -1)) return f;
      }
      std::vector<int> mine;
      std::optional<Failure> first;
      for (int arm : arm_preference(p, x)) {
        if (busy[static_cast<std::size_t>(arm)]) continue;
        if (auto f = conditions_hold(p.world, x, nullptr, arm)) {
          if (!first) first = f;
          continue;
        }
        mine.push_back(arm);
        busy[static_cast<std::size_t>(arm)] = true;
        if (static_cast<int>(mine.size()) == steps_[static_cast<std::size_t>(x)].hands) break;
      }
      if (static_cast<int>(mine.size()) < steps_[static_cast<std::size_t>(x)].hands) {
        if (first && out_.capacity > 1 && !per_arm_.empty() && first->condition) first->message += " on every free arm";
        return first ? first : Failure::not_ready(x);
      }
      chosen.push_back(std::move(mine));
    }
    // No step of the stage undoes another's condition, and no two write different values to one
    // fluent.
    if (stage.size() > 1) {
      std::vector<std::vector<std::pair<Fluent, ConstId>>> writes;
      for (std::size_t i = 0; i < stage.size(); ++i) {
        writes.push_back(effects(p.world, primitives_[static_cast<std::size_t>(stage[i])], chosen[i]));
      }
      for (std::size_t i = 0; i < stage.size(); ++i) {
        for (std::size_t j = 0; j < stage.size(); ++j) {
          if (i == j) continue;
          const int x = primitives_[static_cast<std::size_t>(stage[i])], y = primitives_[static_cast<std::size_t>(stage[j])];
          for (const auto& [f, v] : writes[j]) {
            for (const auto& [g, u] : writes[i]) {
              if (i < j && f == g && u != v) {
                return Failure{Rejection::Kind::functional, x, y,
                               fmt::format("{} and {} would write {} at once", name(x), name(y), fluent_text(f)), nullptr};
              }
            }
          }
          for (int arm : chosen[i]) {
            if (auto f = conditions_hold(p.world, x, &writes[j], arm)) {
              f->other = y;
              f->message += fmt::format(", once {} is done at the same time", name(y));
              return f;
            }
          }
        }
      }
    }
    if (arms) *arms = std::move(chosen);
    return std::nullopt;
  }

  // The arms to try a step on: the one that last worked on its object first, then in order.
  std::vector<int> arm_preference(const Progress& p, int s) const {
    std::vector<int> out;
    if (const std::optional<ConstId> o = patient(s)) {
      if (auto it = p.last_arm.find(*o); it != p.last_arm.end()) out.push_back(it->second);
    }
    for (int a = 0; a < out_.capacity; ++a) {
      if (std::find(out.begin(), out.end(), a) == out.end()) out.push_back(a);
    }
    return out;
  }

  // Where step `s`'s patient is as the ordering stands: its `location`, if that is a place.
  std::optional<ConstId> place_of(const Progress& p, int s) const {
    const std::optional<ConstId> o = patient(s);
    if (!o) return std::nullopt;
    const std::optional<ConstId> at = p.world.get(Fluent{location_, {Term::constant(*o)}});
    if (!at || d_.constants.value(*at).kind != model::Value::Kind::object) return std::nullopt;
    return at;
  }

  // Whether the agent can work at places a and b at once: both hands within one arm's reach of
  // each other (the places' coordinates no farther apart than the agent's `reach`); without
  // coordinates or a reach, only at one place.
  bool within_reach(ConstId a, ConstId b) const {
    if (a == b) return true;
    auto coordinates = [&](ConstId c) -> const model::Value* {
      const model::Instance* o = d_.constants.value(c).object;
      if (!o) return nullptr;
      auto it = o->values.find("coordinates");
      return it != o->values.end() && it->second.kind == model::Value::Kind::position ? &it->second : nullptr;
    };
    const model::Value* pa = coordinates(a);
    const model::Value* pb = coordinates(b);
    if (!pa || !pb || !reach_) return false;
    double squared = 0;
    for (std::size_t i = 0; i < std::min(pa->position.size(), pb->position.size()); ++i) {
      const double dx = pa->position[i].si - pb->position[i].si;
      squared += dx * dx;
    }
    return std::sqrt(squared) <= *reach_;
  }

  std::optional<ConstId> patient(int s) const {
    const auto& args = plan_.steps[static_cast<std::size_t>(s)].args;
    if (args.empty()) return std::nullopt;
    const Term t = args[0].is_var() && args[0].id < plan_.values.size() ? plan_.values[args[0].id] : args[0];
    return t.is_var() ? std::nullopt : std::optional<ConstId>(t.id);
  }

  std::string fluent_text(const Fluent& f) const {
    std::string out;
    if (!f.args.empty() && !f.args[0].is_var()) out = model::to_string(d_.constants.value(f.args[0].id)) + ".";
    out += d_.symbols.name(f.attr);
    if (f.args.size() > 1 && !f.args[1].is_var()) out += fmt::format(" (arm {})", arm_number(f.args[1].id));
    return out;
  }

  int arm_number(ConstId c) const { return static_cast<int>(d_.constants.value(c).quantity.si) + 1; }

  std::string value_text(std::optional<ConstId> v) const { return v ? model::to_string(d_.constants.value(*v)) : "unknown"; }

  // The state with some writes on top, for conditions read while another step acts.
  struct View {
    const Overlay& base;
    const std::vector<std::pair<Fluent, ConstId>>* extra;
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

  // The fluent of hop `i` of a path from `at`: an arm's own when the path starts at the agent with
  // a per-arm property.
  Fluent hop(const RootedPath& p, std::size_t i, ConstId at, int arm) const {
    if (i == 0 && arm >= 0 && p.per_arm) return Fluent{p.attrs[0], {Term::constant(at), Term::constant(arm_const(arm))}};
    return Fluent{p.attrs[i], {Term::constant(at)}};
  }

  ConstId arm_const(int arm) const { return arm_consts_[static_cast<std::size_t>(arm)]; }

  std::optional<ConstId> view_path(const View& v, const RootedPath& p, std::size_t count, int arm) const {
    std::optional<ConstId> at = p.root;
    for (std::size_t i = 0; i < count && at; ++i) at = v.get(hop(p, i, *at, arm));
    return at;
  }

  // Step `s`'s conditions (the plan's and the agent's, the agent's on `arm`) in the world, with
  // `extra` written over it.
  std::optional<Failure> conditions_hold(const Overlay& world, int s, const std::vector<std::pair<Fluent, ConstId>>* extra,
                                         int arm) const {
    const View v{world, extra};
    const StepModel& m = steps_[static_cast<std::size_t>(s)];
    for (const planner::GroundCondition& c : m.conditions) {
      const std::optional<ConstId> have = c.binding ? std::optional<ConstId>(c.lhs) : v.get(c.fluent);
      if (have && planner::satisfies(d_.constants, *have, c.op, c.value)) continue;
      Failure f;
      f.step = s;
      f.other = c.binding ? -1 : world.writer(c.fluent);
      f.message = fmt::format("{} needs {}, but the value is {}", name(s), c.text, value_text(have));
      if (f.other >= 0) f.message += fmt::format(" (written by {})", name(f.other));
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
            text += fmt::format(" since {}", name(w));
            if (f.other < 0) f.other = w;
          }
        }
        shown += (shown.empty() ? "" : ", ") + text;
      }
      f.message = fmt::format("{} cannot {} then: {} fails ({})", out_.agent->name, m.call, model::to_string(*r.condition), shown);
      return f;
    }
    return std::nullopt;
  }

  // What step `s` writes when done with `arms`, its values read in the world as the stage starts.
  std::vector<std::pair<Fluent, ConstId>> effects(const Overlay& world, int s, const std::vector<int>& arms) const {
    const StepModel& m = steps_[static_cast<std::size_t>(s)];
    std::vector<std::pair<Fluent, ConstId>> out = m.effects;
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
    return out;
  }

  struct Undo {
    std::vector<int> stage;
    std::vector<std::pair<int, std::pair<int, int>>> spans;
    std::vector<std::pair<ConstId, std::optional<int>>> last_arms;
    std::size_t journal = 0;
  };

  // Adds `stage` to the ordering, its steps on `arms`; with an undo record, as the depth-first
  // search needs. Returns the failure of a constraint that the stage settles, if one fails.
  std::optional<Failure> apply(Progress& p, const std::vector<int>& stage, const std::vector<std::vector<int>>& arms, Undo* undo) {
    const int at = static_cast<int>(p.stages.size());
    std::vector<std::pair<Fluent, ConstId>> writes;
    std::vector<int> writers;
    for (std::size_t i = 0; i < stage.size(); ++i) {
      const int x = primitives_[static_cast<std::size_t>(stage[i])];
      for (auto& fv : effects(p.world, x, arms[i])) {
        writes.push_back(std::move(fv));
        writers.push_back(x);
      }
    }
    std::vector<int> closed;
    std::vector<int> steps;
    for (std::size_t i = 0; i < stage.size(); ++i) {
      const int a = stage[i];
      p.scheduled[static_cast<std::size_t>(a)] = 1;
      for (int b : blocks_[static_cast<std::size_t>(a)]) --p.pending[static_cast<std::size_t>(b)];
      const int x = primitives_[static_cast<std::size_t>(a)];
      steps.push_back(x);
      p.arms[static_cast<std::size_t>(a)] = arms[i];
      if (const std::optional<ConstId> o = patient(x); o && !arms[i].empty()) {
        auto it = p.last_arm.find(*o);
        if (undo) undo->last_arms.emplace_back(*o, it == p.last_arm.end() ? std::nullopt : std::optional<int>(it->second));
        p.last_arm[*o] = arms[i].front();
      }
      if (undo) undo->spans.emplace_back(x, p.span[static_cast<std::size_t>(x)]);
      p.span[static_cast<std::size_t>(x)] = {at, at};
      closed.push_back(x);
      for (int t : ancestors_[static_cast<std::size_t>(x)]) {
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
    for (std::size_t i = 0; i < writes.size(); ++i) p.world.set(writes[i].first, {writes[i].second, writers[i]}, undo ? &journal_ : nullptr);
    p.stages.push_back(steps);
    p.done += stage.size();
    // The constraints of a higher-level step are settled once both sides are done.
    for (int x : closed) {
      for (int y : constraints_[static_cast<std::size_t>(x)]) {
        const auto sy = p.span[static_cast<std::size_t>(y)];
        const bool y_done = plan_.steps[static_cast<std::size_t>(y)].primitive ? sy.first >= 0 : sy.first >= 0 && p.remaining[static_cast<std::size_t>(y)] == 0;
        if (!y_done) continue;
        const Relation possible = span_relation(p.span[static_cast<std::size_t>(x)], sy);
        if (!(rel(x, y) & possible).is_empty()) continue;
        return Failure{Rejection::Kind::functional, x, y,
                       fmt::format("{} and {} would be {} where the plan says {}", name(x), name(y), temporal::to_string(possible),
                                   temporal::to_string(rel(x, y))),
                       nullptr};
      }
    }
    return std::nullopt;
  }

  void revert(Progress& p, Undo& u) {
    for (int a : u.stage) {
      p.scheduled[static_cast<std::size_t>(a)] = 0;
      for (int b : blocks_[static_cast<std::size_t>(a)]) ++p.pending[static_cast<std::size_t>(b)];
      for (int t : ancestors_[static_cast<std::size_t>(primitives_[static_cast<std::size_t>(a)])]) ++p.remaining[static_cast<std::size_t>(t)];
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

  // The goal, once every primitive is done.
  std::optional<Failure> goal_holds(const Progress& p) const {
    for (const planner::GroundCondition& c : goals_) {
      const std::optional<ConstId> have = c.binding ? std::optional<ConstId>(c.lhs) : p.world.get(c.fluent);
      if (have && planner::satisfies(d_.constants, *have, c.op, c.value)) continue;
      Failure f;
      f.other = c.binding ? -1 : p.world.writer(c.fluent);
      f.message = fmt::format("the goal {} does not hold at the end (the value is {})", c.text, value_text(have));
      return f;
    }
    return std::nullopt;
  }

  // The deepest failure seen: the reason given when no ordering is found.
  void note_failure(const Progress& p, const Failure& f) {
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

  // The candidate stages at a point of the depth-first search, best first. Preferred are the
  // primitives of the higher-level step most recently started (an agent finishes what it has
  // begun: the transitions between begin- and end-sets), then those of its own order in the plan.
  std::vector<std::vector<int>> candidates(const Progress& p) const {
    const std::vector<int> ready = available(p);
    auto affinity = [&](int a) {
      int best = -1;
      for (int t : ancestors_[static_cast<std::size_t>(primitives_[static_cast<std::size_t>(a)])]) {
        const auto sp = p.span[static_cast<std::size_t>(t)];
        if (sp.first >= 0) best = std::max(best, sp.first * 1024 + static_cast<int>(ancestors_[static_cast<std::size_t>(t)].size()));
      }
      return best;
    };
    std::vector<std::pair<int, int>> keyed;
    for (int a : ready) keyed.emplace_back(-affinity(a), a);
    std::stable_sort(keyed.begin(), keyed.end());
    std::vector<std::vector<int>> out;
    auto add = [&](std::vector<int> stage) {
      std::sort(stage.begin(), stage.end());
      if (static_cast<int>(stage.size()) <= out_.capacity && std::find(out.begin(), out.end(), stage) == out.end()) {
        out.push_back(std::move(stage));
      }
    };
    constexpr std::size_t seeds_filled = 4, partners_tried = 8;
    for (std::size_t i = 0; i < keyed.size(); ++i) {
      const int a = keyed[i].second;
      std::vector<int> seed{a};
      for (int b : partners(p, a)) seed.push_back(b);
      if (static_cast<int>(seed.size()) > out_.capacity) continue;
      // With arms to spare, the fullest stage first: the seed and the next primitives it can share one with.
      if (out_.capacity > 1 && i < seeds_filled) {
        std::vector<int> stage = seed;
        std::size_t tried = 0;
        for (const auto& [k2, b] : keyed) {
          if (static_cast<int>(stage.size()) >= out_.capacity || tried >= partners_tried) break;
          if (std::find(stage.begin(), stage.end(), b) != stage.end()) continue;
          ++tried;
          stage.push_back(b);
          if (check_stage(p, stage)) stage.pop_back();
        }
        if (stage.size() > seed.size()) add(stage);
      }
      add(seed);
    }
    return out;
  }

  void depth_first() {
    precompute();
    Progress p = start_progress();
    struct Frame {
      std::vector<std::vector<int>> options;
      std::size_t next = 0;
      Undo undo;
      bool applied = false;
    };
    std::vector<Frame> stack;
    stack.push_back({candidates(p), 0, {}, false});
    const auto deadline_nodes = options_.limits.max_nodes;
    while (!stack.empty()) {
      Frame& top = stack.back();
      if (top.applied) {
        revert(p, top.undo);
        top.applied = false;
        ++out_.stats.backtracks;
      }
      if (top.next >= top.options.size()) {
        stack.pop_back();
        continue;
      }
      if (++out_.stats.nodes > deadline_nodes) {
        limit_reached(fmt::format("the search tried {} partial orderings (raise the limit with --max-nodes)", deadline_nodes));
        return;
      }
      const std::vector<int> stage = top.options[top.next++];
      std::vector<std::vector<int>> arms;
      if (auto f = check_stage(p, stage, &arms)) {
        note_failure(p, *f);
        continue;
      }
      Undo u;
      std::optional<Failure> f = apply(p, stage, arms, &u);
      if (!f && p.done == primitives_.size()) {
        f = goal_holds(p);
        if (!f) {
          accept(p);
          return;
        }
      }
      if (f) {
        note_failure(p, *f);
        revert(p, u);
        continue;
      }
      top.undo = std::move(u);
      top.applied = true;
      stack.push_back({candidates(p), 0, {}, false});
    }
    reject_functional();
  }

  // Every subset of the ready primitives of at most `capacity` elements, smallest first.
  std::vector<std::vector<int>> all_stages(const Progress& p) const {
    const std::vector<int> ready = available(p);
    std::vector<std::vector<int>> out;
    // Iterative subset enumeration by size.
    for (int size = 1; size <= out_.capacity && size <= static_cast<int>(ready.size()); ++size) {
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

  // Breadth-first: every viable ordering, one level (one stage) at a time.
  void breadth_first() {
    precompute();
    std::deque<Progress> frontier;
    frontier.push_back(start_progress());
    const std::size_t n = primitives_.size();
    std::vector<Relation> union_rel(n * n, Relation::empty());
    std::optional<Progress> first;  // the first viable ordering: the schedule
    while (!frontier.empty()) {
      Progress p = std::move(frontier.front());
      frontier.pop_front();
      if (p.done == n) {
        if (auto g = goal_holds(p)) {
          note_failure(p, *g);
          continue;
        }
        ++out_.stats.orderings;
        record(p, union_rel);
        if (!first) first = p;
        if (out_.orderings.size() < options_.limits.max_orderings) out_.orderings.push_back(p.stages);
        else {
          limit_reached(fmt::format("more viable orderings than the limit of {} (raise it with --max-orderings)",
                                      options_.limits.max_orderings));
          break;
        }
        continue;
      }
      bool extended = false;
      for (const std::vector<int>& stage : all_stages(p)) {
        if (++out_.stats.nodes > options_.limits.max_nodes) {
          limit_reached(fmt::format("the search tried {} partial orderings (raise the limit with --max-nodes)", options_.limits.max_nodes));
          frontier.clear();
          break;
        }
        std::vector<std::vector<int>> arms;
        if (auto f = check_stage(p, stage, &arms)) {
          note_failure(p, *f);
          continue;
        }
        Progress q = p;
        if (auto f = apply(q, stage, arms, nullptr)) {
          note_failure(p, *f);
          continue;
        }
        extended = true;
        frontier.push_back(std::move(q));
        if (frontier.size() > options_.limits.max_frontier) {
          limit_reached(fmt::format("more than {} partial orderings at once (raise the limit with --max-frontier)",
                                    options_.limits.max_frontier));
          frontier.clear();
          break;
        }
      }
      if (!extended) ++out_.stats.backtracks;
    }
    if (out_.orderings.empty()) {
      if (!out_.limit) reject_functional();
      return;
    }
    // The agent-dependent network: between primitives, what some viable ordering realises.
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = a + 1; b < n; ++b) {
        const NodeId x = static_cast<NodeId>(primitives_[a]), y = static_cast<NodeId>(primitives_[b]);
        out_.network.set(x, y, out_.network.get(x, y) & union_rel[a * n + b]);
      }
    }
    accept(*first);
  }

  void record(const Progress& p, std::vector<Relation>& union_rel) const {
    const std::size_t n = primitives_.size();
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = a + 1; b < n; ++b) {
        const auto sa = p.span[static_cast<std::size_t>(primitives_[a])], sb = p.span[static_cast<std::size_t>(primitives_[b])];
        union_rel[a * n + b] = union_rel[a * n + b] | (span_relation(sa, sb) & rel(primitives_[a], primitives_[b]));
      }
    }
  }

  void limit_reached(std::string what) {
    out_.limit = true;
    Rejection r;
    r.kind = Rejection::Kind::limit;
    r.message = std::move(what);
    out_.rejections.push_back(std::move(r));
  }

  void reject_functional() {
    if (failures_.empty()) failures_ = simultaneous_;
    if (failures_.empty()) failures_.push_back({Rejection::Kind::functional, -1, -1, "no order of the steps works for the agent", nullptr});
    for (const Failure& f : failures_) {
      Rejection r;
      r.kind = f.kind;
      r.step = f.step;
      r.other = f.other;
      r.message = f.message;
      r.condition = f.condition;
      out_.rejections.push_back(std::move(r));
    }
  }

  // The schedule: the stages, each step on the arms the search chose (the arm that last worked
  // on its object when free, else the first free one), and the spans of every step.
  void accept(const Progress& p) {
    out_.accepted = true;
    out_.stages = p.stages;
    out_.span = p.span;
    out_.arms.assign(plan_.steps.size(), {});
    std::vector<std::size_t> index(plan_.steps.size(), 0);
    for (std::size_t a = 0; a < primitives_.size(); ++a) {
      const auto x = static_cast<std::size_t>(primitives_[a]);
      out_.arm[x] = p.arms[a].empty() ? 0 : p.arms[a].front();
      out_.arms[x] = p.arms[a].empty() ? std::vector<int>{0} : p.arms[a];
      index[x] = a;
    }
    // The writes of each stage, replayed from the initial state.
    Overlay world(w_.initial);
    for (const std::vector<int>& stage : p.stages) {
      std::vector<StateWrite> writes;
      for (int x : stage) {
        for (auto& [f, v] : effects(world, x, p.arms[index[static_cast<std::size_t>(x)]])) writes.push_back({x, std::move(f), v});
      }
      for (const StateWrite& w : writes) world.set(w.fluent, {w.value, w.step}, nullptr);
      out_.writes.push_back(std::move(writes));
    }
  }

  void finish(Clock::time_point start) {
    if (out_.accepted) {
      // An accepted plan carries no rejection (a limit hit by the closure method after some
      // orderings were found stays, as a warning that the enumeration is incomplete).
      out_.rejections.erase(std::remove_if(out_.rejections.begin(), out_.rejections.end(),
                                           [](const Rejection& r) { return r.kind != Rejection::Kind::limit; }),
                            out_.rejections.end());
    }
    out_.stats.milliseconds = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  }

  planner::Domain& d_;
  const planner::World& w_;
  AgentPlan& out_;
  const TranslateOptions& options_;
  planner::Plan& plan_;
  std::vector<planner::GroundCondition> goals_;
  std::vector<StepModel> steps_;
  std::vector<int> primitives_;              ///< plan steps of the primitives, in plan order
  std::vector<std::vector<int>> ancestors_;  ///< per plan step, nearest first
  std::vector<std::vector<int>> blocks_;     ///< per primitive b: the primitives a that b cannot follow
  std::vector<std::vector<int>> blockers_;   ///< per primitive a: the primitives b that cannot follow it
  std::vector<std::vector<int>> children_;   ///< per plan step + 1 (0: the top): its subtasks
  std::vector<std::vector<int>> constraints_;
  std::vector<temporal::Edge> changed_;
  std::set<Symbol> per_arm_;           ///< agent properties each arm has its own of
  std::vector<ConstId> arm_consts_;    ///< per arm: the constant that names it in a fluent
  Symbol location_ = 0;                ///< `location`: where an object is
  std::optional<double> reach_;        ///< the agent's reach, metres, if it gives one
  std::vector<std::pair<Fluent, std::optional<Write>>> journal_;
  std::size_t deepest_ = 0;
  std::vector<Failure> failures_;
  std::vector<Failure> simultaneous_;
};

}  // namespace

AgentPlan translate(planner::Domain& d, const planner::World& world, const planner::Plan& plan, const model::Instance& agent,
                    const TranslateOptions& options) {
  AgentPlan out;
  out.agent = &agent;
  out.method = options.method;
  out.plan = plan;
  Translator(d, world, out, options).run();
  return out;
}

}  // namespace aip::translate
