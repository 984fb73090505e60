// The planner's representation of conditions and effects: state variables over interned
// symbols and constants, so that an .aip attribute path (`board-7.attached-to = slot-3`) and a
// PDDL relational atom (`(on a b)`, read as `on(a, b) = yes`) are the same kind of thing.
//
// A fluent is a function symbol applied to terms; a literal compares a fluent's value with a
// term; an effect assigns a term to a fluent. Terms are variables (of a schema or a plan) or
// constants (interned model values: objects, symbols, booleans, quantities, positions, nil).
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "aip/model/model.hpp"

namespace aip::planner {

using Symbol = std::uint32_t;
using ConstId = std::uint32_t;
using VarId = std::uint32_t;

/// Interned names of attributes (and, for PDDL, predicates).
class SymbolTable {
 public:
  Symbol intern(std::string_view name);
  [[nodiscard]] const std::string& name(Symbol s) const { return names_[s]; }
  [[nodiscard]] std::size_t size() const { return names_.size(); }

 private:
  std::vector<std::string> names_;
  std::unordered_map<std::string, Symbol> ids_;
};

/// Interned constants: two equal model values get the same id, so comparing terms is comparing
/// integers. Objects are keyed by identity, other values by kind and printed form.
class ConstantPool {
 public:
  ConstId intern(const model::Value& v);
  ConstId object(const model::Instance* inst);
  ConstId boolean(bool b);
  ConstId nil();
  [[nodiscard]] const model::Value& value(ConstId c) const { return values_[c]; }
  [[nodiscard]] std::size_t size() const { return values_.size(); }

 private:
  std::vector<model::Value> values_;
  std::unordered_map<std::string, ConstId> ids_;
};

struct Term {
  enum class Kind : std::uint8_t { variable, constant };
  Kind kind = Kind::constant;
  std::uint32_t id = 0;

  static Term var(VarId v) { return {Kind::variable, v}; }
  static Term constant(ConstId c) { return {Kind::constant, c}; }
  [[nodiscard]] bool is_var() const { return kind == Kind::variable; }
  friend bool operator==(const Term&, const Term&) = default;
};

/// `attr(args…)`: for .aip attributes one argument, the object.
struct Fluent {
  Symbol attr = 0;
  std::vector<Term> args;
  friend bool operator==(const Fluent&, const Fluent&) = default;
};

using Op = model::Op;

/// `fluent op value`, or, with `binding` set, `args[0] op value` between two terms (a variable
/// compared with an object, say), which constrains bindings and no state.
struct Literal {
  Fluent fluent;
  Op op = Op::eq;
  Term value;
  bool binding = false;
  const model::Condition* origin = nullptr;  ///< the condition it was compiled from
  /// Where it was written: its condition's range, or for the read of a subtask's argument
  /// (`Front?.coordinates` in a call) that argument's. Invalid for literals made by hand.
  diag::SourceRange where;
};

/// `fluent := value`, from the end of the step on.
struct Effect {
  Fluent fluent;
  Term value;
  bool main = true;  ///< a main effect (a reason to choose the step) or a side effect
  const model::Condition* origin = nullptr;
};

/// True if `v` satisfies `have op want` for constants: equality for every kind, the order only
/// between quantities of one dimension (anything else never satisfies an ordering).
[[nodiscard]] bool satisfies(const model::Value& have, Op op, const model::Value& want);

/// The same for interned constants: one constant is equal to itself (so `=`, `<=` and `>=`
/// hold), and two different ones are compared by value.
[[nodiscard]] bool satisfies(const ConstantPool& pool, ConstId have, Op op, ConstId want);

}  // namespace aip::planner
