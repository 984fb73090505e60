// The domain parser: `(define (domain NAME) SECTION…)` into a DomainDef.
#include <array>

#include "aip/pddl/detail/reader.hpp"
#include "aip/pddl/parse.hpp"

namespace aip::pddl {

namespace {

using detail::Reader;

constexpr std::array<std::string_view, 21> kRequirements{
    ":strips", ":typing", ":negative-preconditions", ":disjunctive-preconditions", ":equality",
    ":existential-preconditions", ":universal-preconditions", ":quantified-preconditions", ":conditional-effects",
    ":fluents", ":numeric-fluents", ":object-fluents", ":adl", ":durative-actions", ":duration-inequalities",
    ":continuous-effects", ":derived-predicates", ":timed-initial-literals", ":preferences", ":constraints",
    ":action-costs"};

// Declared requirements are recorded, not enforced: a domain may use what it does not declare,
// and a feature outside the fragment is refused where it is used.
void requirements(const Reader& r, const Sexpr& section, DomainDef& d) {
  for (std::size_t i = 1; i < section.items.size(); ++i) {
    const Sexpr& e = section.items[i];
    if (!e.is_atom() || e.text.empty() || e.text[0] != ':') r.expected(e, "a requirement such as ':strips'");
    bool known = false;
    for (std::string_view k : kRequirements) known = known || e.text == k;
    if (!known) r.warn(diag::DiagId::pddl_unknown_requirement, e, e.text);
    d.requirements.push_back(e.text);
  }
}

void predicates(const Reader& r, const Sexpr& section, DomainDef& d) {
  for (std::size_t i = 1; i < section.items.size(); ++i) {
    const Sexpr& e = section.items[i];
    if (!e.is_list() || e.items.empty()) r.expected(e, "a predicate declaration '(name ?x …)'");
    d.predicates.push_back({r.name(e.items.front(), "a predicate name"), r.typed_list(e, 1, true), e.where});
  }
}

ActionDef action(const Reader& r, const Sexpr& section) {
  ActionDef a;
  a.where = section.where;
  if (section.items.size() < 2) r.expected_more(section, "an action name");
  a.name = r.name(section.items[1], "an action name");
  a.name_where = section.items[1].where;
  const auto& items = section.items;
  for (std::size_t i = 2; i < items.size(); i += 2) {
    const Sexpr& key = items[i];
    if (!key.is(":parameters") && !key.is(":precondition") && !key.is(":effect")) {
      r.expected(key, "':parameters', ':precondition' or ':effect'");
    }
    if (i + 1 == items.size()) r.expected_more(section, "the value of " + key.text);
    const Sexpr& value = items[i + 1];
    if (key.is(":parameters")) {
      if (!value.is_list()) r.expected(value, "a parameter list '(?x - type …)'");
      a.params = r.typed_list(value, 0, true);
    } else if (key.is(":precondition")) {
      r.condition(value, a.precondition);
    } else {
      r.effect(value, a.add, a.del);
    }
  }
  return a;
}

void section(const Reader& r, const Sexpr& s, DomainDef& d) {
  if (!s.is_list() || s.items.empty() || !s.items.front().is_atom()) r.expected(s, "a domain section such as '(:action …)'");
  const std::string& head = s.items.front().text;
  if (head == ":requirements") {
    requirements(r, s, d);
  } else if (head == ":types") {
    for (TypedName& t : r.typed_list(s, 1, false)) d.types.push_back(std::move(t));
  } else if (head == ":constants") {
    for (TypedName& t : r.typed_list(s, 1, false)) d.constants.push_back(std::move(t));
  } else if (head == ":predicates") {
    predicates(r, s, d);
  } else if (head == ":action") {
    d.actions.push_back(action(r, s));
  } else if (head == ":functions") {
    r.unsupported(s, "numeric fluents");
  } else if (head == ":durative-action") {
    r.unsupported(s, "durative actions");
  } else if (head == ":derived") {
    r.unsupported(s, "derived predicates");
  } else if (head == ":constraints") {
    r.unsupported(s, "state-trajectory constraints");
  } else {
    r.expected(s.items.front(), "a domain section (:requirements, :types, :constants, :predicates or :action)");
  }
}

}  // namespace

std::optional<DomainDef> parse_domain(const diag::SourceManager& sources, diag::FileId file,
                                      diag::DiagnosticEngine& diags) {
  return detail::read_define<DomainDef>(sources, file, diags, "domain", section, [](const Reader&, const Sexpr&, DomainDef&) {});
}

}  // namespace aip::pddl
