// PDDL's surface syntax: s-expressions read from source text, every node with its source range.
#pragma once

#include <string>
#include <vector>

#include "aip/diag/diagnostic.hpp"

namespace aip::pddl {

/// An atom (a name, a `?variable`, a `:keyword`, a number) or a parenthesised list.
/// Names are lowercased: PDDL is case-insensitive.
struct Sexpr {
  enum class Kind : unsigned char { atom, list };
  Kind kind = Kind::atom;
  std::string text;            ///< for atoms, lowercased
  std::vector<Sexpr> items;    ///< for lists
  diag::SourceRange where;     ///< the atom, or the list from '(' to ')'

  [[nodiscard]] bool is_atom() const { return kind == Kind::atom; }
  [[nodiscard]] bool is_list() const { return kind == Kind::list; }
  [[nodiscard]] bool is(std::string_view word) const { return is_atom() && text == word; }
  /// True for a list whose first item is the atom `head`.
  [[nodiscard]] bool headed(std::string_view head) const {
    return is_list() && !items.empty() && items.front().is(head);
  }
};

/// Reads the top-level s-expressions of `file`; comments run from ';' to the end of the line.
/// On an unbalanced parenthesis reports one error (pddl_unclosed or pddl_unexpected_close)
/// and returns an empty vector.
[[nodiscard]] std::vector<Sexpr> read_sexprs(const diag::SourceManager& sources, diag::FileId file,
                                             diag::DiagnosticEngine& diags);

/// How a node is named in "expected …, found …" messages: `'word'`, `a list`, `the end of the list`.
[[nodiscard]] std::string describe(const Sexpr& e);

}  // namespace aip::pddl
