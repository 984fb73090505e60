// Writing an .aip problem as PDDL: names made PDDL-safe, objects typed by their
// characteristics, each (primitive, patient) pair an action whose conditions and effects are
// the patient's functional constraints, as the planner's expansion of that primitive gives them.
#include "aip/pddl/export.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include <fmt/format.h>

namespace aip::pddl {

namespace {

using planner::ConstId;
using planner::Fluent;
using planner::Literal;
using planner::Term;
using planner::VarId;

// Lower case, letters, digits, '-' and '_' (others become '_'); a name starts with a letter.
std::string sanitize(std::string_view s, bool starts_name = true) {
  std::string out;
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    out.push_back(std::isalnum(u) != 0 || c == '-' || c == '_' ? static_cast<char>(std::tolower(u)) : '_');
  }
  if (starts_name && (out.empty() || std::isalpha(static_cast<unsigned char>(out[0])) == 0)) out = "x" + out;
  return out;
}

std::string_view op_predicate(planner::Op op) {
  switch (op) {
    case planner::Op::lt: return "aip-lt";
    case planner::Op::le: return "aip-le";
    case planner::Op::gt: return "aip-gt";
    default: return "aip-ge";
  }
}

// The text of one action under construction.
struct Body {
  std::vector<std::string> params;
  std::vector<std::optional<VarId>> param_vars;
  std::vector<std::string> pre;
  std::vector<std::string> eff;
  std::vector<bool> declared;
  int aux = 0;
};

class Exporter {
 public:
  Exporter(planner::Domain& d, const planner::World& w) : d_(d), w_(w) {}

  Exported run(const std::string& name) {
    expand_all();
    find_unknowns();
    name_everything();
    for (ExportedAction& a : out_.actions) actions_text_.push_back(action(a));
    goal();
    write(name);
    return std::move(out_);
  }

 private:
  void expand_all() {
    for (const model::Primitive& p : d_.model.primitives) {
      bool any = false;
      auto add = [&](const std::vector<std::optional<ConstId>>& args, const std::string& suffix) {
        planner::Expansion e = planner::expand_primitive(d_, p, args);
        if (!e.error.empty() || e.nodes.empty() || e.nodes[0].effects.empty()) return;
        out_.actions.push_back({sanitize(p.name) + suffix, &p, std::move(e), {}});
        any = true;
      };
      if (p.patient < 0) {
        add(std::vector<std::optional<ConstId>>(p.params.size()), "");
      } else {
        for (const model::Instance* o : w_.objects) {
          std::vector<std::optional<ConstId>> args(p.params.size());
          args[static_cast<std::size_t>(p.patient)] = d_.constants.object(o);
          add(args, "--" + sanitize(o->name));
        }
      }
      if (!any) out_.skipped.push_back(p.name);
    }
  }

  // Attributes some action writes, and the objects that have no value for them: those start
  // at `aip-none`, so that the first write has an old value to delete.
  void find_unknowns() {
    for (const ExportedAction& a : out_.actions) {
      for (const planner::Effect& x : a.expansion.nodes[0].effects) written_.insert(x.fluent.attr);
    }
    for (planner::Symbol attr : written_) {
      for (const model::Instance* o : w_.objects) {
        Fluent f{attr, {Term::constant(d_.constants.object(o))}};
        if (!w_.initial.get(f)) unknown_.push_back(f);
      }
    }
  }

  void note_constant(ConstId c) {
    if (const_names_.count(c) != 0) return;
    const model::Value& v = d_.constants.value(c);
    std::string n = v.kind == model::Value::Kind::object ? sanitize(v.object->name)
                                                         : fmt::format("k{}-{}", c, sanitize(model::to_string(v), false));
    if (n.size() > 48) n.resize(48);
    const_names_[c] = n;
    out_.constants[n] = c;
    if (v.kind != model::Value::Kind::object) values_.push_back(c);
  }

  void note_literals(const std::vector<Literal>& ls) {
    for (const Literal& l : ls) {
      for (const Term& t : l.fluent.args) {
        if (!t.is_var()) note_constant(t.id);
      }
      if (!l.value.is_var()) note_constant(l.value.id);
      if (l.op != planner::Op::eq && l.op != planner::Op::ne) ops_.insert(l.op);
    }
  }

  void name_everything() {
    for (const model::Instance* o : w_.objects) note_constant(d_.constants.object(o));
    for (const auto& [f, v] : w_.initial.values()) {
      for (const Term& t : f.args) note_constant(t.id);
      note_constant(v);
    }
    for (const ExportedAction& a : out_.actions) {
      const planner::ExpansionNode& n = a.expansion.nodes[0];
      note_literals(n.subgoals);
      note_literals(n.preconditions);
      for (const planner::Effect& x : n.effects) {
        for (const Term& t : x.fluent.args) {
          if (!t.is_var()) note_constant(t.id);
        }
        if (!x.value.is_var()) note_constant(x.value.id);
      }
    }
    note_literals(w_.goals);
    // Object types: one per set of characteristics (a linearisation), named after the first.
    std::set<std::string> used{"object", "aip-value"};
    for (const model::Instance* o : w_.objects) {
      auto it = std::find_if(kinds_.begin(), kinds_.end(), [&](const Kind& k) { return k.lin == o->linearization; });
      if (it == kinds_.end()) {
        std::string base = o->linearization.empty() ? "thing" : sanitize(o->linearization.front()->name);
        std::string n = base;
        for (int i = 2; !used.insert(n).second; ++i) n = fmt::format("{}-{}", base, i);
        kinds_.push_back({o->linearization, n, {}});
        it = std::prev(kinds_.end());
      }
      it->objects.push_back(o);
    }
  }

  std::string pred(planner::Symbol s) {
    preds_.insert(s);
    return sanitize(d_.symbols.name(s));
  }

  std::string fluent_text(const Fluent& f, const std::vector<std::string>& args, const std::string& value) {
    std::string out = "(" + pred(f.attr);
    for (const std::string& a : args) out += " " + a;
    return out + " " + value + ")";
  }

  // The PDDL type of a variable: the object types whose objects have its restriction.
  std::optional<std::string> type_of(const planner::VarInfo& v) const {
    if (v.restriction == nullptr) return "object";
    std::vector<std::string> fits;
    for (const Kind& k : kinds_) {
      if (std::find(k.lin.begin(), k.lin.end(), v.restriction) != k.lin.end()) fits.push_back(k.name);
    }
    if (fits.empty()) return std::nullopt;
    if (fits.size() == 1) return fits.front();
    std::string out = "(either";
    for (const std::string& f : fits) out += " " + f;
    return out + ")";
  }

  std::string term(Body& b, const planner::VarSpace& vars, const Term& t) {
    if (!t.is_var()) return const_names_.at(t.id);
    if (b.declared.size() <= t.id) b.declared.resize(t.id + 1, false);
    if (!b.declared[t.id]) {
      b.declared[t.id] = true;
      auto type = type_of(vars.vars[t.id]);
      if (!type) ok_ = false;
      b.params.push_back(fmt::format("?v{} - {}", t.id, type.value_or("object")));
      b.param_vars.emplace_back(t.id);
    }
    return fmt::format("?v{}", t.id);
  }

  std::string aux(Body& b) {
    std::string n = fmt::format("?w{}", b.aux++);
    b.params.push_back(n);
    b.param_vars.emplace_back(std::nullopt);
    return n;
  }

  std::vector<std::string> args(Body& b, const planner::VarSpace& vars, const Fluent& f) {
    std::vector<std::string> out;
    for (const Term& t : f.args) out.push_back(term(b, vars, t));
    return out;
  }

  void none_guard(Body& b, const std::string& v) {
    if (!unknown_.empty() && v[0] == '?') b.pre.push_back("(not (= " + v + " aip-none))");
  }

  void condition(Body& b, const planner::VarSpace& vars, const Literal& l) {
    if (l.binding) {
      const std::string lhs = term(b, vars, l.fluent.args.at(0));
      const std::string rhs = term(b, vars, l.value);
      if (l.op == planner::Op::eq) b.pre.push_back("(= " + lhs + " " + rhs + ")");
      else if (l.op == planner::Op::ne) b.pre.push_back("(not (= " + lhs + " " + rhs + "))");
      else b.pre.push_back(fmt::format("({} {} {})", op_predicate(l.op), lhs, rhs));
      return;
    }
    const std::vector<std::string> a = args(b, vars, l.fluent);
    const std::string value = term(b, vars, l.value);
    if (l.op == planner::Op::eq) {
      b.pre.push_back(fluent_text(l.fluent, a, value));
      none_guard(b, value);
      return;
    }
    const std::string w = aux(b);
    b.pre.push_back(fluent_text(l.fluent, a, w));
    none_guard(b, w);
    if (l.op == planner::Op::ne) b.pre.push_back("(not (= " + w + " " + value + "))");
    else b.pre.push_back(fmt::format("({} {} {})", op_predicate(l.op), w, value));
  }

  std::string action(ExportedAction& a) {
    const planner::ExpansionNode& n = a.expansion.nodes[0];
    const planner::VarSpace& vars = a.expansion.vars;
    Body b;
    ok_ = true;
    for (const Term& t : n.args) term(b, vars, t);  // the primitive's own parameters come first
    for (const Literal& l : n.subgoals) condition(b, vars, l);
    for (const Literal& l : n.preconditions) condition(b, vars, l);
    for (const planner::Effect& x : n.effects) {
      const std::vector<std::string> fa = args(b, vars, x.fluent);
      const std::string old = aux(b);
      b.pre.push_back(fluent_text(x.fluent, fa, old));
      b.eff.push_back("(not " + fluent_text(x.fluent, fa, old) + ")");
      b.eff.push_back(fluent_text(x.fluent, fa, term(b, vars, x.value)));
    }
    a.params = b.param_vars;
    if (!ok_) return "";  // a variable no object can be: the action never applies
    return text(a.name, b);
  }

  static std::string text(const std::string& name, const Body& b) {
    std::string out = fmt::format("  (:action {}\n    :parameters (", name);
    for (std::size_t i = 0; i < b.params.size(); ++i) out += (i ? " " : "") + b.params[i];
    out += ")\n    :precondition (and";
    for (const std::string& p : b.pre) out += "\n      " + p;
    out += ")\n    :effect (and";
    for (const std::string& e : b.eff) out += "\n      " + e;
    return out + "))\n";
  }

  void goal() {
    const bool ground = std::all_of(w_.goals.begin(), w_.goals.end(), [](const Literal& l) {
      return !l.binding && l.op == planner::Op::eq && !l.value.is_var() &&
             std::none_of(l.fluent.args.begin(), l.fluent.args.end(), [](const Term& t) { return t.is_var(); });
    });
    if (ground) {
      Body b;
      for (const Literal& l : w_.goals) goal_.push_back(fluent_text(l.fluent, args(b, w_.vars, l.fluent), term(b, w_.vars, l.value)));
      return;
    }
    // Goals with variables (the object that ends up somewhere): an action that needs them all.
    Body b;
    ok_ = true;
    for (const Literal& l : w_.goals) condition(b, w_.vars, l);
    b.eff.push_back("(aip-goal-reached)");
    ExportedAction g{"aip-reach-goal", nullptr, {}, b.param_vars};
    actions_text_.push_back(text(g.name, b));
    out_.actions.push_back(std::move(g));
    goal_.push_back("(aip-goal-reached)");
    goal_action_ = true;
  }

  void write(const std::string& name) {
    // The problem first: writing its facts notes the predicates the domain declares.
    std::string& p = out_.problem;
    p = fmt::format("(define (problem {})\n  (:domain aip-{})\n  (:init", sanitize(name), sanitize(name));
    std::set<std::string> init;
    Body b;
    for (const auto& [f, v] : w_.initial.values()) init.insert(fluent_text(f, args(b, w_.vars, f), const_names_.at(v)));
    for (const Fluent& f : unknown_) init.insert(fluent_text(f, args(b, w_.vars, f), "aip-none"));
    for (planner::Op op : ops_) {
      for (ConstId x : values_) {
        for (ConstId y : values_) {
          if (d_.constants.value(x).kind == model::Value::Kind::quantity && planner::satisfies(d_.constants, x, op, y)) {
            init.insert(fmt::format("({} {} {})", op_predicate(op), const_names_.at(x), const_names_.at(y)));
          }
        }
      }
    }
    for (const std::string& i : init) p += "\n    " + i;
    p += ")\n  (:goal (and";
    for (const std::string& g : goal_) p += "\n    " + g;
    p += ")))\n";
    std::string& d = out_.domain;
    d = fmt::format("; The .aip problem '{}' as a PDDL task (aipc pddl export): each action is a primitive with\n"
                    "; the functional constraints of the patient named after '--'.\n",
                    name);
    d += fmt::format("(define (domain aip-{})\n  (:requirements :strips :typing :equality :negative-preconditions)\n",
                     sanitize(name));
    d += "  (:types";
    for (const Kind& k : kinds_) d += " " + k.name;
    d += " aip-value - object)\n  (:constants";
    for (const Kind& k : kinds_) {
      d += "\n   ";
      for (const model::Instance* o : k.objects) d += " " + sanitize(o->name);
      d += " - " + k.name;
    }
    d += "\n   ";
    for (ConstId c : values_) d += " " + const_names_.at(c);
    if (!unknown_.empty()) d += " aip-none";
    d += " - aip-value)\n  (:predicates";
    std::set<std::string> lines;
    for (planner::Symbol s : preds_) lines.insert(fmt::format("({} ?o ?v)", sanitize(d_.symbols.name(s))));
    for (const std::string& l : lines) d += "\n    " + l;
    for (planner::Op op : ops_) d += fmt::format("\n    ({} ?a ?b)", op_predicate(op));
    if (goal_action_) d += "\n    (aip-goal-reached)";
    d += ")\n";
    for (const std::string& a : actions_text_) d += a;
    d += ")\n";
  }

  struct Kind {
    std::vector<const model::Characteristic*> lin;
    std::string name;
    std::vector<const model::Instance*> objects;
  };

  planner::Domain& d_;
  const planner::World& w_;
  Exported out_;
  std::set<planner::Symbol> written_;
  std::vector<Fluent> unknown_;
  std::map<ConstId, std::string> const_names_;
  std::vector<ConstId> values_;
  std::vector<Kind> kinds_;
  std::set<planner::Symbol> preds_;
  std::set<planner::Op> ops_;
  std::vector<std::string> actions_text_;
  std::vector<std::string> goal_;
  bool goal_action_ = false;
  bool ok_ = true;
};

}  // namespace

Exported export_problem(planner::Domain& d, const planner::World& world, const std::string& name) {
  return Exporter(d, world).run(name);
}

}  // namespace aip::pddl
