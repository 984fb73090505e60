// The world a problem plans in: its objects, their initial state (every known property value,
// then the problem's init), and its goal compiled to literals.
#pragma once

#include <optional>
#include <unordered_map>
#include <vector>

#include "aip/planner/expansion.hpp"

namespace aip::planner {

struct FluentHash {
  std::size_t operator()(const Fluent& f) const noexcept {
    std::size_t h = f.attr * 0x9E3779B97F4A7C15ULL;
    for (const Term& t : f.args) h = (h ^ (t.id * 2 + (t.is_var() ? 1 : 0))) * 0x100000001B3ULL;
    return h;
  }
};

/// Values of ground fluents. A fluent with no value is unknown: it satisfies no condition.
class State {
 public:
  [[nodiscard]] std::optional<ConstId> get(const Fluent& f) const {
    auto it = values_.find(f);
    return it == values_.end() ? std::nullopt : std::optional<ConstId>(it->second);
  }
  void set(const Fluent& f, ConstId v) { values_[f] = v; }
  [[nodiscard]] const std::unordered_map<Fluent, ConstId, FluentHash>& values() const { return values_; }

 private:
  std::unordered_map<Fluent, ConstId, FluentHash> values_;
};

struct World {
  const model::Problem* problem = nullptr;
  std::vector<const model::Instance*> objects;  ///< the global ones and the problem's own
  State initial;
  VarSpace vars;               ///< the goal's variables
  std::vector<Literal> goals;  ///< the goal's conditions (reads of chains first)
  std::vector<Quantified> goal_quantified;  ///< the goal's quantified conditions
  const model::Subtask* perform = nullptr;
};

/// Builds the world of `problem`. An init condition that reads an unknown value (a chain through
/// a property with no value) is skipped and named in `unresolved`.
[[nodiscard]] World make_world(Domain& d, const model::Problem& problem, std::vector<std::string>* unresolved = nullptr);

/// The value `root.a.b…` has in `state`, following `attrs`; nullopt where a step is unknown.
[[nodiscard]] std::optional<ConstId> path_value(Domain& d, const State& state, ConstId root,
                                                const std::vector<std::string>& attrs);

/// True if the constant is an object that has `c` (or `c` is null).
[[nodiscard]] bool has_characteristic(const Domain& d, ConstId object, const model::Characteristic* c);

}  // namespace aip::planner
