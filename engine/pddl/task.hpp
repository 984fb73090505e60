// A PDDL task in the planner's representation: predicates are planner Symbols, objects are
// ConstIds (symbol values), and an atom `(on a b)` is the fluent on(a, b) with the value yes.
#pragma once

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/pddl/ast.hpp"
#include "aip/planner/term.hpp"

namespace aip::pddl {

using planner::ConstId;
using planner::Symbol;

/// A parameter of an action schema: its variable is its index; `domain` lists the objects of
/// its type (every object when untyped), in declaration order.
struct Param {
  std::string name;  ///< with its '?'
  std::vector<ConstId> domain;
};

/// A lifted action: preconditions are literals `p(…) = yes` (`= no` for a negative one), or
/// binding literals `?x = ?y` / `?x != ?y` for (in)equality; effects assign yes (add) or no
/// (delete). `pre_where[i]` is the text of precondition i.
struct Schema {
  std::string name;
  std::vector<Param> params;
  std::vector<planner::Literal> precondition;
  std::vector<diag::SourceRange> pre_where;
  std::vector<planner::Effect> effects;
  diag::SourceRange where;
};

struct Task {
  planner::SymbolTable symbols;
  planner::ConstantPool constants;
  ConstId yes = 0;
  ConstId no = 0;
  std::vector<ConstId> objects;                ///< domain constants, then problem objects
  std::vector<std::vector<std::string>> object_types;  ///< per object: its type and every ancestor
  std::vector<std::size_t> arity;              ///< per predicate Symbol (the symbol "=" included)
  std::vector<Schema> schemas;
  std::vector<planner::Fluent> init;           ///< ground atoms true at the start
  std::vector<planner::Literal> goal;          ///< a conjunction of ground literals
  std::vector<diag::SourceRange> goal_where;
  std::string domain_name;
  std::string problem_name;
  diag::SourceRange problem_where;  ///< the problem's `(define`: where "no plan" is reported

  [[nodiscard]] const std::string& name(ConstId c) const { return constants.value(c).text; }
  /// The object named `n`, if there is one.
  [[nodiscard]] std::optional<ConstId> object(std::string_view n) const;
  /// The index in `objects` of an object.
  [[nodiscard]] std::size_t object_index(ConstId c) const;
  /// `(on a b)` for a ground fluent.
  [[nodiscard]] std::string to_string(const planner::Fluent& f) const;
  /// `(on a b)`, `(not (on a b))`, `(= a b)` or `(not (= a b))` for a ground literal.
  [[nodiscard]] std::string to_string(const planner::Literal& l) const;
  /// A literal of `s` with its variables replaced by `args`.
  [[nodiscard]] planner::Literal ground(const planner::Literal& l, const std::vector<ConstId>& args) const;
  [[nodiscard]] planner::Fluent ground(const planner::Fluent& f, const std::vector<ConstId>& args) const;

  std::vector<std::size_t> object_slot;  ///< per ConstId: index in `objects` (or npos)
  std::unordered_map<std::string, ConstId> by_name;
};

/// Checks names, arities and types across the domain and the problem and builds the task.
/// Reports every error found (unknown predicates, types, objects or variables, wrong arities,
/// duplicates) and returns nullopt if there was one.
[[nodiscard]] std::optional<Task> build_task(const DomainDef& domain, const ProblemDef& problem,
                                             diag::DiagnosticEngine& diags);

}  // namespace aip::pddl
