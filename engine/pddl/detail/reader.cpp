// The shared pieces of the PDDL parsers (detail/reader.hpp).
#include "aip/pddl/detail/reader.hpp"

#include <array>
#include <utility>

namespace aip::pddl::detail {

namespace {

// Heads of conditions and effects outside the fragment, with the feature they belong to.
constexpr std::array<std::pair<std::string_view, std::string_view>, 15> kUnsupportedHeads{{
    {"or", "disjunctive conditions"},
    {"imply", "disjunctive conditions"},
    {"forall", "quantifiers"},
    {"exists", "quantifiers"},
    {"when", "conditional effects"},
    {"<", "numeric fluents"},
    {">", "numeric fluents"},
    {"<=", "numeric fluents"},
    {">=", "numeric fluents"},
    {"increase", "numeric fluents"},
    {"decrease", "numeric fluents"},
    {"assign", "numeric fluents"},
    {"scale-up", "numeric fluents"},
    {"scale-down", "numeric fluents"},
    {"preference", "preferences"},
}};

const std::string_view* unsupported_feature(const Sexpr& e) {
  if (!e.is_list() || e.items.empty() || !e.items.front().is_atom()) return nullptr;
  static constexpr std::string_view timed = "timed conditions and effects";
  const std::string& head = e.items.front().text;
  for (const auto& [word, feature] : kUnsupportedHeads) {
    if (head == word) return &feature;
  }
  // `at` is also a common predicate: only `(at start|end …)`, `(at NUMBER (…))` and
  // `(over all …)` are temporal.
  if ((head == "at" || head == "over") && e.items.size() == 3 && e.items[2].is_list()) return &timed;
  return nullptr;
}

bool is_variable(const Sexpr& e) { return e.is_atom() && e.text.size() > 1 && e.text[0] == '?'; }
bool is_name(const Sexpr& e) { return e.is_atom() && !e.text.empty() && e.text[0] != '?' && e.text[0] != ':'; }

}  // namespace

void Reader::expected(const Sexpr& e, std::string_view what) const {
  diags_->report(diag::DiagId::pddl_expected, e.where, what, describe(e));
  throw Stop{};
}

void Reader::expected_more(const Sexpr& list, std::string_view what) const {
  const std::uint32_t close = list.where.end > list.where.begin ? list.where.end - 1 : list.where.end;
  diags_->report(diag::DiagId::pddl_expected, diag::SourceRange{list.where.file, close, list.where.end}, what,
                 "the end of the list");
  throw Stop{};
}

void Reader::unsupported(const Sexpr& at, std::string_view feature) const {
  const Sexpr& head = at.is_list() && !at.items.empty() ? at.items.front() : at;
  diags_->report(diag::DiagId::pddl_unsupported, head.where, head.is_atom() ? head.text : describe(head), feature);
  throw Stop{};
}

void Reader::warn(diag::DiagId id, const Sexpr& at, std::string_view what) const { diags_->report(id, at.where, what); }

const Sexpr& Reader::define_header(const std::vector<Sexpr>& top, const diag::SourceRange& file_start,
                                   std::string_view kind) const {
  if (top.empty()) {
    diags_->report(diag::DiagId::pddl_expected, file_start, "'(define …)'", "an empty file");
    throw Stop{};
  }
  const Sexpr& def = top.front();
  if (!def.headed("define")) expected(def, "'(define …)'");
  if (top.size() > 1) expected(top[1], "the end of the file after '(define …)'");
  if (def.items.size() < 2) expected_more(def, std::string("'(") + std::string(kind) + " NAME)'");
  const Sexpr& header = def.items[1];
  if (!header.headed(kind) || header.items.size() != 2) expected(header, std::string("'(") + std::string(kind) + " NAME)'");
  name(header.items[1], std::string(kind) + " name");
  return header.items[1];
}

const std::string& Reader::name(const Sexpr& e, std::string_view what) const {
  if (!is_name(e)) expected(e, what);
  return e.text;
}

std::vector<TypedName> Reader::typed_list(const Sexpr& list, std::size_t from, bool variables) const {
  std::vector<TypedName> out;
  std::size_t untyped_from = 0;  // first entry of `out` still waiting for its type
  const auto& items = list.items;
  for (std::size_t i = from; i < items.size(); ++i) {
    const Sexpr& e = items[i];
    if (e.is("-")) {
      if (out.size() == untyped_from) expected(e, variables ? "a variable before '-'" : "a name before '-'");
      if (i + 1 == items.size()) expected_more(list, "a type after '-'");
      const Sexpr& t = items[++i];
      std::vector<std::string> types;
      if (t.headed("either")) {
        for (std::size_t k = 1; k < t.items.size(); ++k) types.push_back(name(t.items[k], "a type name"));
        if (types.empty()) expected_more(t, "a type name");
      } else {
        types.push_back(name(t, "a type name or '(either …)'"));
      }
      for (std::size_t k = untyped_from; k < out.size(); ++k) out[k].types = types;
      untyped_from = out.size();
      continue;
    }
    if (variables ? !is_variable(e) : !is_name(e)) expected(e, variables ? "a variable ('?name')" : "a name");
    out.push_back({e.text, {}, e.where});
  }
  return out;
}

Atom Reader::atom(const Sexpr& e) const {
  if (!e.is_list()) expected(e, "an atom '(predicate …)'");
  if (e.items.empty() || !e.items.front().is_atom()) expected(e, "an atom '(predicate …)'");
  if (const auto* f = unsupported_feature(e)) unsupported(e, *f);
  Atom a;
  a.predicate = e.items.front().text;
  if (a.predicate != "=") name(e.items.front(), "a predicate name");
  a.where = e.where;
  for (std::size_t i = 1; i < e.items.size(); ++i) {
    const Sexpr& t = e.items[i];
    if (t.is_list()) unsupported(t, a.predicate == "=" ? "numeric fluents" : "function terms (object fluents)");
    if (!is_variable(t) && !is_name(t)) expected(t, "a variable or an object name");
    a.args.push_back(t.text);
    a.arg_where.push_back(t.where);
  }
  if (a.predicate == "=" && a.args.size() != 2) expected(e, "'(= TERM TERM)'");
  return a;
}

void Reader::condition(const Sexpr& e, std::vector<LiteralDef>& out) const {
  if (e.headed("and")) {
    for (std::size_t i = 1; i < e.items.size(); ++i) condition(e.items[i], out);
    return;
  }
  if (e.headed("not")) {
    if (e.items.size() != 2) expected(e, "'(not ATOM)'");
    const Sexpr& inner = e.items[1];
    if (inner.headed("and") || inner.headed("not") || unsupported_feature(inner) != nullptr) {
      if (const auto* f = unsupported_feature(inner)) unsupported(inner, *f);
      unsupported(inner, "negations of compound conditions");
    }
    out.push_back({atom(inner), true, e.where});
    return;
  }
  if (e.is_list() && e.items.empty()) return;  // `()`: the empty conjunction
  out.push_back({atom(e), false, e.where});
}

void Reader::effect(const Sexpr& e, std::vector<Atom>& add, std::vector<Atom>& del) const {
  if (e.headed("and")) {
    for (std::size_t i = 1; i < e.items.size(); ++i) effect(e.items[i], add, del);
    return;
  }
  if (e.headed("not")) {
    if (e.items.size() != 2) expected(e, "'(not ATOM)'");
    Atom a = atom(e.items[1]);
    if (a.predicate == "=") expected(e.items[1], "an atom (equality is not an effect)");
    del.push_back(std::move(a));
    return;
  }
  if (e.is_list() && e.items.empty()) return;
  Atom a = atom(e);
  if (a.predicate == "=") expected(e, "an atom (equality is not an effect)");
  add.push_back(std::move(a));
}

}  // namespace aip::pddl::detail
