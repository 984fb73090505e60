// From the syntax trees to the task: names resolved to symbols and constants, types to domains.
#include "aip/pddl/task.hpp"

#include <algorithm>
#include <map>
#include <set>

#include <fmt/format.h>

namespace aip::pddl {

namespace {

using planner::Effect;
using planner::Fluent;
using planner::Literal;
using planner::Term;

constexpr std::size_t npos = ~std::size_t{0};

class Builder {
 public:
  Builder(const DomainDef& d, const ProblemDef& p, diag::DiagnosticEngine& diags) : d_(d), p_(p), diags_(diags) {}

  std::optional<Task> build() {
    t_.yes = t_.constants.boolean(true);
    t_.no = t_.constants.boolean(false);
    t_.domain_name = d_.name;
    t_.problem_name = p_.name;
    if (!p_.domain.empty() && p_.domain != d_.name) {
      diags_.report(diag::DiagId::pddl_domain_mismatch, p_.domain_where, p_.domain, d_.name);
    }
    types();
    for (const TypedName& c : d_.constants) add_object(c);
    for (const TypedName& o : p_.objects) add_object(o);
    predicates();
    for (const ActionDef& a : d_.actions) schema(a);
    for (const Atom& a : p_.init) {
      if (auto f = fluent(a, nullptr)) t_.init.push_back(*f);
    }
    for (const LiteralDef& l : p_.goal) {
      if (auto lit = literal(l, nullptr)) {
        t_.goal.push_back(*lit);
        t_.goal_where.push_back(l.where);
      }
    }
    if (errors_) return std::nullopt;
    return std::move(t_);
  }

 private:
  void error_once() { errors_ = true; }

  void types() {
    parents_["object"];
    for (const TypedName& t : d_.types) {
      if (t.name == "object") continue;
      auto& ps = parents_[t.name];
      for (const std::string& p : t.types.empty() ? std::vector<std::string>{"object"} : t.types) {
        ps.insert(p);
        parents_[p].insert("object");
      }
    }
    for (auto& [name, ps] : parents_) {
      if (name != "object") ps.insert("object");
    }
  }

  bool known_type(const std::string& type, const diag::SourceRange& where) {
    if (parents_.count(type) != 0) return true;
    diags_.report(diag::DiagId::pddl_unknown_type, where, type);
    error_once();
    return false;
  }

  // A type and all its ancestors.
  std::set<std::string> closure(const std::vector<std::string>& types) {
    std::set<std::string> out{"object"};
    std::vector<std::string> todo(types.begin(), types.end());
    while (!todo.empty()) {
      std::string t = todo.back();
      todo.pop_back();
      if (!out.insert(t).second && t != "object") continue;
      auto it = parents_.find(t);
      if (it == parents_.end()) continue;
      for (const std::string& p : it->second) {
        if (out.count(p) == 0) todo.push_back(p);
      }
    }
    return out;
  }

  void add_object(const TypedName& o) {
    for (const std::string& type : o.types) known_type(type, o.where);
    model::Value v;
    v.kind = model::Value::Kind::symbol;
    v.text = o.name;
    ConstId c = t_.constants.intern(v);
    if (t_.object_slot.size() <= c) t_.object_slot.resize(c + 1, npos);
    if (t_.object_slot[c] != npos) {
      // The same name in :constants and :objects, or twice: one object, all its types.
      auto& types = t_.object_types[t_.object_slot[c]];
      for (const std::string& ty : closure(o.types)) {
        if (std::find(types.begin(), types.end(), ty) == types.end()) types.push_back(ty);
      }
      return;
    }
    t_.object_slot[c] = t_.objects.size();
    t_.by_name.emplace(o.name, c);
    t_.objects.push_back(c);
    auto cl = closure(o.types);
    t_.object_types.emplace_back(cl.begin(), cl.end());
  }

  std::vector<ConstId> domain_of(const std::vector<std::string>& types) {
    std::vector<ConstId> out;
    for (std::size_t i = 0; i < t_.objects.size(); ++i) {
      const auto& ot = t_.object_types[i];
      bool member = types.empty();
      for (const std::string& ty : types) member = member || std::find(ot.begin(), ot.end(), ty) != ot.end();
      if (member) out.push_back(t_.objects[i]);
    }
    return out;
  }

  void predicates() {
    t_.arity.resize(std::max<std::size_t>(t_.arity.size(), 1));
    Symbol eq = t_.symbols.intern("=");
    set_arity(eq, 2);
    for (const PredicateDef& p : d_.predicates) {
      Symbol s = t_.symbols.intern(p.name);
      if (s < declared_.size() && declared_[s]) {
        diags_.report(diag::DiagId::pddl_duplicate, p.where, "predicate", p.name);
        error_once();
      }
      if (declared_.size() <= s) declared_.resize(s + 1, false);
      declared_[s] = true;
      for (const TypedName& param : p.params) {
        for (const std::string& ty : param.types) known_type(ty, param.where);
      }
      set_arity(s, p.params.size());
    }
  }

  void set_arity(Symbol s, std::size_t n) {
    if (t_.arity.size() <= s) t_.arity.resize(s + 1, npos);
    t_.arity[s] = n;
  }

  // A term: a parameter of `schema` (when given) or an object (a domain constant within one).
  std::optional<Term> term(const std::string& name, const diag::SourceRange& where, const Schema* schema) {
    if (name[0] == '?') {
      if (schema != nullptr) {
        for (std::size_t i = 0; i < schema->params.size(); ++i) {
          if (schema->params[i].name == name) return Term::var(static_cast<planner::VarId>(i));
        }
      }
      diags_.report(diag::DiagId::pddl_unknown_variable, where, name);
      error_once();
      return std::nullopt;
    }
    if (auto c = t_.object(name)) return Term::constant(*c);
    diags_.report(diag::DiagId::pddl_unknown_object, where, name, schema != nullptr ? "a constant of the domain" : "an object");
    error_once();
    return std::nullopt;
  }

  std::optional<Fluent> fluent(const Atom& a, const Schema* schema) {
    Fluent f;
    f.attr = t_.symbols.intern(a.predicate);
    bool known = a.predicate == "=" || (f.attr < declared_.size() && declared_[f.attr]);
    if (!known) {
      diags_.report(diag::DiagId::pddl_unknown_predicate, a.where, a.predicate);
      error_once();
      return std::nullopt;
    }
    if (t_.arity[f.attr] != a.args.size()) {
      diags_.report(diag::DiagId::pddl_arity, a.where, a.predicate, t_.arity[f.attr], a.args.size());
      error_once();
      return std::nullopt;
    }
    bool ok = true;
    for (std::size_t i = 0; i < a.args.size(); ++i) {
      auto tm = term(a.args[i], a.arg_where[i], schema);
      if (tm) f.args.push_back(*tm);
      ok = ok && tm.has_value();
    }
    if (!ok) return std::nullopt;
    return f;
  }

  std::optional<Literal> literal(const LiteralDef& l, const Schema* schema) {
    auto f = fluent(l.atom, schema);
    if (!f) return std::nullopt;
    Literal lit;
    if (l.atom.predicate == "=") {
      lit.binding = true;
      lit.op = l.negated ? planner::Op::ne : planner::Op::eq;
      lit.value = f->args[1];
      f->args.pop_back();
      lit.fluent = *f;
      return lit;
    }
    lit.fluent = *f;
    lit.value = Term::constant(l.negated ? t_.no : t_.yes);
    return lit;
  }

  void schema(const ActionDef& a) {
    if (!action_names_.insert(a.name).second) {
      diags_.report(diag::DiagId::pddl_duplicate, a.name_where, "action", a.name);
      error_once();
    }
    Schema s;
    s.name = a.name;
    s.where = a.where;
    for (const TypedName& p : a.params) {
      for (const std::string& ty : p.types) known_type(ty, p.where);
      for (const Param& q : s.params) {
        if (q.name == p.name) {
          diags_.report(diag::DiagId::pddl_duplicate, p.where, "parameter", p.name);
          error_once();
        }
      }
      s.params.push_back({p.name, domain_of(p.types)});
    }
    for (const LiteralDef& l : a.precondition) {
      if (auto lit = literal(l, &s)) {
        s.precondition.push_back(*lit);
        s.pre_where.push_back(l.where);
      }
    }
    for (const Atom& atom : a.del) {
      if (auto f = fluent(atom, &s)) s.effects.push_back({*f, Term::constant(t_.no), true, nullptr});
    }
    for (const Atom& atom : a.add) {
      if (auto f = fluent(atom, &s)) s.effects.push_back({*f, Term::constant(t_.yes), true, nullptr});
    }
    t_.schemas.push_back(std::move(s));
  }

  const DomainDef& d_;
  const ProblemDef& p_;
  diag::DiagnosticEngine& diags_;
  Task t_;
  std::map<std::string, std::set<std::string>> parents_;
  std::vector<bool> declared_;
  std::set<std::string> action_names_;
  bool errors_ = false;
};

}  // namespace

std::optional<ConstId> Task::object(std::string_view n) const {
  auto it = by_name.find(std::string(n));
  if (it == by_name.end()) return std::nullopt;
  return it->second;
}

std::size_t Task::object_index(ConstId c) const { return object_slot.at(c); }

std::string Task::to_string(const planner::Fluent& f) const {
  std::string out = "(" + symbols.name(f.attr);
  for (const Term& t : f.args) out += " " + (t.is_var() ? fmt::format("?{}", t.id) : name(t.id));
  return out + ")";
}

std::string Task::to_string(const planner::Literal& l) const {
  if (l.binding) {
    std::string eq = fmt::format("(= {} {})", name(l.fluent.args[0].id), name(l.value.id));
    return l.op == planner::Op::ne ? "(not " + eq + ")" : eq;
  }
  std::string atom = to_string(l.fluent);
  return l.value.id == no ? "(not " + atom + ")" : atom;
}

planner::Fluent Task::ground(const planner::Fluent& f, const std::vector<ConstId>& args) const {
  planner::Fluent g{f.attr, {}};
  g.args.reserve(f.args.size());
  for (const Term& t : f.args) g.args.push_back(Term::constant(t.is_var() ? args[t.id] : t.id));
  return g;
}

planner::Literal Task::ground(const planner::Literal& l, const std::vector<ConstId>& args) const {
  planner::Literal g = l;
  g.fluent = ground(l.fluent, args);
  if (g.value.is_var()) g.value = Term::constant(args[g.value.id]);
  return g;
}

std::optional<Task> build_task(const DomainDef& domain, const ProblemDef& problem, diag::DiagnosticEngine& diags) {
  return Builder(domain, problem, diags).build();
}

}  // namespace aip::pddl
