// Internal to the planner, not part of the public API (nothing outside engine/planner includes
// engine/planner/detail/): the codesignation store of a partial plan. Variables fall into
// classes (union-find) that may hold a value and carry the characteristic their object must
// have; pairs of terms are kept apart (non-codesignation). Every change is journalled, so the
// search returns to a mark without copying.
#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <utility>
#include <vector>

#include "aip/planner/expansion.hpp"

namespace aip::planner::detail {

class Bindings {
 public:
  /// Where the store stood: rolling back to it undoes every change made since.
  struct Mark {
    std::size_t journal = 0, neq = 0, vars = 0;
  };

  explicit Bindings(const Domain& d) : d_(d) {}

  /// Starts over with the variables of `vars`, each its own class.
  void reset(const VarSpace& vars);
  /// A new variable in a class of its own.
  VarId fresh(const VarInfo& info);

  [[nodiscard]] const VarSpace& vars() const { return vars_; }
  [[nodiscard]] VarId root(VarId v) const;
  /// The term `t` stands for now: its class's value, or the variable that names its class.
  [[nodiscard]] Term resolve(Term t) const;
  /// What the object of the class rooted at `root` must have, or null.
  [[nodiscard]] const model::Characteristic* restriction(VarId root) const { return restriction_[root]; }
  /// The pairs of terms kept apart, as given (resolve them to compare).
  [[nodiscard]] const std::vector<std::pair<Term, Term>>& separations() const { return neq_; }

  /// Makes a and b one (codesignation); false if they cannot be (two constants, a restriction
  /// the constant lacks, a separation violated). On false the caller rolls back.
  bool unify(Term a, Term b);
  bool unify_fluents(const Fluent& a, const Fluent& b);
  /// Keeps a and b apart (non-codesignation); false if they are one already.
  bool keep_apart(Term a, Term b);
  /// Makes `v op want` hold: `=` by unifying, any other comparison only if it holds already.
  bool establish_value(Term v, Op op, Term want);

  [[nodiscard]] bool possibly_equal(Term a, Term b) const;
  [[nodiscard]] bool possibly_same(const Fluent& f, const Fluent& g) const;
  [[nodiscard]] bool necessarily_same(const Fluent& f, const Fluent& g) const;
  /// A value `v` given to a fluent possibly (necessarily) satisfies `op want`. Orderings are
  /// decided on known values only, so beyond `=` "possibly" is "necessarily".
  [[nodiscard]] bool possibly_satisfies(Term v, Op op, Term want) const;
  [[nodiscard]] bool necessarily_satisfies(Term v, Op op, Term want) const;

  [[nodiscard]] Mark mark() const { return {journal_.size(), neq_.size(), vars_.vars.size()}; }
  /// Counts the changes to what terms may stand for (unions, values, restrictions,
  /// separations, and undoing any), so that what is computed from the bindings can be kept
  /// while it stays the same. A fresh variable changes nothing about the others.
  [[nodiscard]] std::uint64_t changes() const { return changes_; }
  void rollback(const Mark& m);

  /// For explanations: the variables on the way from `v` to its class's root, root included.
  void chain(VarId v, std::set<VarId>& into) const;
  /// The variable whose parent, value or restriction the journal's entry `j` changed.
  [[nodiscard]] VarId changed(std::size_t j) const { return journal_[j].index; }

 private:
  enum class Undo : std::uint8_t { parent, value, restriction };
  struct Entry {
    Undo kind;
    VarId index;
    VarId old = 0;
    std::optional<ConstId> old_value;
    const model::Characteristic* old_restriction = nullptr;
  };

  [[nodiscard]] bool violates_neq() const;

  const Domain& d_;
  VarSpace vars_;
  std::vector<VarId> parent_;
  std::vector<std::optional<ConstId>> value_;
  std::vector<const model::Characteristic*> restriction_;
  std::vector<std::pair<Term, Term>> neq_;
  std::vector<Entry> journal_;
  std::uint64_t changes_ = 0;
};

}  // namespace aip::planner::detail
