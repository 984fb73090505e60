// Internal to the planner, not part of the public API: the flaws of a partial plan (open
// conditions, threats to causal links, clashes of two writes at one instant), which one to
// repair next, the alternatives for repairing it, and applying one.
#pragma once

#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "aip/planner/detail/library.hpp"
#include "aip/planner/detail/partial_plan.hpp"

namespace aip::planner::detail {

/// One way of repairing a flaw.
struct Choice {
  enum class Kind : std::uint8_t {
    reuse, initial, insert, demote, promote, separate, codesignate, white_knight, bind, ends_first,
    disjunct,   ///< a case of a quantified condition's member: `first` is its index
    insertions,  ///< stands for the insertions, listed when it is reached
    more         ///< stands for the alternatives from the `first`-th on (Frame)
  };
  Kind kind = Kind::reuse;
  int producer = 0, effect = -1;  ///< reuse
  Fluent fact;                    ///< initial: the fact used
  ConstId fact_value = 0;
  const Operator* op = nullptr;   ///< insert
  int op_main = 0;                ///< insert: index into op->mains
  Term a, b;                      ///< separate / codesignate / bind
  int first = 0, second = 0;      ///< ends_first: step `first` ends before step `second` ends
};

[[nodiscard]] std::string_view to_string(Choice::Kind k);

struct Flaw {
  enum class Kind : std::uint8_t { none, open, threat, clash } kind = Kind::none;
  std::size_t index = 0;  ///< into the plan's open conditions, threats or clashes
};

/// The kind of a flaw as the observer names it (`f` is not none).
[[nodiscard]] inline FlawKind kind_of(const Flaw& f) {
  return f.kind == Flaw::Kind::threat ? FlawKind::threat : f.kind == Flaw::Kind::clash ? FlawKind::clash : FlawKind::open_condition;
}

class Flaws {
 public:
  Flaws(PartialPlan& plan, Library& library, std::size_t max_steps) : plan_(plan), lib_(library), max_steps_(max_steps) {}

  /// The flaw to repair next (none when the plan has no flaw left). Marks done the threats and
  /// clashes that orders and bindings have made impossible.
  Flaw select();
  /// The ways of repairing `f`, the most promising first; empty at a dead end.
  std::vector<Choice> alternatives(const Flaw& f);
  /// Applies `c` to the plan; false if the plan became inconsistent (the caller rolls back).
  bool apply(const Flaw& f, const Choice& c);
  /// Lists the insertions of operators for open condition `i` (the `insertions` placeholder).
  void add_insertions(std::size_t i, std::vector<Choice>& out);
  /// True once an insertion was refused because the plan would exceed the step limit: a search
  /// that then runs out of choices has not shown there is no plan.
  [[nodiscard]] bool hit_step_limit() const { return hit_step_limit_; }

 private:
  /// The count of an open condition nothing can give now but that some action may write.
  static constexpr std::size_t deferred = ~std::size_t{0} - 1;

  // Open conditions (open_conditions.cpp).
  /// The count of open condition `i`'s ways (exact below `cap`; at or above it, only that
  /// it is not below), kept from an earlier selection while nothing it depends on changed.
  std::size_t count_alternatives(std::size_t i, std::size_t cap);
  std::size_t count_alternatives(const Open& o, std::size_t cap);
  std::vector<Choice> alternatives_open(std::size_t i);
  std::vector<Choice> alternatives_cases(const Open& o);
  [[nodiscard]] std::size_t cost(const Open& o, const Literal& l) const;
  [[nodiscard]] bool contradicts(int step, const std::vector<Literal>& chosen) const;
  /// How soon a quantified condition's member is decided: the count of its cases that do not
  /// contradict the step if at most one does, else just before the deferred conditions.
  [[nodiscard]] std::size_t open_cases(const Open& o) const;
  bool apply_open(std::size_t i, const Choice& c);
  [[nodiscard]] bool step_gives(std::size_t s, const Effect& x, const Open& o) const;
  [[nodiscard]] bool fact_gives(const Fluent& f, ConstId v, const Literal& l) const;
  [[nodiscard]] bool can_precede(int p, const Open& o) const;
  [[nodiscard]] bool loops(int step, const Literal& l) const;

  // Threats and clashes (threats.cpp).
  std::vector<Choice> alternatives_threat(const Threat& th);
  bool apply_threat(std::size_t i, const Choice& c);
  [[nodiscard]] bool is_precondition(const CausalLink& k) const;
  [[nodiscard]] std::vector<Choice> alternatives_clash(const Clash& c) const;
  bool apply_clash(std::size_t i, const Choice& ch);

  PartialPlan& plan_;
  Library& lib_;
  std::size_t max_steps_;
  bool hit_step_limit_ = false;
  /// count_alternatives' answers by open condition, with the plan's clock and the bindings'
  /// count when found. Orders and bindings only narrow and steps are only added until the
  /// plan goes back, so an answer stays right while neither changed what it depends on: in a
  /// hierarchy whose steps the expansion ordered, a selection reads thousands of them instead
  /// of counting each condition's ways among thousands of steps.
  struct Count {
    std::size_t n = 0, cap = 0;
    std::uint64_t at = 0, bindings = 0;
    bool known = false;
  };
  std::vector<Count> counts_;
  /// What the library offers a literal: whether any action writes such a value, and how many
  /// operators could be inserted to give it (`complete` unless counting stopped past one).
  /// The library's answer depends only on which of the literal's terms are known and as what,
  /// so it is kept by those: a plan of a hundred boards asks the same few thousand times.
  struct Offer {
    bool written = false, counted = false, complete = false;
    std::size_t operators = 0;
  };
  Offer& offered(const Literal& l);
  std::map<std::vector<std::int64_t>, Offer> offers_;
};

}  // namespace aip::planner::detail
