// Grounding by semi-naive forward chaining: each atom, when taken from the queue, is joined
// with the atoms taken before it, so every binding is found once its last atom arrives.
#include "aip/statespace/ground.hpp"

#include <algorithm>
#include <deque>
#include <unordered_map>
#include <unordered_set>

#include "aip/statespace/detail/atom_table.hpp"

namespace aip::statespace {

namespace {

using planner::ConstId;
using planner::Fluent;
using planner::Literal;
using planner::Term;

constexpr ConstId unbound = ~ConstId{0};

// A schema prepared for joining: which preconditions are atoms to match, which are checks.
struct Prepared {
  std::vector<std::size_t> positive;  // indices of `p(…) = yes` preconditions
  std::vector<std::vector<bool>> member;  // per parameter, per object slot: of its type
};

class Grounder {
 public:
  Grounder(const pddl::Task& t, std::chrono::steady_clock::time_point deadline, std::size_t max_actions)
      : t_(t), deadline_(deadline), max_actions_(max_actions) {}

  GroundResult run() {
    changed_.assign(t_.symbols.size(), false);
    for (const pddl::Schema& s : t_.schemas) {
      for (const planner::Effect& e : s.effects) changed_[e.fluent.attr] = true;
    }
    prepare();
    for (const Fluent& f : t_.init) {
      bool fresh = false;
      AtomId a = reach_.intern(f, fresh);
      if (fresh) queue_.push_back(a);
      if (!changed_[f.attr]) static_init_.insert(a);
    }
    for (std::uint32_t s = 0; s < t_.schemas.size(); ++s) {
      if (prep_[s].positive.empty()) {
        std::vector<ConstId> b(t_.schemas[s].params.size(), unbound);
        join(s, b, 0, ~std::size_t{0});
      }
    }
    flush();
    while (!queue_.empty() && stopped_ == Limit::none) {
      AtomId a = queue_.front();
      queue_.pop_front();
      taken_.resize(std::max<std::size_t>(taken_.size(), a + 1), false);
      taken_[a] = true;
      trigger(a);
      flush();
    }
    return finish();
  }

 private:
  void prepare() {
    triggers_.resize(t_.symbols.size());
    for (std::uint32_t s = 0; s < t_.schemas.size(); ++s) {
      const pddl::Schema& sc = t_.schemas[s];
      Prepared p;
      for (std::size_t i = 0; i < sc.precondition.size(); ++i) {
        const Literal& l = sc.precondition[i];
        if (!l.binding && l.value.id == t_.yes) {
          p.positive.push_back(i);
          triggers_[l.fluent.attr].push_back({s, i});
        }
      }
      for (const pddl::Param& param : sc.params) {
        std::vector<bool> m(t_.objects.size(), false);
        for (ConstId c : param.domain) m[t_.object_index(c)] = true;
        p.member.push_back(std::move(m));
      }
      prep_.push_back(std::move(p));
    }
  }

  // Extends binding `b` so that precondition `pre` of schema `s` matches atom `a`.
  bool unify(std::uint32_t s, std::size_t pre, AtomId a, std::vector<ConstId>& b) const {
    const Fluent& pattern = t_.schemas[s].precondition[pre].fluent;
    const Fluent& atom = reach_.atom(a);
    for (std::size_t k = 0; k < pattern.args.size(); ++k) {
      const Term& tm = pattern.args[k];
      ConstId c = atom.args[k].id;
      if (!tm.is_var()) {
        if (tm.id != c) return false;
      } else if (b[tm.id] == unbound) {
        if (!prep_[s].member[tm.id][t_.object_index(c)]) return false;
        b[tm.id] = c;
      } else if (b[tm.id] != c) {
        return false;
      }
    }
    return true;
  }

  void trigger(AtomId a) {
    for (const auto& [s, pre] : triggers_[reach_.atom(a).attr]) {
      std::vector<ConstId> b(t_.schemas[s].params.size(), unbound);
      if (unify(s, pre, a, b)) join(s, b, 0, pre);
    }
  }

  // Matches the positive preconditions from the k-th on (skipping `skip`) against taken atoms.
  void join(std::uint32_t s, std::vector<ConstId>& b, std::size_t k, std::size_t skip) {
    if (stopped_ != Limit::none) return;
    const auto& positive = prep_[s].positive;
    while (k < positive.size() && positive[k] == skip) ++k;
    if (k == positive.size()) {
      complete(s, b, 0);
      return;
    }
    const Fluent& pattern = t_.schemas[s].precondition[positive[k]].fluent;
    // Candidates: the atoms of the predicate with the first bound argument, if any.
    const std::vector<AtomId>* candidates = &reach_.of(pattern.attr);
    for (std::size_t pos = 0; pos < pattern.args.size(); ++pos) {
      const Term& tm = pattern.args[pos];
      ConstId c = tm.is_var() ? b[tm.id] : tm.id;
      if (c != unbound) {
        candidates = &reach_.with(pattern.attr, pos, c);
        break;
      }
    }
    for (std::size_t i = 0; i < candidates->size(); ++i) {
      AtomId a = (*candidates)[i];
      if (a >= taken_.size() || !taken_[a]) continue;
      std::vector<ConstId> nb = b;
      if (unify(s, positive[k], a, nb)) join(s, nb, k + 1, skip);
    }
  }

  // Binds the parameters no atom binds over their types, then checks (in)equalities and
  // negative static preconditions.
  void complete(std::uint32_t s, std::vector<ConstId>& b, std::size_t v) {
    const pddl::Schema& sc = t_.schemas[s];
    while (v < b.size() && b[v] != unbound) ++v;
    if (v < b.size()) {
      for (ConstId c : sc.params[v].domain) {
        b[v] = c;
        complete(s, b, v + 1);
      }
      b[v] = unbound;
      return;
    }
    if ((++bindings_ & 255U) == 0 && std::chrono::steady_clock::now() > deadline_) stopped_ = Limit::time;
    for (const Literal& l : sc.precondition) {
      if (l.binding) {
        Literal g = t_.ground(l, b);
        if (!planner::satisfies(t_.constants, g.fluent.args[0].id, l.op, g.value.id)) return;
      } else if (l.value.id == t_.no && !changed_[l.fluent.attr]) {
        if (auto a = reach_.find(t_.ground(l.fluent, b)); a && static_init_.count(*a) != 0) return;
      }
    }
    std::vector<std::uint32_t> key(b.begin(), b.end());
    key.push_back(s);
    if (!seen_.insert(std::move(key)).second) return;
    pending_.push_back({s, b, {}, {}, {}, {}});
    if (pending_.size() + actions_.size() > max_actions_) stopped_ = Limit::memory;
  }

  // Adds the pending actions' add effects to the reachable atoms.
  void flush() {
    for (GroundAction& g : pending_) {
      for (const planner::Effect& e : t_.schemas[g.schema].effects) {
        if (e.value.id != t_.yes) continue;
        bool fresh = false;
        AtomId a = reach_.intern(t_.ground(e.fluent, g.args), fresh);
        if (fresh) queue_.push_back(a);
      }
      actions_.push_back(std::move(g));
    }
    pending_.clear();
  }

  // Renumbers the atoms of changing predicates densely and fills in the actions' atom lists.
  GroundResult finish() {
    GroundResult r;
    r.stopped = stopped_;
    GroundTask& out = r.task;
    std::vector<AtomId> dense(reach_.size(), ~AtomId{0});
    for (AtomId a = 0; a < reach_.size(); ++a) {
      if (!changed_[reach_.atom(a).attr]) continue;
      dense[a] = static_cast<AtomId>(out.atoms.size());
      out.atoms.push_back(reach_.atom(a));
    }
    out.static_facts = static_init_.size();
    auto fluent_id = [&](const Fluent& f) -> std::optional<AtomId> {
      auto a = reach_.find(f);
      if (!a || dense[*a] == ~AtomId{0}) return std::nullopt;
      return dense[*a];
    };
    for (GroundAction& g : actions_) {
      const pddl::Schema& sc = t_.schemas[g.schema];
      for (const Literal& l : sc.precondition) {
        if (l.binding || !changed_[l.fluent.attr]) continue;
        auto a = fluent_id(t_.ground(l.fluent, g.args));
        if (l.value.id == t_.yes && a) g.pre.push_back(*a);
        if (l.value.id == t_.no && a) g.pre_not.push_back(*a);  // an unreachable atom never holds
      }
      for (const planner::Effect& e : sc.effects) {
        auto a = fluent_id(t_.ground(e.fluent, g.args));
        if (!a) continue;
        (e.value.id == t_.yes ? g.add : g.del).push_back(*a);
      }
      for (auto* v : {&g.pre, &g.pre_not, &g.add, &g.del}) {
        std::sort(v->begin(), v->end());
        v->erase(std::unique(v->begin(), v->end()), v->end());
      }
      out.actions.push_back(std::move(g));
    }
    for (const Fluent& f : t_.init) {
      if (auto a = fluent_id(f)) out.init.push_back(*a);
    }
    std::sort(out.init.begin(), out.init.end());
    out.init.erase(std::unique(out.init.begin(), out.init.end()), out.init.end());
    goal(out, fluent_id);
    return r;
  }

  template <typename FluentId>
  void goal(GroundTask& out, const FluentId& fluent_id) const {
    for (const Literal& l : t_.goal) {
      if (l.binding) {
        out.goal_unreachable |= !planner::satisfies(t_.constants, l.fluent.args[0].id, l.op, l.value.id);
        continue;
      }
      auto a = reach_.find(l.fluent);
      const bool positive = l.value.id == t_.yes;
      if (!changed_[l.fluent.attr]) {
        const bool holds = a && static_init_.count(*a) != 0;
        out.goal_unreachable |= holds != positive;
        continue;
      }
      if (auto d = fluent_id(l.fluent)) {
        (positive ? out.goal : out.goal_not).push_back(*d);
      } else {
        out.goal_unreachable |= positive;  // never reached, so never true
      }
    }
  }

  const pddl::Task& t_;
  std::chrono::steady_clock::time_point deadline_;
  std::size_t max_actions_;
  std::vector<bool> changed_;  // per predicate: some action adds or deletes it
  std::vector<Prepared> prep_;
  std::vector<std::vector<std::pair<std::uint32_t, std::size_t>>> triggers_;  // per predicate: (schema, pre)
  detail::AtomTable reach_;
  std::unordered_set<AtomId> static_init_;
  std::deque<AtomId> queue_;
  std::vector<bool> taken_;
  std::vector<GroundAction> pending_;
  std::vector<GroundAction> actions_;
  std::unordered_set<std::vector<std::uint32_t>, detail::KeyHash> seen_;
  std::uint64_t bindings_ = 0;
  Limit stopped_ = Limit::none;
};

}  // namespace

std::string GroundTask::name(const pddl::Task& task, ActionId a) const {
  const GroundAction& g = actions[a];
  std::string out = "(" + task.schemas[g.schema].name;
  for (ConstId c : g.args) out += " " + task.name(c);
  return out + ")";
}

GroundResult ground(const pddl::Task& task, std::chrono::steady_clock::time_point deadline, std::size_t max_actions) {
  return Grounder(task, deadline, max_actions).run();
}

}  // namespace aip::statespace
