// Types, values and conditions: what an operand denotes and whether a comparison makes sense.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

#include "aip/grammar/dump.hpp"
#include "aip/model/analyzer.hpp"
#include "aip/support/suggest.hpp"

namespace aip::model::detail {

namespace {

struct BuiltinType {
  std::string_view name;
  Type::Kind kind;
};
constexpr std::array<BuiltinType, 6> builtin_types = {{{"bool", Type::Kind::boolean},
                                                       {"number", Type::Kind::number},
                                                       {"string", Type::Kind::string},
                                                       {"symbol", Type::Kind::symbol},
                                                       {"position", Type::Kind::position},
                                                       {"object", Type::Kind::object}}};

std::string describe(const Type& t) {
  if (t.kind == Type::Kind::unknown) return "a value";
  return with_article(to_string(t));
}

std::string describe(const ast::Operand& v) {
  struct V {
    using result_type = std::string;
    std::string operator()(const ast::Path& p) const { return "the path " + grammar::to_source(ast::Operand(p)); }
    std::string operator()(const ast::Triple&) const { return "a position"; }
    std::string operator()(const ast::SetLit&) const { return "a set"; }
    std::string operator()(const ast::BoolLit& b) const { return b.value ? "'yes'" : "'no'"; }
    std::string operator()(const ast::NilLit&) const { return "nil"; }
    std::string operator()(const ast::Quantity& q) const {
      return q.unit.empty() ? "the number " + q.number : "'" + q.number + " " + q.unit + "'";
    }
    std::string operator()(const ast::StringLit&) const { return "a string"; }
    std::string operator()(const ast::Variable& v) const { return "'" + v.name + "?'"; }
    std::string operator()(const ast::Identifier& i) const { return "'" + i.name + "'"; }
  };
  return v.apply_visitor(V{});
}

/// True for a reference to a characteristic whose inheritance had an error: what it derives from
/// is not known exactly, so no relation with another characteristic is denied.
bool unsure(const Type& t) { return t.kind == Type::Kind::object && t.restriction && t.restriction->incomplete; }

/// True if every value of `narrow` is a value of `wide`.
bool narrows(const Type& narrow, const Type& wide) {
  if (wide.kind == Type::Kind::unknown || unsure(narrow) || unsure(wide)) return true;
  if (narrow.kind != wide.kind || narrow.is_set != wide.is_set) return false;
  if (narrow.kind == Type::Kind::quantity) return narrow.dimension == wide.dimension;
  if (narrow.kind == Type::Kind::object && wide.restriction)
    return narrow.restriction && narrow.restriction->derives_from(wide.restriction);
  return true;
}

bool numeric(const Type& t) { return t.kind == Type::Kind::number || t.kind == Type::Kind::quantity; }

bool compatible(const Type& a, const Type& b) {
  if (a.kind == Type::Kind::unknown || b.kind == Type::Kind::unknown || unsure(a) || unsure(b)) return true;
  if (a.is_set != b.is_set) return false;
  if (a.kind != b.kind) return false;
  if (a.kind == Type::Kind::quantity) return a.dimension == b.dimension;
  if (a.kind == Type::Kind::object && a.restriction && b.restriction)
    return a.restriction->derives_from(b.restriction) || b.restriction->derives_from(a.restriction);
  return true;
}

Type type_of(const Value& v) {
  switch (v.kind) {
    case Value::Kind::boolean: return {Type::Kind::boolean};
    case Value::Kind::quantity:
      return v.quantity.dimension == Dimension::none ? Type{Type::Kind::number}
                                                     : Type{Type::Kind::quantity, v.quantity.dimension};
    case Value::Kind::string: return {Type::Kind::string};
    case Value::Kind::symbol: return {Type::Kind::symbol};
    case Value::Kind::object: return {Type::Kind::object};
    case Value::Kind::nil: return {Type::Kind::object};  // nil is the empty reference
    case Value::Kind::position: return {Type::Kind::position};
    case Value::Kind::set: return {Type::Kind::unknown, Dimension::none, nullptr, true};
    case Value::Kind::unknown: return {};
  }
  return {};
}

bool known_unit(const ast::Quantity& q) { return q.unit.empty() || unit_named(q.unit).has_value(); }

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

std::optional<Quantity> quantity_of(const ast::Quantity& q) {
  double v = std::strtod(q.number.c_str(), nullptr);
  if (q.unit.empty()) return Quantity{v, Dimension::none};
  auto u = unit_named(q.unit);
  if (!u) return std::nullopt;
  return Quantity{v * u->to_si, u->dimension};
}

// A mass, size, reach, force or duration below zero describes no object or agent; coordinates
// (positions) and angles (a turn either way) are signed.
bool is_magnitude(Dimension d) { return d != Dimension::none && d != Dimension::angle; }

}  // namespace

// Infinity (`1e999`, or `1e308 km` once in metres) or a negative magnitude is reported at the
// quantity; the value is not used.
bool Analyzer::check_number(const ast::Quantity& q, const Quantity& value, bool signed_coordinate) {
  if (!std::isfinite(value.si)) {
    diags_.report(diag::DiagId::sema_not_finite, range(q), describe(ast::Operand(q)));
    return false;
  }
  if (!signed_coordinate && value.si < 0 && is_magnitude(value.dimension)) {
    diags_.report(diag::DiagId::sema_negative_quantity, range(q), with_article(std::string(to_string(value.dimension))),
                  describe(ast::Operand(q)));
    return false;
  }
  return true;
}

namespace {

}  // namespace

std::optional<Type> Analyzer::resolve_type(const ast::TypeRef& t) {
  Type out;
  out.is_set = t.is_set;
  for (const BuiltinType& b : builtin_types) {
    if (t.name.name == b.name) {
      out.kind = b.kind;
      return out;
    }
  }
  if (auto d = dimension_named(t.name.name)) {
    out.kind = Type::Kind::quantity;
    out.dimension = *d;
    return out;
  }
  if (const Characteristic* c = model_.characteristic(t.name.name)) {
    out.kind = Type::Kind::object;
    out.restriction = c == entity_ ? nullptr : c;
    return out;
  }
  std::vector<std::string> candidates = names_of_kind("characteristic");
  for (const BuiltinType& b : builtin_types) candidates.emplace_back(b.name);
  for (Dimension d : {Dimension::mass, Dimension::length, Dimension::force, Dimension::angle, Dimension::time,
                      Dimension::torque})
    candidates.emplace_back(to_string(d));
  report_unknown(diag::DiagId::sema_unknown_type, diag::DiagId::sema_unknown_type_suggest, range(t.name), t.name.name,
                 candidates);
  return std::nullopt;
}

void Analyzer::report_unknown_unit(const ast::Quantity& q, const Type& expected) {
  SourceRange at = range(q);  // the unit ends the quantity
  at.begin = at.end - std::min(at.end - at.begin, static_cast<std::uint32_t>(q.unit.size()));
  std::optional<Dimension> measured;
  if (expected.kind == Type::Kind::quantity) measured = expected.dimension;
  std::vector<std::string> units = unit_names(measured);
  if (auto s = support::closest(q.unit, units)) diags_.report(diag::DiagId::sema_unknown_unit_suggest, at, q.unit, *s);
  else if (measured) diags_.report(diag::DiagId::sema_unknown_unit, at, q.unit, to_string(*measured), joined(units));
  else diags_.report(diag::DiagId::sema_unknown_unit_any, at, q.unit, joined(units));
}

std::optional<Value> Analyzer::convert_scalar(const ast::Scalar& v, const Type& type) {
  return convert(boost::apply_visitor([](const auto& x) { ast::Operand op; op = x; return op; }, v.get()), type);
}

std::optional<Value> Analyzer::convert(const ast::Operand& v, const Type& type) {
  auto mismatch = [&](const ast::Located& at) -> std::optional<Value> {
    diags_.report(diag::DiagId::sema_type_mismatch, range(at), describe(type), describe(v));
    return std::nullopt;
  };
  Value out;
  if (type.is_set) {
    const auto* set = boost::get<ast::SetLit>(&v);
    if (!set) return boost::apply_visitor([&](const auto& x) { return mismatch(x); }, v.get());
    Type item = type;
    item.is_set = false;
    out.kind = Value::Kind::set;
    out.where = range(*set);
    for (const ast::Scalar& s : set->items) {
      auto converted = convert_scalar(s, item);
      if (!converted) return std::nullopt;
      out.items.push_back(*converted);
    }
    return out;
  }
  struct V {
    using result_type = std::optional<Value>;
    Analyzer& a;
    const Type& type;
    Value& out;
    const std::function<std::optional<Value>(const ast::Located&)>& mismatch;

    std::optional<Value> operator()(const ast::BoolLit& b) const {
      if (type.kind != Type::Kind::boolean && type.kind != Type::Kind::unknown) return mismatch(b);
      out.kind = Value::Kind::boolean;
      out.boolean = b.value;
      out.where = a.range(b);
      return out;
    }
    std::optional<Value> operator()(const ast::NilLit& n) const {
      if (type.kind != Type::Kind::object && type.kind != Type::Kind::unknown) return mismatch(n);
      out.kind = Value::Kind::nil;
      out.where = a.range(n);
      return out;
    }
    std::optional<Value> operator()(const ast::Quantity& q) const {
      if (!known_unit(q)) {
        a.report_unknown_unit(q, type);
        return std::nullopt;
      }
      auto value = quantity_of(q);
      if (!value) return mismatch(q);
      bool fits = type.kind == Type::Kind::unknown ||
                  (type.kind == Type::Kind::number && value->dimension == Dimension::none) ||
                  (type.kind == Type::Kind::quantity && value->dimension == type.dimension);
      if (!fits) return mismatch(q);
      if (!a.check_number(q, *value, false)) return std::nullopt;
      out.kind = Value::Kind::quantity;
      out.quantity = *value;
      out.where = a.range(q);
      return out;
    }
    std::optional<Value> operator()(const ast::StringLit& s) const {
      if (type.kind != Type::Kind::string && type.kind != Type::Kind::unknown) return mismatch(s);
      out.kind = Value::Kind::string;
      out.text = s.value;
      out.where = a.range(s);
      return out;
    }
    std::optional<Value> operator()(const ast::Identifier& i) const {
      out.where = a.range(i);
      if (type.kind == Type::Kind::symbol) {
        out.kind = Value::Kind::symbol;
        out.text = i.name;
        return out;
      }
      const Instance* inst = a.model_.instance(i.name);
      if (type.kind == Type::Kind::object || (type.kind == Type::Kind::unknown && inst)) {
        if (!inst) {
          a.report_unknown(diag::DiagId::sema_unknown_name, diag::DiagId::sema_unknown_name_suggest, a.range(i), i.name,
                           a.names_of_kind("instance"));
          return std::nullopt;
        }
        if (type.restriction && !inst->has(type.restriction) && !inst->incomplete) {  // `mount : rack` holds racks only
          a.diags_.report(diag::DiagId::sema_type_mismatch, a.range(i), describe(type), "'" + i.name + "'")
              .note(diag::DiagId::note_declared_here, inst->where, inst->name);
          return std::nullopt;
        }
        out.kind = Value::Kind::object;
        out.object = inst;
        return out;
      }
      if (type.kind == Type::Kind::unknown) {
        out.kind = Value::Kind::symbol;
        out.text = i.name;
        return out;
      }
      return mismatch(i);
    }
    std::optional<Value> operator()(const ast::Triple& t) const {
      if (type.kind != Type::Kind::position && type.kind != Type::Kind::unknown) return mismatch(t);
      out.kind = Value::Kind::position;
      out.where = a.range(t);
      for (const ast::Quantity* q : {&t.x, &t.y, &t.z}) {
        if (!known_unit(*q)) {
          a.report_unknown_unit(*q, Type{Type::Kind::quantity, Dimension::length});
          return std::nullopt;
        }
        auto value = quantity_of(*q);
        if (!value || value->dimension != Dimension::length) {
          a.diags_.report(diag::DiagId::sema_type_mismatch, a.range(*q), "a length", describe(ast::Operand(*q)));
          return std::nullopt;
        }
        if (!a.check_number(*q, *value, true)) return std::nullopt;
        out.position.push_back(*value);
      }
      return out;
    }
    std::optional<Value> operator()(const ast::Variable& var) const {
      a.diags_.report(diag::DiagId::sema_variable_not_allowed, a.range(var), var.name);
      return std::nullopt;
    }
    std::optional<Value> operator()(const ast::Path& p) const { return mismatch(p); }
    std::optional<Value> operator()(const ast::SetLit& s) const { return mismatch(s); }
  };
  std::function<std::optional<Value>(const ast::Located&)> mm = mismatch;
  return v.apply_visitor(V{*this, type, out, mm});
}

bool Analyzer::note_variable(ScopeContext& ctx, const std::string& name, const Type& type, SourceRange at) {
  if (!ctx.scope) return true;
  auto [it, fresh] = ctx.scope->try_emplace(name, Variable{name, type, at, -1});
  if (fresh || type.kind == Type::Kind::unknown) return true;
  if (it->second.type.kind == Type::Kind::unknown) {
    it->second.type = type;
  } else if (!compatible(it->second.type, type)) {
    diags_.report(diag::DiagId::sema_variable_retyped, at, name, describe(type), describe(it->second.type));
    return false;
  }
  return true;
}

Type Analyzer::property_type(const Type& of, const std::string& attr, SourceRange at, const std::string& shown) {
  if (of.kind != Type::Kind::object && of.kind != Type::Kind::unknown) {
    diags_.report(diag::DiagId::sema_not_an_object, at, shown, describe(of), attr);
    return {};
  }
  if (of.is_set) {
    diags_.report(diag::DiagId::sema_not_an_object, at, shown, describe(of), attr);
    return {};
  }
  if (of.restriction) {
    if (const Property* p = of.restriction->find_property(attr)) return p->type;
    if (!of.restriction->incomplete) {
      report_nearest(diag::DiagId::sema_unknown_property, diag::DiagId::sema_unknown_property_suggest, at, attr,
                     names_of(of.restriction->properties), of.restriction->name);
      return {};
    }
  }
  // Statically unknown, or known only in part: the property must exist somewhere.
  return property_anywhere(attr, at).value_or(Type{});
}

Typed Analyzer::type_root(const ast::PathRoot& root, ScopeContext& ctx) {
  Typed t;
  if (const auto* var = boost::get<ast::Variable>(&root)) {
    t.path.root.kind = Term::Kind::variable;
    t.path.root.variable = var->name;
    t.path.root.where = range(*var);
    note_variable(ctx, var->name, {}, range(*var));
    t.type = ctx.scope ? ctx.scope->at(var->name).type : Type{};
  } else if (const auto* self = boost::get<ast::SelfRef>(&root)) {
    t.path.root.kind = Term::Kind::self;
    t.path.root.where = range(*self);
    if (!ctx.in_constraint) {
      diags_.report(diag::DiagId::sema_self_outside_constraint, range(*self));
      t.ok = false;
    }
    t.type = Type::object_of(ctx.self);
  } else {
    const auto& id = boost::get<ast::Identifier>(root);
    t.path.root.where = range(id);
    if (ctx.in_constraint && ctx.self && id.name == ctx.self->name) {  // the paper's `pcb.attached-p`
      t.path.root.kind = Term::Kind::self;
      t.type = Type::object_of(ctx.self);
    } else if (const Instance* inst = model_.instance(id.name)) {
      t.path.root.kind = Term::Kind::object;
      t.path.root.object = inst;
      t.type = Type::object_of(nullptr);
    } else {
      report_unknown(diag::DiagId::sema_unknown_name, diag::DiagId::sema_unknown_name_suggest, range(id), id.name,
                     names_of_kind("instance"));
      t.ok = false;
    }
  }
  return t;
}

bool Analyzer::refers_within(const Typed& operand, const Type& expected) const {
  if (operand.path.root.kind != Term::Kind::object || !operand.path.attrs.empty() || !operand.path.root.object ||
      operand.path.root.object->incomplete)
    return true;
  if (expected.kind != Type::Kind::object || expected.is_set || !expected.restriction) return true;
  return operand.path.root.object->has(expected.restriction);
}

Typed Analyzer::type_operand(const ast::Operand& v, ScopeContext& ctx, const Type& hint) {
  if (const auto* p = boost::get<ast::Path>(&v)) {
    Typed t = type_root(p->root, ctx);
    t.path.where = range(*p);
    std::string shown = grammar::to_source(ast::Operand(ast::Path{{}, p->root, {}}));
    const Instance* inst = t.path.root.kind == Term::Kind::object ? t.path.root.object : nullptr;
    for (const ast::Identifier& attr : p->attrs) {
      t.path.attrs.push_back(attr.name);
      if (!t.ok) continue;
      if (inst) {  // an object: its own properties are known exactly
        const Property* prop = inst->find_property(attr.name);
        if (!prop && inst->incomplete) {  // it may come from the characteristic that is missing
          std::optional<Type> type = property_anywhere(attr.name, range(attr));
          t.ok = type.has_value();
          t.type = type.value_or(Type{});
          inst = nullptr;
          continue;
        }
        if (!prop) {
          report_nearest(diag::DiagId::sema_unknown_property, diag::DiagId::sema_unknown_property_suggest, range(attr),
                         attr.name, names_of(inst->properties), inst->name);
          t.ok = false;
          continue;
        }
        t.type = prop->type;
        inst = nullptr;
      } else {
        t.type = property_type(t.type, attr.name, range(attr), shown);
        if (t.type.kind == Type::Kind::unknown && !diags_.diagnostics().empty() &&
            diags_.diagnostics().back().range == range(attr))
          t.ok = false;
      }
      shown += "." + attr.name;
    }
    return t;
  }
  if (const auto* var = boost::get<ast::Variable>(&v)) {  // a bare variable is a path of no attributes
    Typed t = type_root(ast::PathRoot(*var), ctx);
    t.path.where = t.path.root.where;
    return t;
  }
  if (const auto* id = boost::get<ast::Identifier>(&v)) {
    Typed t;
    t.path.where = range(*id);
    t.path.root.where = range(*id);
    if (ctx.in_constraint && ctx.self && id->name == ctx.self->name) {
      t.path.root.kind = Term::Kind::self;
      t.type = Type::object_of(ctx.self);
    } else if (const Instance* inst = model_.instance(id->name)) {
      t.path.root.kind = Term::Kind::object;
      t.path.root.object = inst;
      t.type = Type::object_of(nullptr);
    } else {  // a symbol: `off`, `parallel-gripper`
      t.path.root.kind = Term::Kind::value;
      t.path.root.value.kind = Value::Kind::symbol;
      t.path.root.value.text = id->name;
      t.path.root.value.where = range(*id);
      t.type = {Type::Kind::symbol};
    }
    return t;
  }
  Typed t;
  if (const auto* q = boost::get<ast::Quantity>(&v); q && !known_unit(*q)) {
    report_unknown_unit(*q, hint);
    t.ok = false;
    return t;
  }
  std::optional<Value> value = convert(v, Type{});
  t.ok = value.has_value();
  if (value) {
    t.path.root.kind = Term::Kind::value;
    t.path.root.value = *value;
    t.path.root.where = value->where;
    t.path.where = value->where;
    t.type = type_of(*value);
  }
  return t;
}

std::optional<Condition> Analyzer::analyse_condition(const ast::Condition& c, ScopeContext& ctx, bool effect) {
  Typed lhs = type_operand(c.lhs, ctx);
  Typed rhs = type_operand(c.rhs, ctx, lhs.type);
  if (!lhs.ok || !rhs.ok) return std::nullopt;
  Condition out;
  out.where = range(c);
  out.op = c.op == "=" ? Op::eq : c.op == "!=" ? Op::ne : c.op == "<" ? Op::lt : c.op == "<=" ? Op::le : c.op == ">" ? Op::gt : Op::ge;
  if (effect && out.op != Op::eq) {
    diags_.report(diag::DiagId::sema_effect_not_assignment, range(c), c.op);
    return std::nullopt;
  }
  if (effect && (lhs.path.attrs.empty() || lhs.path.root.kind == Term::Kind::value)) {
    diags_.report(diag::DiagId::sema_effect_not_property, lhs.path.where, to_string(lhs.path));
    return std::nullopt;
  }
  // A symbol against an object reference: the name may be an object declared elsewhere.
  if (rhs.type.kind == Type::Kind::symbol && lhs.type.kind == Type::Kind::object) {
    if (surely_undeclared(rhs.path.root.value.text))
      diags_.report(diag::DiagId::sema_unknown_name, rhs.path.where, rhs.path.root.value.text);
    return std::nullopt;
  }
  if (lhs.type.kind == Type::Kind::symbol && rhs.path.root.kind == Term::Kind::object && rhs.path.attrs.empty()) {
    rhs.path.root.kind = Term::Kind::value;  // `status = on` where an object happens to be named `on`
    rhs.path.root.value.kind = Value::Kind::symbol;
    rhs.path.root.value.text = rhs.path.root.object->name;
    rhs.type = {Type::Kind::symbol};
  }
  // A named object where a restricted reference is expected must have the characteristic:
  // `h.mount = part-1` with `mount : rack` can never hold if part-1 is no rack.
  for (auto [value, other] : {std::pair{&rhs, &lhs}, std::pair{&lhs, &rhs}}) {
    if (refers_within(*value, other->type)) continue;
    diags_.report(diag::DiagId::sema_incomparable, range(c), describe(other->type),
                  "'" + value->path.root.object->name + "', which is not " + describe(other->type))
        .note(diag::DiagId::note_declared_here, value->path.root.object->where, value->path.root.object->name);
    return std::nullopt;
  }
  if (out.op == Op::eq || out.op == Op::ne) {
    bool nil_vs_object = (rhs.path.root.kind == Term::Kind::value && rhs.path.root.value.kind == Value::Kind::nil &&
                          (lhs.type.kind == Type::Kind::object || lhs.type.kind == Type::Kind::unknown));
    if (!nil_vs_object && !compatible(lhs.type, rhs.type)) {
      diags_.report(diag::DiagId::sema_incomparable, range(c), describe(lhs.type), describe(rhs.type));
      return std::nullopt;
    }
  } else {
    bool ok = (numeric(lhs.type) || lhs.type.kind == Type::Kind::unknown) &&
              (numeric(rhs.type) || rhs.type.kind == Type::Kind::unknown);
    if (!ok) {
      diags_.report(diag::DiagId::sema_ordering_needs_numbers, range(c), c.op,
                    describe(numeric(lhs.type) || lhs.type.kind == Type::Kind::unknown ? rhs.type : lhs.type));
      return std::nullopt;
    }
    if (!compatible(lhs.type, rhs.type)) {
      diags_.report(diag::DiagId::sema_incomparable, range(c), describe(lhs.type), describe(rhs.type));
      return std::nullopt;
    }
  }
  // Weak inference: a variable compared with a typed path takes that type.
  if (rhs.path.root.kind == Term::Kind::variable && rhs.path.attrs.empty() && lhs.type.kind != Type::Kind::unknown)
    note_variable(ctx, rhs.path.root.variable, lhs.type, rhs.path.where);
  if (lhs.path.root.kind == Term::Kind::variable && lhs.path.attrs.empty() && rhs.type.kind != Type::Kind::unknown)
    note_variable(ctx, lhs.path.root.variable, rhs.type, lhs.path.where);
  out.lhs = std::move(lhs.path);
  out.rhs = std::move(rhs.path);
  return out;
}

void Analyzer::analyse_block(const ast::Block& b, Conditions& into, ScopeContext& ctx) {
  bool effect = b.kind == "main-effects" || b.kind == "side-effects";
  std::vector<Condition>& list = b.kind == "subgoals"       ? into.subgoals
                                 : b.kind == "preconditions" ? into.preconditions
                                 : b.kind == "main-effects"  ? into.main_effects
                                                             : into.side_effects;
  for (const ast::Condition& c : b.conditions) {
    if (c.forall.empty()) {
      if (auto cond = analyse_condition(c, ctx, effect)) list.push_back(std::move(*cond));
    } else if (effect) {
      diags_.report(diag::DiagId::sema_forall_in_effect, range(c));
    } else if (auto q = analyse_forall(c.forall.front(), ctx, b.kind == "preconditions")) {
      into.foralls.push_back(std::move(*q));
    }
  }
}

void Analyzer::check_forall_bindings(const Conditions& c, const std::vector<Param>& params, const std::vector<const Path*>& args) {
  check_forall_bindings(c.foralls, {&c.subgoals, &c.preconditions, &c.main_effects, &c.side_effects}, params, args);
}

Constraint Analyzer::analyse_constraint(const Characteristic& owner, const ast::Constraint& a) {
  Constraint out;
  out.owner = &owner;
  out.where = range(a);
  const Primitive* p = model_.primitive(a.primitive.name);
  if (!p) {
    report_unknown(diag::DiagId::sema_unknown_primitive, diag::DiagId::sema_unknown_primitive_suggest,
                   range(a.primitive), a.primitive.name, names_of_kind("primitive"));
    return out;
  }
  out.primitive = p;
  std::vector<Param> given = analyse_params(a.params, &out.scope);
  bool implicit_patient = p->patient >= 0 && given.size() + 1 == p->params.size();
  if (!implicit_patient && given.size() != p->params.size()) {
    diags_.report(diag::DiagId::sema_constraint_arity, range(a.primitive), p->name, count_of(p->params.size(), "parameter"))
        .note(diag::DiagId::note_declared_here, p->where, p->name);
    return out;
  }
  // The full form of an object characteristic's constraint names the patient; an agent's lists
  // every parameter and the patient is only the thing acted on. The owner tells them apart: it is
  // the patient's kind of thing exactly when it derives from the patient parameter's type.
  const Characteristic* patient_type = p->patient >= 0 ? p->params[static_cast<std::size_t>(p->patient)].type.restriction : nullptr;
  bool owner_is_patient = patient_type && owner.derives_from(patient_type);
  for (std::size_t i = 0, g = 0; i < p->params.size(); ++i) {
    if (implicit_patient && static_cast<int>(i) == p->patient) {
      out.params.push_back("self");
      continue;
    }
    const Param& declared = given[g];
    Variable& v = out.scope[declared.var];
    v.param = static_cast<int>(i);
    Type expected = p->params[i].type;
    if (owner_is_patient && static_cast<int>(i) == p->patient) expected = Type::object_of(&owner);
    if (v.type.kind != Type::Kind::unknown && !narrows(v.type, expected) && !narrows(expected, v.type)) {
      diags_.report(diag::DiagId::sema_constraint_param_type, declared.where, declared.var, describe(v.type),
                    p->name, describe(expected))
          .note(diag::DiagId::note_declared_here, p->where, p->name);
    } else if (v.type.kind == Type::Kind::unknown || narrows(expected, v.type)) {
      v.type = expected;  // the narrower of the two: what the primitive and the owner guarantee
    }
    out.params.push_back(given[g++].var);
  }
  ScopeContext ctx{&out.scope, &owner, true};
  std::vector<const ast::Block*> blocks;
  for (const ast::Block& b : a.blocks) {
    blocks.push_back(&b);
    analyse_block(b, out.conditions, ctx);
  }
  std::vector<Param> params;  // a constraint's parameters bind its variables, `self` included
  for (const std::string& v : out.params) params.push_back({v, {}, {}});
  check_forall_bindings(out.conditions, params, {});
  warn_single_uses(a.params, blocks, {}, "the constraint of '" + owner.name + "' on '" + p->name + "'");
  return out;
}

Emit Analyzer::analyse_emit(const ast::Emit& a) {
  Emit e;
  e.target = a.target.name;
  e.where = range(a);
  for (const ast::StringLit& s : a.lines) e.lines.push_back(s.value);
  for (const ast::Param& p : a.params) e.params.push_back(p.var.name);
  e.primitive = model_.primitive(a.primitive.name);
  if (!e.primitive) {
    report_unknown(diag::DiagId::sema_unknown_primitive, diag::DiagId::sema_unknown_primitive_suggest,
                   range(a.primitive), a.primitive.name, names_of_kind("primitive"));
  } else if (e.params.size() != e.primitive->params.size()) {
    diags_.report(diag::DiagId::sema_arity, range(a.primitive), a.primitive.name,
                  count_of(e.primitive->params.size(), "argument"), e.params.size())
        .note(diag::DiagId::note_declared_here, e.primitive->where, e.primitive->name);
  }
  return e;
}

std::vector<const Primitive*> Analyzer::analyse_can(const ast::Can& a) {
  std::vector<const Primitive*> out;
  for (const ast::Identifier& id : a.primitives) {
    if (const Primitive* p = model_.primitive(id.name)) out.push_back(p);
    else
      report_unknown(diag::DiagId::sema_unknown_primitive, diag::DiagId::sema_unknown_primitive_suggest, range(id),
                     id.name, names_of_kind("primitive"));
  }
  return out;
}

}  // namespace aip::model::detail
