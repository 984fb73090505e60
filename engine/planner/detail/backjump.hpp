// Internal to the planner, not part of the public API: the search stack and conflict-directed
// backjumping. A failure is explained by the frames whose choices caused it; the search goes
// back to the deepest of them and skips the frames in between, since no choice of theirs
// could help.
#pragma once

#include <algorithm>
#include <optional>
#include <set>
#include <vector>

#include "aip/planner/detail/flaws.hpp"

namespace aip::planner::detail {

/// The frames (by depth in the search stack) whose choices explain a failure: every frame
/// below `prefix`, and `extra`.
struct Conflicts {
  std::size_t prefix = 0;
  std::set<std::size_t> extra;

  void add(std::size_t f) {
    if (f >= prefix) extra.insert(f);
  }
  void add_all_below(std::size_t k) {
    prefix = std::max(prefix, k);
    extra.erase(extra.begin(), extra.lower_bound(prefix));
  }
  void merge(const Conflicts& o) {
    add_all_below(o.prefix);
    for (std::size_t f : o.extra) add(f);
  }
  [[nodiscard]] std::optional<std::size_t> deepest() const {
    if (!extra.empty()) return *extra.rbegin();
    if (prefix > 0) return prefix - 1;
    return std::nullopt;
  }
  void remove(std::size_t h) {  // h is the deepest
    if (!extra.empty() && *extra.rbegin() == h) extra.erase(h);
    else if (prefix == h + 1) prefix = h;
  }
};

/// One choice point: the plan before it, the flaw, its alternatives and the next to try.
/// `choices` holds a part of the alternatives only, from the `offset`-th of `total` on: a
/// condition in a plan of thousands of steps has thousands of steps to reuse, and the frames
/// of a deep search holding them all grew as the square of the plan. A `more` choice at its
/// end stands for the rest, listed again when it is reached (with the plan back at `mark`,
/// the list is the same).
struct Frame {
  PartialPlan::Mark mark;
  Flaw flaw;
  std::vector<Choice> choices;
  std::size_t next = 0;
  Conflicts conflicts;  ///< of the choices tried so far that failed
  std::size_t offset = 0, total = 0;
};

/// The frame of `stack` whose choice added entry `index` of the list that `field(mark)`
/// measures, or nullopt if the setup did.
template <class Field>
std::optional<std::size_t> owner(const std::vector<Frame>& stack, Field field, std::size_t index) {
  auto it = std::upper_bound(stack.begin(), stack.end(), index,
                             [&](std::size_t i, const Frame& f) { return i < field(f.mark); });
  if (it == stack.begin()) return std::nullopt;
  return static_cast<std::size_t>(it - stack.begin() - 1);
}

/// Why open condition `i`, for which nothing in the plan, the initial state or the library can
/// give a satisfying value, cannot be achieved: the frame that made the condition and those
/// that bound its terms (the classes of its variables, their values, restrictions and
/// non-codesignations). As long as those choices stand, no other choice can help: no action
/// writes such a value, and bindings only narrow. Otherwise (nullopt), every frame may matter.
[[nodiscard]] std::optional<Conflicts> explain_dead_end(const std::vector<Frame>& stack, const PartialPlan& plan,
                                                        const Library& library, std::size_t i);

}  // namespace aip::planner::detail
