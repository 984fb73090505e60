// Quantified conditions (`forall V? : C where … { … }`): their analysis in a scope, and the check
// that every variable in them but their own is bound outside them.
#include <set>

#include "aip/model/analyzer.hpp"

namespace aip::model::detail {

namespace {

void variables_of(const Path& p, std::set<std::string>& into) {
  if (p.root.kind == Term::Kind::variable) into.insert(p.root.variable);
}

void variables_of(const std::vector<Condition>& cs, std::set<std::string>& into) {
  for (const Condition& c : cs) {
    variables_of(c.lhs, into);
    variables_of(c.rhs, into);
  }
}

}  // namespace

std::optional<Forall> Analyzer::analyse_forall(const ast::Forall& a, ScopeContext& ctx, bool precondition) {
  Forall out;
  out.var = a.var.name;
  out.precondition = precondition;
  out.where = range(a);
  bool ok = true;
  const Characteristic* over = model_.characteristic(a.over.name);
  if (!over) {
    report_unknown(diag::DiagId::sema_unknown_characteristic, diag::DiagId::sema_unknown_characteristic_suggest,
                   range(a.over), a.over.name, names_of_kind("characteristic"));
    ok = false;
  }
  out.over = over;
  // The quantifier's variable is its own: typed by its characteristic while its conditions are
  // read, then taken out of the scope, which it does not belong to.
  if (ctx.scope && ctx.scope->count(a.var.name)) {
    diags_.report(diag::DiagId::sema_forall_variable_taken, range(a.var), a.var.name);
    return std::nullopt;
  }
  Scope local;
  Scope& scope = ctx.scope ? *ctx.scope : local;
  ScopeContext inner = ctx;
  inner.scope = &scope;
  scope[a.var.name] = Variable{a.var.name, over ? Type::object_of(over) : Type{}, range(a.var), -1};
  auto read = [&](const std::vector<ast::Condition>& cs, std::vector<Condition>& into) {
    for (const ast::Condition& c : cs) {
      if (!c.forall.empty()) {
        diags_.report(diag::DiagId::sema_forall_nested, range(c));
        ok = false;
      } else if (auto cond = analyse_condition(c, inner, false)) {
        into.push_back(std::move(*cond));
      } else {
        ok = false;
      }
    }
  };
  read(a.range, out.range);
  read(a.body, out.body);
  scope.erase(a.var.name);
  if (!ok) return std::nullopt;
  return out;
}

void Analyzer::check_forall_bindings(const std::vector<Forall>& foralls, const std::vector<const std::vector<Condition>*>& outside,
                                     const std::vector<Param>& params, const std::vector<const Path*>& args) {
  if (foralls.empty()) return;
  std::set<std::string> bound;
  for (const std::vector<Condition>* cs : outside) variables_of(*cs, bound);
  for (const Param& p : params) bound.insert(p.var);
  for (const Path* p : args) variables_of(*p, bound);
  for (const Forall& f : foralls) {
    std::set<std::string> reported;
    for (const auto* cs : {&f.range, &f.body}) {
      for (const Condition& c : *cs) {
        for (const Path* p : {&c.lhs, &c.rhs}) {
          if (p->root.kind != Term::Kind::variable || p->root.variable == f.var || bound.count(p->root.variable)) continue;
          if (reported.insert(p->root.variable).second)
            diags_.report(diag::DiagId::sema_forall_unbound, p->root.where, p->root.variable);
        }
      }
    }
  }
}

}  // namespace aip::model::detail
