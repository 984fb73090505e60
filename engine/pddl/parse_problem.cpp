// The problem parser: `(define (problem NAME) (:domain D) SECTION…)` into a ProblemDef.
#include "aip/pddl/detail/reader.hpp"
#include "aip/pddl/parse.hpp"

namespace aip::pddl {

namespace {

using detail::Reader;

void init(const Reader& r, const Sexpr& s, ProblemDef& p) {
  for (std::size_t i = 1; i < s.items.size(); ++i) {
    const Sexpr& e = s.items[i];
    if (e.headed("not")) continue;  // closed world: a negative initial fact says nothing more
    Atom a = r.atom(e);
    if (a.predicate == "=") r.unsupported(e, "numeric fluents");
    for (std::size_t k = 0; k < a.args.size(); ++k) {
      if (a.args[k][0] == '?') r.expected(e.items[k + 1], "an object name (the initial state is ground)");
    }
    p.init.push_back(std::move(a));
  }
}

void section(const Reader& r, const Sexpr& s, ProblemDef& p) {
  if (!s.is_list() || s.items.empty() || !s.items.front().is_atom()) r.expected(s, "a problem section such as '(:init …)'");
  const std::string& head = s.items.front().text;
  if (head == ":domain") {
    if (s.items.size() != 2) r.expected(s, "'(:domain NAME)'");
    p.domain = r.name(s.items[1], "a domain name");
    p.domain_where = s.items[1].where;
  } else if (head == ":objects") {
    for (TypedName& t : r.typed_list(s, 1, false)) p.objects.push_back(std::move(t));
  } else if (head == ":init") {
    init(r, s, p);
  } else if (head == ":goal") {
    if (s.items.size() != 2) r.expected(s, "'(:goal CONDITION)'");
    r.condition(s.items[1], p.goal);
    p.goal_where = s.items[1].where;
  } else if (head == ":requirements" || head == ":situation" || head == ":length") {
    // PDDL 1.2 leftovers and the domain's requirements again: nothing to read.
  } else if (head == ":metric") {
    r.warn(diag::DiagId::pddl_metric_ignored, s, ":metric");
  } else if (head == ":constraints") {
    r.unsupported(s, "state-trajectory constraints");
  } else {
    r.expected(s.items.front(), "a problem section (:domain, :objects, :init or :goal)");
  }
}

}  // namespace

std::optional<ProblemDef> parse_problem(const diag::SourceManager& sources, diag::FileId file,
                                        diag::DiagnosticEngine& diags) {
  return detail::read_define<ProblemDef>(sources, file, diags, "problem", section,
                                         [](const Reader& r, const Sexpr& define, const ProblemDef& p) {
                                           if (p.domain.empty()) r.expected_more(define, "'(:domain NAME)'");
                                           if (!p.goal_where.valid()) r.expected_more(define, "'(:goal …)'");
                                         });
}

}  // namespace aip::pddl
