// The parsed PDDL domain and problem, as written (names, not ids), each node with its source range.
#pragma once

#include <string>
#include <vector>

#include "aip/diag/source.hpp"

namespace aip::pddl {

/// `name - type` or `name - (either t1 t2)` in a typed list; `types` is empty for an untyped
/// name (which PDDL reads as `object`).
struct TypedName {
  std::string name;
  std::vector<std::string> types;
  diag::SourceRange where;
};

/// `(pred t1 t2 …)`, or `(= t1 t2)` with `predicate` "=". Terms are `?variables` or names.
struct Atom {
  std::string predicate;
  std::vector<std::string> args;
  std::vector<diag::SourceRange> arg_where;
  diag::SourceRange where;
};

/// An atom or its negation: the literals of a STRIPS precondition or goal.
struct LiteralDef {
  Atom atom;
  bool negated = false;
  diag::SourceRange where;  ///< the whole literal, `(not …)` included
};

struct PredicateDef {
  std::string name;
  std::vector<TypedName> params;
  diag::SourceRange where;
};

struct ActionDef {
  std::string name;
  std::vector<TypedName> params;
  std::vector<LiteralDef> precondition;  ///< a conjunction
  std::vector<Atom> add;
  std::vector<Atom> del;
  diag::SourceRange where;
  diag::SourceRange name_where;
};

struct DomainDef {
  std::string name;
  std::vector<std::string> requirements;
  std::vector<TypedName> types;  ///< each declared type with its parents (`types`)
  std::vector<TypedName> constants;
  std::vector<PredicateDef> predicates;
  std::vector<ActionDef> actions;
  diag::SourceRange where;
};

struct ProblemDef {
  std::string name;
  std::string domain;
  diag::SourceRange domain_where;
  std::vector<TypedName> objects;
  std::vector<Atom> init;
  std::vector<LiteralDef> goal;  ///< a conjunction
  diag::SourceRange goal_where;
  diag::SourceRange where;
};

}  // namespace aip::pddl
