// What the domain and problem parsers share: expectations, typed lists, atoms, conditions, and
// the refusal of features outside the fragment. Each failure reports one error and throws Stop.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/pddl/ast.hpp"
#include "aip/pddl/sexpr.hpp"

namespace aip::pddl::detail {

/// Thrown after the one error of a failed parse has been reported.
struct Stop {};

class Reader {
 public:
  explicit Reader(diag::DiagnosticEngine& diags) : diags_(&diags) {}

  /// Reports `expected WHAT, found DESCRIBE(e)` at `e` and stops.
  [[noreturn]] void expected(const Sexpr& e, std::string_view what) const;
  /// Reports `expected WHAT, found the end of the list` just before `list`'s ')' and stops.
  [[noreturn]] void expected_more(const Sexpr& list, std::string_view what) const;
  /// Reports `word` as a feature outside the fragment (`feature` names it) and stops.
  [[noreturn]] void unsupported(const Sexpr& at, std::string_view feature) const;

  /// `(define (KIND NAME) …)`: checks the frame and returns NAME's atom.
  const Sexpr& define_header(const std::vector<Sexpr>& top, const diag::SourceRange& file_start,
                             std::string_view kind) const;
  /// A name (not a variable, keyword or list).
  const std::string& name(const Sexpr& e, std::string_view what) const;
  /// A typed list from items[from…]: names (or variables, with `variables`), `- type` groups.
  std::vector<TypedName> typed_list(const Sexpr& list, std::size_t from, bool variables) const;
  /// `(pred term…)` or `(= a b)`; a list where a term belongs is a function term: refused.
  Atom atom(const Sexpr& e) const;
  /// A conjunction of literals (`and`, `not`, atoms, `(= …)`), flattened into `out`.
  void condition(const Sexpr& e, std::vector<LiteralDef>& out) const;
  /// A conjunction of add and delete effects, flattened.
  void effect(const Sexpr& e, std::vector<Atom>& add, std::vector<Atom>& del) const;
  /// A warning that changes nothing (an unknown requirement, an ignored metric).
  void warn(diag::DiagId id, const Sexpr& at, std::string_view what) const;

 private:
  diag::DiagnosticEngine* diags_;
};

/// Reads `(define (KIND NAME) SECTION…)` from `file`: `section(reader, item, def)` for each
/// section, then `finish(reader, define_list, def)`; nullopt after the one error reported.
template <typename Def, typename Section, typename Finish>
std::optional<Def> read_define(const diag::SourceManager& sources, diag::FileId file, diag::DiagnosticEngine& diags,
                               std::string_view kind, Section section, Finish finish) {
  std::vector<Sexpr> top = read_sexprs(sources, file, diags);
  if (diags.has_errors()) return std::nullopt;
  Reader r(diags);
  try {
    Def def;
    def.name = r.define_header(top, {file, 0, 0}, kind).text;
    def.where = top.front().where;
    const auto& items = top.front().items;
    for (std::size_t i = 2; i < items.size(); ++i) section(r, items[i], def);
    finish(r, top.front(), def);
    return def;
  } catch (const Stop&) {
    return std::nullopt;
  }
}

}  // namespace aip::pddl::detail
