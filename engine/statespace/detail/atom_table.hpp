// Ground atoms interned to dense ids, indexed by predicate and by (predicate, position, object)
// for the joins of grounding.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include "aip/planner/term.hpp"

namespace aip::statespace::detail {

/// FNV-1a over a vector of ids: the key of an atom or of a binding.
struct KeyHash {
  std::size_t operator()(const std::vector<std::uint32_t>& k) const {
    std::size_t h = 0xcbf29ce484222325ULL;
    for (std::uint32_t x : k) h = (h ^ x) * 0x100000001b3ULL;
    return h;
  }
};

class AtomTable {
 public:
  using Id = std::uint32_t;

  Id intern(const planner::Fluent& f, bool& fresh) {
    auto [it, inserted] = ids_.try_emplace(key(f), static_cast<Id>(atoms_.size()));
    fresh = inserted;
    if (inserted) {
      atoms_.push_back(f);
      if (by_pred_.size() <= f.attr) by_pred_.resize(f.attr + 1);
      by_pred_[f.attr].push_back(it->second);
      for (std::size_t pos = 0; pos < f.args.size(); ++pos) by_arg_[arg_key(f.attr, pos, f.args[pos].id)].push_back(it->second);
    }
    return it->second;
  }
  [[nodiscard]] std::optional<Id> find(const planner::Fluent& f) const {
    auto it = ids_.find(key(f));
    if (it == ids_.end()) return std::nullopt;
    return it->second;
  }
  [[nodiscard]] const planner::Fluent& atom(Id a) const { return atoms_[a]; }
  [[nodiscard]] std::size_t size() const { return atoms_.size(); }
  /// The atoms of a predicate, in the order they were interned.
  [[nodiscard]] const std::vector<Id>& of(planner::Symbol p) const { return p < by_pred_.size() ? by_pred_[p] : none_; }
  /// The atoms of a predicate with `c` at argument position `pos`.
  [[nodiscard]] const std::vector<Id>& with(planner::Symbol p, std::size_t pos, planner::ConstId c) const {
    auto it = by_arg_.find(arg_key(p, pos, c));
    return it == by_arg_.end() ? none_ : it->second;
  }

 private:
  static std::vector<std::uint32_t> key(const planner::Fluent& f) {
    std::vector<std::uint32_t> k{f.attr};
    for (const planner::Term& t : f.args) k.push_back(t.id);
    return k;
  }
  static std::uint64_t arg_key(planner::Symbol p, std::size_t pos, planner::ConstId c) {
    return (std::uint64_t{p} << 40U) | (std::uint64_t{pos} << 32U) | c;
  }

  std::vector<planner::Fluent> atoms_;
  std::unordered_map<std::vector<std::uint32_t>, Id, KeyHash> ids_;
  std::vector<std::vector<Id>> by_pred_;
  std::unordered_map<std::uint64_t, std::vector<Id>> by_arg_;
  std::vector<Id> none_;
};

}  // namespace aip::statespace::detail
