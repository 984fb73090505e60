// The search of the constraint-posting planner. A partial plan is refined in place and every
// refinement is journalled, so that backtracking restores bindings, agenda, links and the
// temporal network (through its trail) without copying the plan.
#include "aip/planner/planner.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <map>
#include <set>

#include <fmt/format.h>

#include "aip/planner/relations.hpp"
#include "aip/temporal/composition.hpp"
#include "aip/temporal/path_consistency.hpp"

namespace aip::planner {

std::string_view to_string(Resolution::Kind k) {
  switch (k) {
    case Resolution::Kind::demotion: return "demotion";
    case Resolution::Kind::promotion: return "promotion";
    case Resolution::Kind::separation: return "separation";
    case Resolution::Kind::codesignation: return "codesignation";
    case Resolution::Kind::white_knight: return "white knight";
  }
  return "?";
}

std::string_view to_string(Interference::Kind k) {
  switch (k) {
    case Interference::Kind::ordered: return "ordered";
    case Interference::Kind::separation: return "separation";
    case Interference::Kind::codesignation: return "codesignation";
  }
  return "?";
}

namespace {

using temporal::Base;
using temporal::NodeId;
using temporal::Relation;
using relations::ends_after_start;
using relations::ends_before_end;
using relations::ends_before_start;
using relations::ends_no_earlier;
using relations::ends_together;
using relations::starts_no_later;



bool within(Relation have, Relation allowed) { return (have & ~allowed).is_empty(); }

constexpr std::size_t deferred = ~std::size_t{0} - 1;
constexpr int init_step = 0;
constexpr int goal_step = 1;

struct Open {
  int step = 0;
  Literal lit;
  bool precondition = false;  ///< establish by reuse only
  std::vector<int> after;     ///< its establisher must end after each of these (white knights)
  bool done = false;
};

struct Threat {
  int link = 0;
  int step = 0;
  bool done = false;
};

/// Steps a < b that both write some attribute: they may clash if they can end together.
struct Clash {
  int a = 0, b = 0;
  bool done = false;
};

/// A library entry: a primitive on one patient, or a task instance with some variables bound.
struct Operator {
  std::string name;
  Expansion exp;
  Abstraction abs;
  std::vector<std::pair<int, int>> mains;  ///< (node, effect) of its main effects
};

struct Choice {
  enum class Kind : std::uint8_t {
    reuse, initial, insert, demote, promote, separate, codesignate, white_knight, bind, ends_first,
    insertions  ///< stands for the insertions, listed when it is reached
  };
  Kind kind = Kind::reuse;
  int producer = 0, effect = -1;  ///< reuse
  Fluent fact;                    ///< initial: the fact used
  ConstId fact_value = 0;
  const Operator* op = nullptr;   ///< insert
  int op_main = 0;                ///< insert: index into op->mains
  Term a, b;                      ///< separate / codesignate / bind
  int first = 0, second = 0;      ///< ends_first: step `first` ends before step `second` ends
};

struct Flaw {
  enum class Kind : std::uint8_t { none, open, threat, clash } kind = Kind::none;
  std::size_t index = 0;
};

class Search {
 public:
  Search(Domain& d, const World& w, const PlannerLimits& limits)
      : d_(d), w_(w), limits_(limits), trace_(std::getenv("AIP_PLAN_TRACE") != nullptr) {
    for (const auto& [f, v] : w.initial.values()) facts_[f.attr].emplace_back(f, v);
    for (const model::Characteristic& c : d.model.characteristics) {
      for (const model::Constraint& k : c.constraints) {
        for (const auto* block : {&k.conditions.main_effects, &k.conditions.side_effects}) {
          for (const model::Condition& e : *block) {
            if (e.lhs.attrs.empty()) continue;
            Writer wr;
            const model::Term& r = e.rhs.root;
            if (e.rhs.attrs.empty() && (r.kind == model::Term::Kind::value || r.kind == model::Term::Kind::object)) {
              wr.value = r.kind == model::Term::Kind::object ? d.constants.object(r.object) : d.constants.intern(r.value);
            }
            const model::Term& l = e.lhs.root;
            if (e.lhs.attrs.size() == 1 && l.kind == model::Term::Kind::self) wr.of = &c;
            if (e.lhs.attrs.size() == 1 && l.kind == model::Term::Kind::object) wr.object = d.constants.object(l.object);
            written_[d.symbols.intern(e.lhs.attrs.back())].push_back(wr);
          }
        }
      }
    }
    // Deterministic order whatever the hash table's.
    for (auto& [attr, list] : facts_) {
      std::sort(list.begin(), list.end(), [](const auto& a, const auto& b) {
        return std::lexicographical_compare(a.first.args.begin(), a.first.args.end(), b.first.args.begin(),
                                            b.first.args.end(), [](const Term& x, const Term& y) { return x.id < y.id; });
      });
    }
  }

  PlanResult run() {
    const auto start = std::chrono::steady_clock::now();
    deadline_ = start + limits_.timeout;
    PlanResult out;
    setup();
    out.status = search(out);
    out.stats = stats_;
    if (out.status != PlanResult::Status::found) {
      out.open_conditions = best_open_;
      out.open = best_open_.size();
    }
    out.stats.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return out;
  }

 private:
  // --- the partial plan -----------------------------------------------------------------------

  void setup() {
    vars_ = w_.vars;
    parent_.resize(vars_.vars.size());
    for (std::size_t v = 0; v < parent_.size(); ++v) parent_[v] = static_cast<VarId>(v);
    value_.assign(vars_.vars.size(), std::nullopt);
    restriction_.resize(vars_.vars.size());
    for (std::size_t v = 0; v < vars_.vars.size(); ++v) restriction_[v] = vars_.vars[v].restriction;
    steps_.push_back(PlanStep{"init", nullptr, nullptr, -1, "", {}, {}, {}, {}, -1});
    steps_.push_back(PlanStep{"goal", nullptr, nullptr, -1, "", {}, {}, {}, {}, -1});
    net_.add_node("init");
    net_.add_node("goal");
    net_.set(init_step, goal_step, ends_before_start);
    for (const Literal& g : w_.goals) {
      steps_[goal_step].subgoals.push_back(g);
      add_open(goal_step, g, false);
    }
    if (w_.perform) perform_ok_ = insert_perform(*w_.perform);
  }

  bool insert_perform(const model::Subtask& call) {
    std::vector<std::optional<ConstId>> args;
    for (const model::Path& a : call.args) {
      if (a.attrs.empty() && a.root.kind == model::Term::Kind::object) args.emplace_back(d_.constants.object(a.root.object));
      else if (a.attrs.empty() && a.root.kind == model::Term::Kind::value) args.emplace_back(d_.constants.intern(a.root.value));
      else args.emplace_back(std::nullopt);
    }
    Operator op;  // its nodes are copied into the plan: nothing refers to it afterwards
    op.exp = call.task ? expand(d_, *call.task, args) : expand_primitive(d_, *call.primitive, args);
    op.name = call.task ? call.task->name : call.primitive->name;
    if (!op.exp.error.empty()) {
      failure_ = op.exp.error;
      return false;
    }
    std::vector<temporal::Edge> changed;
    if (add_expansion(op, -1, changed) < 0 || !propagate(changed)) {
      failure_ = fmt::format("the task to perform, {}, cannot be placed in the plan", op.name);
      return false;
    }
    return true;
  }

  void add_open(int step, const Literal& l, bool precondition, std::vector<int> after = {}) {
    open_by_attr_[l.fluent.attr].push_back(open_.size());
    open_.push_back(Open{step, l, precondition, std::move(after), false});
  }

  // --- journal --------------------------------------------------------------------------------

  enum class Undo : std::uint8_t { parent, value, restriction, open_done, link_active, threat_done, clash_done };
  struct Entry {
    Undo kind;
    std::uint32_t index;
    std::uint32_t old = 0;
    std::optional<ConstId> old_value;
    const model::Characteristic* old_restriction = nullptr;
  };
  struct Mark {
    std::size_t journal, steps, links, open, threats, clashes, resolutions, interferences, neq, vars, nodes, trail;
  };

  Mark mark() const {
    return {journal_.size(), steps_.size(),   links_.size(),        open_.size(),
            threats_.size(), clashes_.size(), resolutions_.size(), interferences_.size(),
            neq_.size(),     vars_.vars.size(), net_.size(),       trail_.mark()};
  }

  void rollback(const Mark& m) {
    while (journal_.size() > m.journal) {
      const Entry& e = journal_.back();
      switch (e.kind) {
        case Undo::parent: parent_[e.index] = e.old; break;
        case Undo::value: value_[e.index] = e.old_value; break;
        case Undo::restriction: restriction_[e.index] = e.old_restriction; break;
        case Undo::open_done: open_[e.index].done = e.old != 0; break;
        case Undo::link_active: links_[e.index].active = e.old != 0; break;
        case Undo::threat_done: threats_[e.index].done = e.old != 0; break;
        case Undo::clash_done: clashes_[e.index].done = e.old != 0; break;
      }
      journal_.pop_back();
    }
    steps_.resize(m.steps);
    links_.resize(m.links);
    for (auto& [attr, list] : open_by_attr_) {
      while (!list.empty() && list.back() >= m.open) list.pop_back();
    }
    open_.resize(m.open);
    threats_.resize(m.threats);
    clashes_.resize(m.clashes);
    resolutions_.resize(m.resolutions);
    interferences_.resize(m.interferences);
    neq_.resize(m.neq);
    vars_.vars.resize(m.vars);
    parent_.resize(m.vars);
    value_.resize(m.vars);
    restriction_.resize(m.vars);
    trail_.undo_to(net_, m.trail);
    net_.truncate(m.nodes);
  }

  void set_open_done(std::size_t i) {
    journal_.push_back({Undo::open_done, static_cast<std::uint32_t>(i), open_[i].done ? 1U : 0U, {}, nullptr});
    open_[i].done = true;
  }
  void set_threat_done(std::size_t i) {
    journal_.push_back({Undo::threat_done, static_cast<std::uint32_t>(i), threats_[i].done ? 1U : 0U, {}, nullptr});
    threats_[i].done = true;
  }
  void set_clash_done(std::size_t i) {
    journal_.push_back({Undo::clash_done, static_cast<std::uint32_t>(i), clashes_[i].done ? 1U : 0U, {}, nullptr});
    clashes_[i].done = true;
  }

  // --- bindings -------------------------------------------------------------------------------

  VarId fresh(const VarInfo& info) {
    vars_.vars.push_back(info);
    const auto v = static_cast<VarId>(parent_.size());
    parent_.push_back(v);
    value_.push_back(std::nullopt);
    restriction_.push_back(info.restriction);
    return v;
  }

  VarId root(VarId v) const {
    while (parent_[v] != v) v = parent_[v];
    return v;
  }

  Term resolve(Term t) const {
    if (!t.is_var()) return t;
    const VarId r = root(t.id);
    return value_[r] ? Term::constant(*value_[r]) : Term::var(r);
  }

  bool violates_neq() const {
    return std::any_of(neq_.begin(), neq_.end(), [&](const auto& p) { return resolve(p.first) == resolve(p.second); });
  }

  bool unify(Term a, Term b) {
    a = resolve(a), b = resolve(b);
    if (a == b) return true;
    if (!a.is_var() && !b.is_var()) return false;
    if (!a.is_var()) std::swap(a, b);  // a is a variable
    if (!b.is_var()) {
      if (!has_characteristic(d_, b.id, restriction_[a.id]) && restriction_[a.id]) return false;
      journal_.push_back({Undo::value, a.id, 0, value_[a.id], nullptr});
      value_[a.id] = b.id;
    } else {
      const model::Characteristic* ra = restriction_[a.id];
      const model::Characteristic* rb = restriction_[b.id];
      journal_.push_back({Undo::parent, a.id, parent_[a.id], {}, nullptr});
      parent_[a.id] = b.id;
      if (ra && (!rb || ra->derives_from(rb))) {
        journal_.push_back({Undo::restriction, b.id, 0, {}, rb});
        restriction_[b.id] = ra;
      }
    }
    return !violates_neq();
  }

  // A non-codesignation: false if a and b are one already.
  bool keep_apart(Term a, Term b) {
    if (resolve(a) == resolve(b)) return false;
    neq_.emplace_back(a, b);
    return true;
  }

  bool possibly_equal(Term a, Term b) const {
    a = resolve(a), b = resolve(b);
    if (a == b) return true;
    if (!a.is_var() && !b.is_var()) return false;
    if (!a.is_var()) std::swap(a, b);
    if (!b.is_var() && restriction_[a.id] && !has_characteristic(d_, b.id, restriction_[a.id])) return false;
    return std::none_of(neq_.begin(), neq_.end(), [&](const auto& p) {
      Term x = resolve(p.first), y = resolve(p.second);
      return (x == a && y == b) || (x == b && y == a);
    });
  }

  bool possibly_same(const Fluent& f, const Fluent& g) const {
    if (f.attr != g.attr || f.args.size() != g.args.size()) return false;
    for (std::size_t i = 0; i < f.args.size(); ++i) {
      if (!possibly_equal(f.args[i], g.args[i])) return false;
    }
    return true;
  }

  bool necessarily_same(const Fluent& f, const Fluent& g) const {
    if (f.attr != g.attr || f.args.size() != g.args.size()) return false;
    for (std::size_t i = 0; i < f.args.size(); ++i) {
      if (!(resolve(f.args[i]) == resolve(g.args[i]))) return false;
    }
    return true;
  }

  // A value `v` given to a fluent possibly satisfies `op want`.
  // Orderings are decided on known values only, so beyond `=` "possibly" is "necessarily".
  bool possibly_satisfies(Term v, Op op, Term want) const {
    return op == Op::eq ? possibly_equal(v, want) : necessarily_satisfies(v, op, want);
  }
  bool necessarily_satisfies(Term v, Op op, Term want) const {
    v = resolve(v), want = resolve(want);
    if (op == Op::eq) return v == want;
    return !v.is_var() && !want.is_var() && satisfies(d_.constants, v.id, op, want.id);
  }

  bool establish_value(Term v, Op op, Term want) {
    if (op == Op::eq) return unify(v, want);
    return necessarily_satisfies(v, op, want);
  }

  // --- time -----------------------------------------------------------------------------------

  Relation rel(int a, int b) const { return net_.get(static_cast<NodeId>(a), static_cast<NodeId>(b)); }

  void constrain(int a, int b, Relation r, std::vector<temporal::Edge>& changed) {
    const auto i = static_cast<NodeId>(a), j = static_cast<NodeId>(b);
    const Relation now = net_.get(i, j) & r;
    if (now == net_.get(i, j)) return;
    trail_.record(i, j, net_.get(i, j));
    net_.set(i, j, now);
    changed.emplace_back(i, j);
  }

  bool propagate(const std::vector<temporal::Edge>& changed) {
    if (changed.empty()) return true;
    return pc_.propagate(net_, changed, &trail_).consistent;
  }

  // --- library --------------------------------------------------------------------------------

  // A task at its declared types, expanded and abstracted once whatever the attributes asked for.
  const Operator& typed(const model::Task& t) {
    auto [it, fresh] = typed_.try_emplace(&t);
    if (fresh) {
      it->second = Operator{t.name, expand(d_, t, {}), {}, {}};
      if (it->second.exp.error.empty()) it->second.abs = abstract(d_, it->second.exp);
    }
    return it->second;
  }

  const std::vector<const Operator*>& operators_for(Symbol attr) {
    auto [it, fresh] = by_attr_.try_emplace(attr);
    if (!fresh) return it->second;
    std::vector<const Operator*>& list = it->second;
    auto gives = [&](const model::Characteristic* c, const model::Primitive* p) {
      for (const model::Constraint& k : c->constraints) {
        if (k.primitive != p) continue;
        for (const model::Condition& e : k.conditions.main_effects) {
          if (!e.lhs.attrs.empty() && d_.symbols.intern(e.lhs.attrs.back()) == attr) return true;
        }
      }
      return false;
    };
    auto object_gives = [&](const model::Instance* x, const model::Primitive* p) {
      return std::any_of(x->linearization.begin(), x->linearization.end(), [&](const auto* c) { return gives(c, p); });
    };
    auto keep = [&](Operator op, bool abstracted) {
      if (!op.exp.error.empty()) return;
      if (!abstracted) op.abs = abstract(d_, op.exp);
      for (std::size_t k = 0; k < op.abs.main_effects.size(); ++k) {
        if (op.abs.main_effects[k].fluent.attr == attr) op.mains.push_back(op.abs.main_at[k]);
      }
      if (op.mains.empty()) return;
      ops_.push_back(std::move(op));
      list.push_back(&ops_.back());
    };
    // Tasks first: a task brings the procedure around the action (getting there, holding it).
    for (const model::Task& t : d_.model.tasks) {
      const Operator& base = typed(t);
      const Expansion& typed = base.exp;
      if (!typed.error.empty()) continue;
      keep(base, true);
      std::set<std::pair<VarId, const model::Instance*>> variants;  // leaves share patients
      for (int leaf : typed.leaves()) {
        const ExpansionNode& n = typed.nodes[static_cast<std::size_t>(leaf)];
        if (n.primitive->patient < 0) continue;
        const Term patient = n.args[static_cast<std::size_t>(n.primitive->patient)];
        if (!patient.is_var()) continue;
        const VarInfo& v = typed.vars.vars[patient.id];
        if (v.derived) continue;
        for (const model::Instance* x : w_.objects) {
          if (x->is_agent || !object_gives(x, n.primitive)) continue;
          if (!variants.emplace(patient.id, x).second) continue;
          if (v.restriction && !x->has(v.restriction)) continue;
          const ConstId c = d_.constants.object(x);
          std::vector<std::optional<ConstId>> args(t.params.size());
          std::map<std::string, ConstId> pre;
          bool param = false;
          for (std::size_t i = 0; i < t.params.size(); ++i) {
            if (t.params[i].var == v.name) args[i] = c, param = true;
          }
          if (!param) pre[v.name] = c;
          keep(Operator{fmt::format("{}[{}={}]", t.name, v.name, x->name), expand(d_, t, args, {}, pre), {}, {}}, false);
        }
      }
    }
    for (const model::Primitive& p : d_.model.primitives) {
      if (p.patient < 0) continue;
      for (const model::Instance* x : w_.objects) {
        if (x->is_agent || !object_gives(x, &p)) continue;
        std::vector<std::optional<ConstId>> args(p.params.size());
        args[static_cast<std::size_t>(p.patient)] = d_.constants.object(x);
        keep(Operator{fmt::format("{}({})", p.name, x->name), expand_primitive(d_, p, args), {}, {}}, false);
      }
    }
    return list;
  }

  // The operators whose main effects give an attribute, indexed by the object the effect is on
  // when that is fixed (a primitive on one object, a task variant with its patient bound): a
  // condition on one object looks only at those and at the ones whose object is a variable.
  struct Givers {
    std::vector<std::pair<const Operator*, int>> all;  ///< (operator, main) in library order
    std::map<ConstId, std::vector<std::uint32_t>> on;  ///< positions in `all` by the object
    std::vector<std::uint32_t> on_variable;            ///< positions whose object is not fixed
  };

  const Givers& givers(Symbol attr) {
    auto [it, fresh] = givers_.try_emplace(attr);
    if (!fresh) return it->second;
    Givers& g = it->second;
    for (const Operator* op : operators_for(attr)) {
      for (std::size_t m = 0; m < op->mains.size(); ++m) {
        const auto [node, eff] = op->mains[m];
        const Effect& x = op->exp.nodes[static_cast<std::size_t>(node)].effects[static_cast<std::size_t>(eff)];
        const auto pos = static_cast<std::uint32_t>(g.all.size());
        g.all.emplace_back(op, static_cast<int>(m));
        if (!x.fluent.args.empty() && !x.fluent.args[0].is_var()) g.on[x.fluent.args[0].id].push_back(pos);
        else g.on_variable.push_back(pos);
      }
    }
    return g;
  }

  // Calls f(operator, main) for each main effect of an operator that can give `l`, in library
  // order, until f returns false.
  template <class F>
  void visit_givers(const Literal& l, F f) {
    const Givers& g = givers(l.fluent.attr);
    auto try_one = [&](std::uint32_t pos) {
      const auto [op, m] = g.all[pos];
      return !operator_gives(*op, op->mains[static_cast<std::size_t>(m)], l) || f(op, m);
    };
    const Term arg = l.fluent.args.empty() ? Term::var(0) : resolve(l.fluent.args[0]);
    if (arg.is_var()) {
      for (std::uint32_t pos = 0; pos < g.all.size(); ++pos) {
        if (!try_one(pos)) return;
      }
      return;
    }
    static const std::vector<std::uint32_t> none;
    auto it = g.on.find(arg.id);
    const std::vector<std::uint32_t>& fixed = it == g.on.end() ? none : it->second;
    std::size_t a = 0, b = 0;  // merge the two position lists in order
    while (a < fixed.size() || b < g.on_variable.size()) {
      const bool take_a = b == g.on_variable.size() || (a < fixed.size() && fixed[a] < g.on_variable[b]);
      if (!try_one(take_a ? fixed[a++] : g.on_variable[b++])) return;
    }
  }

  // --- refinements ----------------------------------------------------------------------------

  // Adds the expansion's nodes as steps (the root under `parent`), their network, and their
  // conditions to the agenda. Returns the step of the expansion's root, or -1.
  int add_expansion(const Operator& op, int reason, std::vector<temporal::Edge>& changed) {
    const Expansion& e = op.exp;
    if (steps_.size() + e.nodes.size() > limits_.max_steps) return -1;
    std::vector<Term> map(e.vars.vars.size());
    for (std::size_t v = 0; v < e.vars.vars.size(); ++v) map[v] = Term::var(fresh(e.vars.vars[v]));
    auto tr = [&](Term t) { return t.is_var() ? map[t.id] : t; };
    auto tr_fluent = [&](Fluent f) {
      for (Term& t : f.args) t = tr(t);
      return f;
    };
    const int first = static_cast<int>(steps_.size());
    for (const ExpansionNode& n : e.nodes) {
      PlanStep s;
      const std::string base = n.task ? n.task->name : n.primitive->name;
      // Numbered by how many steps of that name the plan has, so that names do not depend on
      // the branches the search tried and undid.
      const auto same = std::count_if(steps_.begin(), steps_.end(), [&](const PlanStep& x) {
        return (x.task == n.task && x.primitive == n.primitive);
      });
      s.name = fmt::format("{}-{}", base, same + 1);
      s.primitive = n.primitive;
      s.task = n.task;
      s.parent = n.parent >= 0 ? first + n.parent : -1;
      s.label = n.label.substr(n.label.rfind('.') == std::string::npos ? 0 : n.label.rfind('.') + 1);
      for (const Term& t : n.args) s.args.push_back(tr(t));
      for (Literal l : n.subgoals) {
        l.fluent = tr_fluent(l.fluent), l.value = tr(l.value);
        s.subgoals.push_back(l);
      }
      for (Literal l : n.preconditions) {
        l.fluent = tr_fluent(l.fluent), l.value = tr(l.value);
        s.preconditions.push_back(l);
      }
      for (Effect x : n.effects) {
        x.fluent = tr_fluent(x.fluent), x.value = tr(x.value);
        s.effects.push_back(x);
      }
      if (n.parent < 0) s.reason = reason;
      steps_.push_back(std::move(s));
      net_.add_node(steps_.back().name);
    }
    // The expansion's own network is closed, and the new steps are related to the old ones only
    // through the initial state and the goal, which every step lies between: the union is
    // closed too, so only the edges to those two need propagating (propagating all of the
    // hierarchy's pairs would cost the cube of its size for nothing).
    std::vector<temporal::Edge> internal;
    for (std::size_t a = 0; a < e.nodes.size(); ++a) {
      const int sa = first + static_cast<int>(a);
      constrain(init_step, sa, ends_before_start, changed);
      constrain(sa, goal_step, ends_before_start, changed);
      for (std::size_t b = a + 1; b < e.nodes.size(); ++b) {
        constrain(sa, first + static_cast<int>(b), e.network.get(static_cast<NodeId>(a), static_cast<NodeId>(b)), internal);
      }
    }
    for (std::size_t a = 0; a < e.nodes.size(); ++a) {
      const int s = first + static_cast<int>(a);
      for (const Literal& l : steps_[static_cast<std::size_t>(s)].preconditions) add_open(s, l, true);
      for (const Literal& l : steps_[static_cast<std::size_t>(s)].subgoals) add_open(s, l, false);
    }
    // New steps may threaten every link there is.
    for (std::size_t s = static_cast<std::size_t>(first); s < steps_.size(); ++s) {
      if (steps_[s].effects.empty()) continue;
      for (std::size_t k = 0; k < links_.size(); ++k) threats_.push_back({static_cast<int>(k), static_cast<int>(s), false});
      // ... and clash with every step before it that writes one of the same attributes.
      for (std::size_t t = 2; t < s; ++t) {
        if (writes_common_attribute(steps_[t], steps_[s])) clashes_.push_back({static_cast<int>(t), static_cast<int>(s), false});
      }
    }
    return first;
  }

  int add_link(int producer, int effect, int consumer, const Literal& l, bool rescue = false) {
    links_.push_back(CausalLink{producer, effect, consumer, l, true, rescue});
    const int k = static_cast<int>(links_.size() - 1);
    for (std::size_t s = 2; s < steps_.size(); ++s) {
      if (!steps_[s].effects.empty()) threats_.push_back({k, static_cast<int>(s), false});
    }
    return k;
  }

  bool can_precede(int p, const Open& o) const {
    if (p == o.step || (rel(p, o.step) & ends_before_start).is_empty()) return false;
    return std::all_of(o.after.begin(), o.after.end(), [&](int t) { return t != p && !(rel(t, p) & ends_before_end).is_empty(); });
  }

  std::vector<Choice> alternatives_open(std::size_t i) {
    const Open& o = open_[i];
    std::vector<Choice> out;
    const Literal& l = o.lit;
    if (l.binding) {
      if (l.op == Op::eq) out.push_back(Choice{Choice::Kind::bind, 0, -1, {}, 0, nullptr, 0, l.fluent.args[0], l.value});
      else if (l.op == Op::ne) out.push_back(Choice{Choice::Kind::separate, 0, -1, {}, 0, nullptr, 0, l.fluent.args[0], l.value});
      else if (necessarily_satisfies(l.fluent.args[0], l.op, l.value)) out.push_back(Choice{Choice::Kind::bind, 0, -1, {}, 0, nullptr, 0, l.fluent.args[0], l.fluent.args[0]});
      return out;
    }
    // Reuse: the newest steps first, which keeps the work on one object together.
    for (std::size_t s = steps_.size(); s-- > 2;) {
      const PlanStep& p = steps_[s];
      for (std::size_t k = 0; k < p.effects.size(); ++k) {
        if (!step_gives(s, p.effects[k], o)) continue;
        out.push_back(Choice{Choice::Kind::reuse, static_cast<int>(s), static_cast<int>(k), {}, 0, nullptr, 0, {}, {}});
      }
    }
    if (o.after.empty()) {
      if (auto it = facts_.find(l.fluent.attr); it != facts_.end()) {
        for (const auto& [f, v] : it->second) {
          if (!fact_gives(f, v, l)) continue;
          out.push_back(Choice{Choice::Kind::initial, 0, -1, f, v, nullptr, 0, {}, {}});
        }
      }
    }
    if (o.precondition || loops(o.step, l)) return out;
    // Insertions are listed only once every reuse has failed: listing them expands the library's
    // operators for the attribute, which a plan that reuses never needs.
    if (!out.empty()) {
      out.push_back(Choice{Choice::Kind::insertions, 0, -1, {}, 0, nullptr, 0, {}, {}});
      return out;
    }
    add_insertions(i, out);
    return out;
  }

  void add_insertions(std::size_t i, std::vector<Choice>& out) {
    const Literal& l = open_[i].lit;
    // Insertion: the smallest operators first (a primitive before a task that contains it: the
    // least commitment), and among equals the one whose main effects give the most open
    // conditions.
    std::vector<std::pair<std::pair<std::size_t, int>, Choice>> inserts;
    visit_givers(l, [&](const Operator* op, int m) {
      int gives = 0;
      auto attr_of = [&](std::pair<int, int> at) {
        return op->exp.nodes[static_cast<std::size_t>(at.first)].effects[static_cast<std::size_t>(at.second)].fluent.attr;
      };
      for (const std::pair<int, int>& main : op->mains) {  // the open conditions on each attribute it gives, once
        const Symbol attr = attr_of(main);
        if (std::any_of(op->mains.begin(), op->mains.end(), [&](auto at) { return at < main && attr_of(at) == attr; })) {
          continue;
        }
        for (std::size_t j : open_by_attr_[attr]) {
          const Open& other = open_[j];
          if (other.done || other.lit.binding || other.precondition) continue;
          if (std::any_of(op->mains.begin(), op->mains.end(), [&](auto at) { return operator_gives(*op, at, other.lit); })) {
            ++gives;
          }
        }
      }
      inserts.push_back({{op->exp.nodes.size(), -gives}, Choice{Choice::Kind::insert, 0, -1, {}, 0, op, m, {}, {}}});
      return true;
    });
    std::stable_sort(inserts.begin(), inserts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (auto& [key, c] : inserts) out.push_back(c);
  }

  // An operator's term (in its own space) and a plan term may denote the same thing.
  bool compatible(const Fluent& op_fluent, const Fluent& plan_fluent) const {
    if (op_fluent.attr != plan_fluent.attr || op_fluent.args.size() != plan_fluent.args.size()) return false;
    for (std::size_t i = 0; i < op_fluent.args.size(); ++i) {
      if (!compatible_term(op_fluent.args[i], plan_fluent.args[i])) return false;
    }
    return true;
  }
  bool compatible_term(Term op_term, Term plan_term) const {
    if (op_term.is_var()) return true;
    plan_term = resolve(plan_term);
    return plan_term.is_var() || plan_term == op_term;
  }
  bool compatible_value(Term op_value, const Literal& l) const {
    if (l.op == Op::eq) return compatible_term(op_value, l.value);
    Term want = resolve(l.value);
    return !op_value.is_var() && !want.is_var() && satisfies(d_.constants, op_value.id, l.op, want.id);
  }

  // The three kinds of establisher, tested alike by the alternatives and by their count: an
  // effect of step s already in the plan, a fact of the initial state, the main effect `at` of
  // an operator.
  bool step_gives(std::size_t s, const Effect& x, const Open& o) const {
    return possibly_same(x.fluent, o.lit.fluent) && possibly_satisfies(x.value, o.lit.op, o.lit.value) &&
           can_precede(static_cast<int>(s), o);
  }
  bool fact_gives(const Fluent& f, ConstId v, const Literal& l) const {
    return possibly_same(f, l.fluent) && possibly_satisfies(Term::constant(v), l.op, l.value);
  }
  bool operator_gives(const Operator& op, std::pair<int, int> at, const Literal& l) const {
    const Effect& x = op.exp.nodes[static_cast<std::size_t>(at.first)].effects[static_cast<std::size_t>(at.second)];
    return compatible(x.fluent, l.fluent) && compatible_value(x.value, l);
  }

  bool apply_open(std::size_t i, const Choice& c) {
    Open o = open_[i];
    set_open_done(i);
    std::vector<temporal::Edge> changed;
    switch (c.kind) {
      case Choice::Kind::bind: return unify(c.a, c.b);
      case Choice::Kind::separate: return keep_apart(c.a, c.b);
      case Choice::Kind::reuse: {
        const Effect x = steps_[static_cast<std::size_t>(c.producer)].effects[static_cast<std::size_t>(c.effect)];
        if (!unify_fluents(x.fluent, o.lit.fluent) || !establish_value(x.value, o.lit.op, o.lit.value)) return false;
        constrain(c.producer, o.step, ends_before_start, changed);
        for (int t : o.after) constrain(t, c.producer, ends_before_end, changed);
        if (!propagate(changed)) return false;
        add_link(c.producer, c.effect, o.step, o.lit, !o.after.empty());
        return true;
      }
      case Choice::Kind::initial: {
        if (!unify_fluents(c.fact, o.lit.fluent) || !establish_value(Term::constant(c.fact_value), o.lit.op, o.lit.value)) {
          return false;
        }
        add_link(init_step, -1, o.step, o.lit);
        return true;
      }
      case Choice::Kind::insert: {
        const int first = add_expansion(*c.op, static_cast<int>(links_.size()), changed);
        if (first < 0) return false;
        const auto [node, eff] = c.op->mains[static_cast<std::size_t>(c.op_main)];
        const int producer = first + node;
        const Effect x = steps_[static_cast<std::size_t>(producer)].effects[static_cast<std::size_t>(eff)];
        if (!unify_fluents(x.fluent, o.lit.fluent) || !establish_value(x.value, o.lit.op, o.lit.value)) return false;
        constrain(producer, o.step, ends_before_start, changed);
        for (int t : o.after) constrain(t, producer, ends_before_end, changed);
        if (!propagate(changed)) return false;
        add_link(producer, eff, o.step, o.lit, !o.after.empty());
        return true;
      }
      default: return false;
    }
  }

  bool unify_fluents(const Fluent& a, const Fluent& b) {
    if (a.attr != b.attr || a.args.size() != b.args.size()) return false;
    for (std::size_t i = 0; i < a.args.size(); ++i) {
      if (!unify(a.args[i], b.args[i])) return false;
    }
    return true;
  }

  // --- threats --------------------------------------------------------------------------------

  // A primitive's conditions must hold while it runs, so a threat is harmless only once the
  // consumer has ended (it may end with it: effects at the same instant come after); a task's
  // hold as it starts, and its own subtasks change them.
  Relation protected_until(int consumer) const {
    return steps_[static_cast<std::size_t>(consumer)].primitive ? ends_no_earlier : ends_after_start;
  }

  // The effect of step t that may defeat the link, or -1.
  int threat_effect(const Threat& th) const {
    const CausalLink& k = links_[static_cast<std::size_t>(th.link)];
    if (!k.active || th.step == k.producer || th.step == k.consumer) return -1;
    const PlanStep& t = steps_[static_cast<std::size_t>(th.step)];
    for (std::size_t e = 0; e < t.effects.size(); ++e) {
      const Effect& x = t.effects[e];
      if (!possibly_same(x.fluent, k.condition.fluent)) continue;
      if (necessarily_satisfies(x.value, k.condition.op, k.condition.value)) continue;
      const bool before = k.producer != init_step && within(rel(th.step, k.producer), ends_before_end);
      const bool after = within(rel(th.step, k.consumer), protected_until(k.consumer));
      if (before || after) continue;
      return static_cast<int>(e);
    }
    return -1;
  }

  std::vector<Choice> alternatives_threat(const Threat& th) {
    std::vector<Choice> out;
    const CausalLink& k = links_[static_cast<std::size_t>(th.link)];
    const Effect& x = steps_[static_cast<std::size_t>(th.step)].effects[static_cast<std::size_t>(threat_effect(th))];
    // Promotion first: it keeps the threat after the consumer and the most parallelism.
    out.push_back(Choice{Choice::Kind::promote, 0, -1, {}, 0, nullptr, 0, {}, {}});
    if (k.producer != init_step) out.push_back(Choice{Choice::Kind::demote, 0, -1, {}, 0, nullptr, 0, {}, {}});
    for (std::size_t i = 0; i < x.fluent.args.size(); ++i) {
      if (!(resolve(x.fluent.args[i]) == resolve(k.condition.fluent.args[i]))) {
        out.push_back(Choice{Choice::Kind::separate, 0, -1, {}, 0, nullptr, 0, x.fluent.args[i], k.condition.fluent.args[i]});
      }
    }
    if (k.condition.op == Op::eq && possibly_equal(x.value, k.condition.value)) {
      out.push_back(Choice{Choice::Kind::codesignate, 0, -1, {}, 0, nullptr, 0, x.value, k.condition.value});
    }
    // Not against a link that already gives a condition a white knight reopened: two clobberers
    // undoing each other's work would otherwise call for white knights without end.
    if (!k.rescue) out.push_back(Choice{Choice::Kind::white_knight, 0, -1, {}, 0, nullptr, 0, {}, {}});
    return out;
  }

  bool apply_threat(std::size_t i, const Choice& c) {
    const Threat th = threats_[i];
    set_threat_done(i);
    const CausalLink k = links_[static_cast<std::size_t>(th.link)];
    std::vector<temporal::Edge> changed;
    Resolution r{Resolution::Kind::promotion, th.step, th.link};
    switch (c.kind) {
      case Choice::Kind::promote: constrain(th.step, k.consumer, protected_until(k.consumer), changed); break;
      case Choice::Kind::demote:
        r.kind = Resolution::Kind::demotion;
        constrain(th.step, k.producer, ends_before_end, changed);
        break;
      case Choice::Kind::separate:
        r.kind = Resolution::Kind::separation;
        if (!keep_apart(c.a, c.b)) return false;
        break;
      case Choice::Kind::codesignate:
        r.kind = Resolution::Kind::codesignation;
        if (!unify(c.a, c.b)) return false;
        break;
      case Choice::Kind::white_knight: {
        r.kind = Resolution::Kind::white_knight;
        journal_.push_back({Undo::link_active, static_cast<std::uint32_t>(th.link), 1U, {}, nullptr});
        links_[static_cast<std::size_t>(th.link)].active = false;
        std::vector<int> after;
        for (const Open& o : open_) {
          if (o.step == k.consumer && o.done && o.lit.fluent == k.condition.fluent && o.lit.value == k.condition.value) after = o.after;
        }
        after.push_back(th.step);
        add_open(k.consumer, k.condition, is_precondition(k), std::move(after));
        break;
      }
      default: return false;
    }
    if (!propagate(changed)) return false;
    resolutions_.push_back(r);
    return true;
  }

  bool is_precondition(const CausalLink& k) const {
    const PlanStep& c = steps_[static_cast<std::size_t>(k.consumer)];
    return std::any_of(c.preconditions.begin(), c.preconditions.end(), [&](const Literal& l) {
      return l.fluent == k.condition.fluent && l.value == k.condition.value && l.op == k.condition.op;
    });
  }

  // --- clashes: two writes at one instant ---------------------------------------------------------

  static bool writes_common_attribute(const PlanStep& a, const PlanStep& b) {
    return std::any_of(a.effects.begin(), a.effects.end(), [&](const Effect& x) {
      return std::any_of(b.effects.begin(), b.effects.end(), [&](const Effect& y) { return x.fluent.attr == y.fluent.attr; });
    });
  }

  // The effects of the clash's steps that may give one fluent different values at one instant,
  // or (-1, -1). Effects hold from a step's end, so only steps that may end together clash.
  std::pair<int, int> clash_effects(const Clash& c) const {
    if ((rel(c.a, c.b) & ends_together).is_empty()) return {-1, -1};
    const PlanStep& a = steps_[static_cast<std::size_t>(c.a)];
    const PlanStep& b = steps_[static_cast<std::size_t>(c.b)];
    for (std::size_t i = 0; i < a.effects.size(); ++i) {
      for (std::size_t j = 0; j < b.effects.size(); ++j) {
        const Effect& x = a.effects[i];
        const Effect& y = b.effects[j];
        if (possibly_same(x.fluent, y.fluent) && !(resolve(x.value) == resolve(y.value))) {
          return {static_cast<int>(i), static_cast<int>(j)};
        }
      }
    }
    return {-1, -1};
  }

  // Either ends first (the older step first: it was planned as the earlier), or the fluents
  // are kept apart, or the values made one.
  std::vector<Choice> alternatives_clash(const Clash& c) const {
    std::vector<Choice> out;
    const auto [i, j] = clash_effects(c);
    const Effect& x = steps_[static_cast<std::size_t>(c.a)].effects[static_cast<std::size_t>(i)];
    const Effect& y = steps_[static_cast<std::size_t>(c.b)].effects[static_cast<std::size_t>(j)];
    Choice first{Choice::Kind::ends_first, 0, -1, {}, 0, nullptr, 0, {}, {}, c.a, c.b};
    out.push_back(first);
    std::swap(first.first, first.second);
    out.push_back(first);
    for (std::size_t k = 0; k < x.fluent.args.size(); ++k) {
      if (!(resolve(x.fluent.args[k]) == resolve(y.fluent.args[k]))) {
        out.push_back(Choice{Choice::Kind::separate, 0, -1, {}, 0, nullptr, 0, x.fluent.args[k], y.fluent.args[k], 0, 0});
      }
    }
    if (possibly_equal(x.value, y.value)) {
      out.push_back(Choice{Choice::Kind::codesignate, 0, -1, {}, 0, nullptr, 0, x.value, y.value, 0, 0});
    }
    return out;
  }

  bool apply_clash(std::size_t i, const Choice& ch) {
    const Clash c = clashes_[i];
    const auto [ei, ej] = clash_effects(c);
    set_clash_done(i);
    Interference r{Interference::Kind::ordered, c.a, c.b, ei, ej};
    std::vector<temporal::Edge> changed;
    switch (ch.kind) {
      case Choice::Kind::ends_first:
        constrain(ch.first, ch.second, ends_before_end, changed);
        if (ch.first != c.a) r.first = c.b, r.second = c.a, std::swap(r.first_effect, r.second_effect);
        break;
      case Choice::Kind::separate:
        r.kind = Interference::Kind::separation;
        if (!keep_apart(ch.a, ch.b)) return false;
        break;
      case Choice::Kind::codesignate:
        r.kind = Interference::Kind::codesignation;
        if (!unify(ch.a, ch.b)) return false;
        break;
      default: return false;
    }
    if (!propagate(changed)) return false;
    interferences_.push_back(r);
    return true;
  }

  // --- flaw selection -------------------------------------------------------------------------

  // Threats first (they only narrow), then binding constraints, then the open condition with
  // the fewest ways to achieve it (least-cost flaw repair: a forced or impossible choice is
  // made before any free one, so an early binding does not pick among objects blindly), the
  // newest of equals, which finishes the work around one step before starting another.
  // A threat that exists only because variables may still name the same object waits until
  // the open conditions are worked on (delayed separable threats): their bindings usually
  // make it moot, and resolving it early would order steps for a clash that never happens
  // (`release(board-7)` put after `release(New?)` while New? could still be board-7).
  Flaw select() {
    std::optional<std::size_t> separable;
    for (std::size_t i = 0; i < threats_.size(); ++i) {
      if (threats_[i].done) continue;
      const int e = threat_effect(threats_[i]);
      if (e < 0) {
        set_threat_done(i);  // no longer possible: orders and bindings only narrow
        continue;
      }
      const Threat& th = threats_[i];
      const Fluent& written = steps_[static_cast<std::size_t>(th.step)].effects[static_cast<std::size_t>(e)].fluent;
      if (!necessarily_same(written, links_[static_cast<std::size_t>(th.link)].condition.fluent)) {
        if (!separable) separable = i;
        continue;
      }
      return {Flaw::Kind::threat, i};
    }
    std::optional<std::size_t> best;
    std::size_t best_count = ~std::size_t{0};
    for (std::size_t i = open_.size(); i-- > 0;) {
      const Open& o = open_[i];
      if (o.done) continue;
      if (o.lit.binding) return {Flaw::Kind::open, i};
      const std::size_t n = count_alternatives(o, best_count);
      if (n < best_count) {
        best = i, best_count = n;
        if (n == 0) break;
      }
    }
    if (best && best_count != deferred) return {Flaw::Kind::open, *best};
    if (separable) return {Flaw::Kind::threat, *separable};
    // Clashes once every condition that can be worked on is: the links and threat resolutions
    // decide most of them, and an order chosen before them is a guess.
    for (std::size_t i = 0; i < clashes_.size(); ++i) {
      if (clashes_[i].done) continue;
      if (clash_effects(clashes_[i]).first < 0) {
        set_clash_done(i);  // no longer possible
        continue;
      }
      return {Flaw::Kind::clash, i};
    }
    if (best) return {Flaw::Kind::open, *best};
    return {};
  }

  // How hard `o` is to achieve now: the number of effects already in the plan and of initial
  // facts that could give it; failing those, 1000 plus the number of operators that could be
  // inserted for it (a choice between insertions commits more than any reuse), or 1 if only
  // one operator can (forced). A condition nothing can give now, but that a side effect of some
  // action may write, is deferred: a step inserted for another reason may give it (pcb's push
  // needs its slot free, which only pulling the old board does, as a side effect). It is taken
  // up last. One that no action can write is a dead end: 0.
  std::size_t count_alternatives(const Open& o, std::size_t cap) {
    std::size_t n = 0;
    const Literal& l = o.lit;
    for (std::size_t s = steps_.size(); s-- > 2 && n < cap;) {
      for (const Effect& x : steps_[s].effects) n += step_gives(s, x, o) ? 1 : 0;
    }
    if (o.after.empty() && n < cap) {
      if (auto it = facts_.find(l.fluent.attr); it != facts_.end()) {
        for (const auto& [f, v] : it->second) {
          if (fact_gives(f, v, l) && ++n >= cap) break;
        }
      }
    }
    if (n > 0) return n;
    if (!may_be_written(l)) return 0;  // no action writes such a value: a dead end, taken at once
    if (cap <= 1) return cap;          // an insertion at best: no better than what is found
    if (!o.precondition) {
      const Operator* last = nullptr;
      bool capped = false;
      visit_givers(l, [&](const Operator* op, int) {
        if (op == last) return true;  // another main effect of the same operator
        last = op;
        if (++n > 1 && cap <= 1000) capped = true;
        return !capped;
      });
      if (capped) return cap;
      if (n == 1) return 1;  // forced: one operator only, as committed as a single reuse
      if (n > 0) return 1000 + n;
    }
    return deferred;
  }

  // Some effect of some action may give `l`'s fluent a value that satisfies it.
  bool may_be_written(const Literal& l) const {
    auto it = written_.find(l.fluent.attr);
    if (it == written_.end()) return false;
    const Term want = resolve(l.value);
    const Term target = l.fluent.args.size() == 1 ? resolve(l.fluent.args[0]) : Term::var(0);
    return std::any_of(it->second.begin(), it->second.end(), [&](const Writer& w) {
      if (w.value && !want.is_var() && !satisfies(d_.constants, *w.value, l.op, want.id)) return false;
      if (target.is_var()) return true;
      if (w.object) return *w.object == target.id;
      return !w.of || has_characteristic(d_, target.id, w.of);
    });
  }

  // True if achieving `l` for `step` by a new step would repeat a condition that a step the
  // chain of reasons leads back to was inserted for: a backward search going round in a loop.
  bool loops(int step, const Literal& l) const {
    for (int s = step, guard = 0; s >= 2 && guard < 10'000; ++guard) {
      int top = s;
      while (steps_[static_cast<std::size_t>(top)].parent >= 0) top = steps_[static_cast<std::size_t>(top)].parent;
      const int reason = steps_[static_cast<std::size_t>(top)].reason;
      if (reason < 0 || static_cast<std::size_t>(reason) >= links_.size()) return false;
      const CausalLink& k = links_[static_cast<std::size_t>(reason)];
      if (k.condition.op == l.op && necessarily_same(k.condition.fluent, l.fluent) &&
          resolve(k.condition.value) == resolve(l.value)) {
        return true;
      }
      s = k.consumer;
    }
    return false;
  }

  std::string describe(const Open& o, const Plan& p) const {
    return fmt::format("{} for {}", to_string(d_, p, o.lit), steps_[static_cast<std::size_t>(o.step)].name);
  }

  // --- the search -----------------------------------------------------------------------------

  std::vector<Choice> alternatives(const Flaw& f) {
    switch (f.kind) {
      case Flaw::Kind::open: return alternatives_open(f.index);
      case Flaw::Kind::threat: return alternatives_threat(threats_[f.index]);
      case Flaw::Kind::clash: return alternatives_clash(clashes_[f.index]);
      case Flaw::Kind::none: break;
    }
    return {};
  }

  bool apply(const Flaw& f, const Choice& c) {
    switch (f.kind) {
      case Flaw::Kind::open: return apply_open(f.index, c);
      case Flaw::Kind::threat: return apply_threat(f.index, c);
      case Flaw::Kind::clash: return apply_clash(f.index, c);
      case Flaw::Kind::none: break;
    }
    return false;
  }

  std::string clash_text(const Clash& c, const Plan& p) const {
    const auto [i, j] = clash_effects(c);
    const PlanStep& a = steps_[static_cast<std::size_t>(c.a)];
    const PlanStep& b = steps_[static_cast<std::size_t>(c.b)];
    if (i < 0) return fmt::format("{} and {} writing at one instant", a.name, b.name);
    return fmt::format("{} writing {} and {} writing {} at one instant", a.name,
                       to_string(d_, p, a.effects[static_cast<std::size_t>(i)]), b.name,
                       to_string(d_, p, b.effects[static_cast<std::size_t>(j)]));
  }

  // The frames (by depth in the search stack) whose choices explain a failure: every frame
  // below `prefix`, and `extra`.
  struct Conflicts {
    std::size_t prefix = 0;
    std::set<std::size_t> extra;
    void add(std::size_t f) {
      if (f >= prefix) extra.insert(f);
    }
    void add_all_below(std::size_t k) {
      prefix = std::max(prefix, k);
      extra.erase(extra.begin(), extra.lower_bound(prefix));
    }
    void merge(const Conflicts& o) {
      add_all_below(o.prefix);
      for (std::size_t f : o.extra) add(f);
    }
    [[nodiscard]] std::optional<std::size_t> deepest() const {
      if (!extra.empty()) return *extra.rbegin();
      if (prefix > 0) return prefix - 1;
      return std::nullopt;
    }
    void remove(std::size_t h) {  // h is the deepest
      if (!extra.empty() && *extra.rbegin() == h) extra.erase(h);
      else if (prefix == h + 1) prefix = h;
    }
  };

  struct Frame {
    Mark mark;
    Flaw flaw;
    std::vector<Choice> choices;
    std::size_t next = 0;
    Conflicts conflicts;  ///< of the choices tried so far that failed
  };

  // The frame of `stack` whose choice added the entry `index` of the list a mark measures with
  // `field`, or nullopt if the setup did.
  template <class Field>
  static std::optional<std::size_t> owner(const std::vector<Frame>& stack, Field field, std::size_t index) {
    auto it = std::upper_bound(stack.begin(), stack.end(), index,
                               [&](std::size_t i, const Frame& f) { return i < f.mark.*field; });
    if (it == stack.begin()) return std::nullopt;
    return static_cast<std::size_t>(it - stack.begin() - 1);
  }

  // Why open condition i, for which nothing in the plan, the initial state or the library can
  // give a satisfying value, cannot be achieved: the frame that made the condition and those
  // that bound its terms (the classes of its variables, their values, restrictions and
  // non-codesignations). As long as those choices stand, no other choice can help: no action
  // writes such a value, and bindings only narrow. Otherwise (nullopt), every frame may matter.
  std::optional<Conflicts> explain_dead_end(const std::vector<Frame>& stack, std::size_t i) const {
    const Open& o = open_[i];
    if (o.lit.binding || may_be_written(o.lit)) return std::nullopt;
    Conflicts c;
    if (auto f = owner(stack, &Mark::open, i)) c.add(*f);
    std::set<VarId> chain;
    std::vector<Term> roots;
    auto walk = [&](Term t) {
      if (!t.is_var()) return;
      VarId u = t.id;
      while (parent_[u] != u) chain.insert(u), u = parent_[u];
      chain.insert(u);
      roots.push_back(resolve(t));
    };
    for (const Term& t : o.lit.fluent.args) walk(t);
    walk(o.lit.value);
    if (chain.empty() || stack.empty()) return c;
    for (std::size_t j = stack.front().mark.journal; j < journal_.size(); ++j) {
      const Entry& e = journal_[j];
      const bool binding = e.kind == Undo::parent || e.kind == Undo::value || e.kind == Undo::restriction;
      if (binding && chain.count(e.index)) {
        if (auto f = owner(stack, &Mark::journal, j)) c.add(*f);
      }
    }
    for (std::size_t j = stack.front().mark.neq; j < neq_.size(); ++j) {
      const Term a = resolve(neq_[j].first), b = resolve(neq_[j].second);
      if (std::any_of(roots.begin(), roots.end(), [&](const Term& r) { return r == a || r == b; })) {
        if (auto f = owner(stack, &Mark::neq, j)) c.add(*f);
      }
    }
    return c;
  }

  std::string trace_text(const Frame& f, const Choice& c) const {
    Plan p = snapshot();
    std::string flaw;
    if (f.flaw.kind == Flaw::Kind::open) {
      flaw = describe(open_[f.flaw.index], p);
    } else if (f.flaw.kind == Flaw::Kind::clash) {
      flaw = clash_text(clashes_[f.flaw.index], p);
    } else {
      const Threat& t = threats_[f.flaw.index];
      flaw = fmt::format("threat {} to {}", steps_[static_cast<std::size_t>(t.step)].name,
                         to_string(d_, p, links_[static_cast<std::size_t>(t.link)].condition));
    }
    static constexpr const char* kinds[] = {"reuse",       "initial",      "insert", "demote",    "promote",   "separate",
                                            "codesignate", "white knight", "bind",   "end first", "insertions"};
    std::string how = kinds[static_cast<int>(c.kind)];
    if (c.kind == Choice::Kind::insert) how += " " + c.op->name;
    if (c.kind == Choice::Kind::reuse) how += " " + steps_[static_cast<std::size_t>(c.producer)].name;
    if (c.kind == Choice::Kind::ends_first) how += " " + steps_[static_cast<std::size_t>(c.first)].name;
    return fmt::format("[{}/{}] {}: {}", f.next, f.choices.size(), flaw, how);
  }

  bool out_of_limits(std::string& why) {
    if (stats_.nodes >= limits_.max_nodes) {
      why = fmt::format("the search-node limit ({}) was reached", limits_.max_nodes);
      return true;
    }
    if (limits_.timeout.count() > 0 && (stats_.nodes & 0x3FU) == 0 && std::chrono::steady_clock::now() >= deadline_) {
      why = fmt::format("the time limit ({} ms) was reached", limits_.timeout.count());
      return true;
    }
    return false;
  }

  // Keeps the plan as it stands as the nearest partial plan: `f` is the flaw it is stuck on
  // (a dead end), or the one it would have worked on next (a limit stopped the search).
  void remember_nearest(const Flaw& f, bool dead_end = true) {
    best_ = snapshot();
    best_open_.clear();
    for (const Open& o : open_) {
      if (!o.done) best_open_.push_back(describe(o, best_));
    }
    if (f.kind == Flaw::Kind::open) {
      const Open& o = open_[f.index];
      nearest_failure_ = dead_end ? fmt::format("no step can achieve {}{}", describe(o, best_),
                                                o.precondition ? " (a precondition: it must already hold)" : "")
                                  : fmt::format("the next condition to achieve was {}", describe(o, best_));
    } else if (f.kind == Flaw::Kind::threat) {
      const Threat& t = threats_[f.index];
      const std::string step = steps_[static_cast<std::size_t>(t.step)].name;
      const std::string cond = to_string(d_, best_, links_[static_cast<std::size_t>(t.link)].condition);
      nearest_failure_ = dead_end ? fmt::format("{} could defeat {} and no resolution holds", step, cond)
                                  : fmt::format("the next threat to resolve was {} to {}", step, cond);
    } else if (f.kind == Flaw::Kind::clash) {
      nearest_failure_ = fmt::format("{}{}", dead_end ? "" : "the next conflict to resolve was ", clash_text(clashes_[f.index], best_));
    } else {
      nearest_failure_.clear();
    }
  }

  PlanResult::Status search(PlanResult& out) {
    if (!perform_ok_) {
      out.failure = failure_;
      out.plan = snapshot();
      return PlanResult::Status::no_plan;
    }
    std::vector<Frame> stack;
    std::size_t best_depth = 0;
    while (true) {
      std::string why;
      if (out_of_limits(why)) {
        out.limit = why;
        if (best_.steps.empty() || stack.size() + 1 > best_depth) remember_nearest(select(), false);
        out.plan = best_;
        out.failure = nearest_failure_;
        return PlanResult::Status::limit;
      }
      Flaw f = select();
      bool descend = true;
      if (f.kind == Flaw::Kind::none) {
        if (finish(out)) return PlanResult::Status::found;
        descend = false;  // not groundable or not executable: try other choices
      }
      // Backjumping (conflict-directed): a failure explained by some frames goes back to the
      // deepest of them, handing it the rest of the explanation; the frames in between are
      // skipped, since no choice of theirs could help. An unexplained failure blames every frame
      // below, which is chronological backtracking.
      auto fail_with = [&](Conflicts c) {
        const std::optional<std::size_t> h = c.deepest();
        const std::size_t to = h ? *h + 1 : 0;
        stats_.backtracks += stack.size() - to;
        stack.resize(to);
        if (!h) return;
        c.remove(*h);
        stack.back().conflicts.merge(c);
      };
      if (!descend && !stack.empty()) stack.back().conflicts.add_all_below(stack.size() - 1);
      if (descend) {
        Frame fr{mark(), f, alternatives(f), 0, {}};
        if (fr.choices.empty()) {
          if (trace_) {
            const std::string what = f.kind == Flaw::Kind::open ? describe(open_[f.index], snapshot()) : "a threat or clash";
            std::fprintf(stderr, "%*sdead end: nothing achieves %s\n", static_cast<int>(stack.size() + 1), "", what.c_str());
          }
          // The nearest partial plan is the deepest dead end. It is copied only there: a copy at
          // every deeper node would cost as much as the search.
          if (stack.size() + 1 > best_depth) {
            best_depth = stack.size() + 1;
            remember_nearest(f);
          }
          std::optional<Conflicts> why_not = f.kind == Flaw::Kind::open ? explain_dead_end(stack, f.index) : std::nullopt;
          if (!why_not) {
            why_not.emplace();
            why_not->add_all_below(stack.size());
          }
          fail_with(std::move(*why_not));
        } else {
          stack.push_back(std::move(fr));
        }
      }
      // Take the next choice of the newest frame with one left.
      bool applied = false;
      while (!stack.empty() && !applied) {
        Frame& top = stack.back();
        rollback(top.mark);
        if (top.next == top.choices.size()) {
          // Its alternatives were those the plan above it allowed: another choice there may
          // allow more, or not raise this flaw at all. So an exhausted frame blames every frame
          // below; only the frames between a dead end and its explanation are skipped.
          Conflicts c = std::move(top.conflicts);
          c.add_all_below(stack.size() - 1);
          stack.pop_back();
          ++stats_.backtracks;
          fail_with(std::move(c));
          continue;
        }
        if (top.choices[top.next].kind == Choice::Kind::insertions) {
          top.choices.erase(top.choices.begin() + static_cast<std::ptrdiff_t>(top.next));
          add_insertions(top.flaw.index, top.choices);
          continue;
        }
        const Choice& c = top.choices[top.next++];
        ++stats_.nodes;
        const std::string what = trace_ ? trace_text(top, c) : std::string();
        applied = apply(top.flaw, c);
        if (trace_) std::fprintf(stderr, "%*s%s%s\n", static_cast<int>(stack.size()), "", what.c_str(), applied ? "" : "  FAILED");
        if (!applied) {
          rollback(top.mark);
          top.conflicts.add_all_below(stack.size() - 1);
        }
      }
      if (!applied) {
        out.plan = best_.steps.empty() ? snapshot() : best_;
        out.failure = nearest_failure_.empty() ? "every way of achieving the goal fails" : nearest_failure_;
        return PlanResult::Status::no_plan;
      }
    }
  }

  // Grounds the remaining variables (each to the first object its class allows) and has the
  // checker execute the plan; false if either fails.
  bool finish(PlanResult& out) {
    const Mark m = mark();
    std::vector<Term> classes;
    for (VarId v = 0; v < vars_.vars.size(); ++v) classes.push_back(resolve(Term::var(v)));
    std::vector<std::pair<Term, Term>> distinct;
    for (const auto& [a, b] : neq_) {
      const Term ra = resolve(a), rb = resolve(b);
      if (ra.is_var() || rb.is_var()) distinct.emplace_back(ra, rb);
    }
    for (VarId v = 0; v < vars_.vars.size(); ++v) {
      Term r = resolve(Term::var(v));
      if (!r.is_var()) continue;
      bool bound = false;
      for (const model::Instance* x : w_.objects) {
        if (restriction_[r.id] && !x->has(restriction_[r.id])) continue;
        const Mark before = mark();
        if (unify(r, Term::constant(d_.constants.object(x)))) {
          bound = true;
          break;
        }
        rollback(before);
      }
      if (!bound) {
        rollback(m);
        if (nearest_failure_.empty()) nearest_failure_ = fmt::format("nothing can be {}", vars_.vars[v].name);
        return false;
      }
    }
    Plan p = snapshot();
    std::vector<GroundCondition> goals;
    GroundPlan g = ground(d_, p, &goals);
    CheckResult c = check_plan(d_, w_.initial, g, goals);
    if (!c.ok) {
      rollback(m);
      if (nearest_failure_.empty()) nearest_failure_ = "a complete plan failed the check: " + c.failure;
      return false;
    }
    p.classes = std::move(classes);
    p.distinct = std::move(distinct);
    out.plan = std::move(p);
    out.check = c;
    return true;
  }

  Plan snapshot() const {
    Plan p;
    p.steps = steps_;
    p.links = links_;
    p.resolutions = resolutions_;
    p.interferences = interferences_;
    p.network = net_;
    p.vars = vars_;
    for (VarId v = 0; v < vars_.vars.size(); ++v) p.values.push_back(resolve(Term::var(v)));
    return p;
  }

  Domain& d_;
  const World& w_;
  PlannerLimits limits_;
  std::chrono::steady_clock::time_point deadline_;
  PlanStats stats_;
  bool trace_ = false;

  std::map<Symbol, std::vector<std::pair<Fluent, ConstId>>> facts_;
  std::map<Symbol, std::vector<const Operator*>> by_attr_;
  std::map<Symbol, Givers> givers_;
  /// An effect of some characteristic's constraint, as far as it is known without a plan: the
  /// value it writes (if a constant) and on what (the patient, so an object having `of`; one
  /// object; or, through a longer path, anything).
  struct Writer {
    std::optional<ConstId> value;
    const model::Characteristic* of = nullptr;
    std::optional<ConstId> object;
  };
  std::map<Symbol, std::vector<Writer>> written_;  ///< by the attribute written
  std::deque<Operator> ops_;
  std::map<const model::Task*, Operator> typed_;
  bool perform_ok_ = true;
  std::string failure_, nearest_failure_;
  Plan best_;
  std::vector<std::string> best_open_;

  std::vector<PlanStep> steps_;
  std::vector<CausalLink> links_;
  std::vector<Open> open_;
  std::map<Symbol, std::vector<std::size_t>> open_by_attr_;  ///< indices into open_, by attribute
  std::vector<Threat> threats_;
  std::vector<Clash> clashes_;
  std::vector<Interference> interferences_;
  std::vector<Resolution> resolutions_;
  VarSpace vars_;
  std::vector<VarId> parent_;
  std::vector<std::optional<ConstId>> value_;
  std::vector<const model::Characteristic*> restriction_;
  std::vector<std::pair<Term, Term>> neq_;
  temporal::Network net_;
  temporal::Trail trail_;
  temporal::PathConsistency pc_;
  std::vector<Entry> journal_;
};

}  // namespace

PlanResult make_plan(Domain& d, const World& world, const PlannerLimits& limits) {
  return Search(d, world, limits).run();
}

namespace {

// A term as the plan binds it: the constant of its variable's class, or the class's variable.
Term bound(const Plan& p, Term t) { return t.is_var() && t.id < p.values.size() ? p.values[t.id] : t; }

Fluent bound(const Plan& p, Fluent f) {
  for (Term& t : f.args) t = bound(p, t);
  return f;
}

}  // namespace

std::string to_string(const Domain& d, const Plan& p, const Term& t) { return to_string(d, p.vars, bound(p, t)); }

std::string to_string(const Domain& d, const Plan& p, const Literal& l) {
  Literal b = l;
  b.fluent = bound(p, b.fluent);
  b.value = bound(p, b.value);
  return to_string(d, p.vars, b);
}

std::string to_string(const Domain& d, const Plan& p, const Effect& e) {
  Effect b = e;
  b.fluent = bound(p, b.fluent);
  b.value = bound(p, b.value);
  return to_string(d, p.vars, b);
}

std::string call_text(const Domain& d, const Plan& p, const PlanStep& s) {
  std::string out = s.task ? s.task->name : s.primitive ? s.primitive->name : s.name;
  out += "(";
  for (std::size_t i = 0; i < s.args.size(); ++i) out += (i ? ", " : "") + to_string(d, p, s.args[i]);
  return out + ")";
}

GroundPlan ground(const Domain& d, const Plan& p, std::vector<GroundCondition>* goals) {
  auto condition = [&](const Literal& l) {
    GroundCondition c;
    c.fluent = bound(p, l.fluent);
    c.op = l.op;
    c.value = bound(p, l.value).id;
    c.binding = l.binding;
    if (l.binding) c.lhs = bound(p, l.fluent.args.at(0)).id;
    c.text = to_string(d, p, l);
    return c;
  };
  GroundPlan g;
  g.network = p.network;
  for (std::size_t i = 0; i < p.steps.size(); ++i) {
    const PlanStep& s = p.steps[i];
    GroundStep gs;
    gs.name = i < 2 ? s.name : s.name + " " + call_text(d, p, s);
    gs.maintained = s.primitive != nullptr;
    if (i != 1) {  // the goal's conditions are checked at the end, after every effect
      for (const Literal& l : s.subgoals) gs.conditions.push_back(condition(l));
      for (const Literal& l : s.preconditions) gs.conditions.push_back(condition(l));
    }
    for (const Effect& x : s.effects) gs.effects.emplace_back(bound(p, x.fluent), bound(p, x.value).id);
    g.steps.push_back(std::move(gs));
  }
  if (goals) {
    for (const Literal& l : p.steps.at(1).subgoals) goals->push_back(condition(l));
  }
  return g;
}

}  // namespace aip::planner
