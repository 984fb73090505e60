// A partial plan over a grounded task: steps (instances of ground actions, with step 0 the
// start, whose effects are the initial state, and step 1 the end, whose preconditions are the
// goal), causal links, the closed ordering, open conditions and threats; and the refinements
// that repair one flaw each.
#pragma once

#include <cstdint>
#include <vector>

#include "aip/pocl/detail/costs.hpp"
#include "aip/pocl/detail/order.hpp"
#include "aip/statespace/ground.hpp"

namespace aip::pocl::detail {

inline constexpr StepId start_step = 0;
inline constexpr StepId end_step = 1;

/// `from` makes `atom` true (false if `negated`) for `to`, and nothing may undo it between.
struct Link {
  StepId from = 0;
  StepId to = 0;
  AtomId atom = 0;
  bool negated = false;
};

/// A precondition of `step` not yet supported by a link.
struct OpenCondition {
  StepId step = 0;
  AtomId atom = 0;
  bool negated = false;
};

/// Step `step` may fall between the ends of link `link` and undo what it supports. Threats are
/// recorded when made; an ordering added later may resolve one without removing the record.
struct Threat {
  std::uint32_t link = 0;
  StepId step = 0;
};

struct PartialPlan {
  std::vector<ActionId> actions;  ///< per step (entries 0 and 1 unused)
  Order order;
  std::vector<Link> links;
  std::vector<OpenCondition> open;
  std::vector<Threat> threats;

  [[nodiscard]] std::size_t steps() const { return actions.size() - 2; }
  [[nodiscard]] std::size_t bytes() const {
    return sizeof(PartialPlan) + actions.capacity() * sizeof(ActionId) + order.bytes() +
           links.capacity() * sizeof(Link) + open.capacity() * sizeof(OpenCondition) +
           threats.capacity() * sizeof(Threat);
  }
};

/// The refinements of partial plans of one task.
class Refiner {
 public:
  /// Precondition: `task` outlives the refiner.
  explicit Refiner(const statespace::GroundTask& task);

  /// The null plan: start before end, the goal literals open at the end.
  [[nodiscard]] PartialPlan initial() const;

  /// True if step `s` of `p` makes the condition `c` hold after it.
  [[nodiscard]] bool supports(const PartialPlan& p, StepId s, const OpenCondition& c) const;
  /// True if threat `t` of `p` still is one (no ordering has put its step outside the link).
  [[nodiscard]] bool live(const PartialPlan& p, const Threat& t) const;

  /// The plans that resolve threat `t` (the step before the link's producer, or after its
  /// consumer), appended to `out`.
  void resolve(const PartialPlan& p, const Threat& t, std::vector<PartialPlan>& out) const;
  /// The plans that support open condition `p.open[i]`: by a link from an existing step that may
  /// precede its step, or from a new step of each action that achieves it; appended to `out`.
  void support(const PartialPlan& p, std::size_t i, std::vector<PartialPlan>& out) const;

  /// The existing steps that could support `c` (may precede its step and achieve it).
  [[nodiscard]] std::size_t reusable(const PartialPlan& p, const OpenCondition& c) const;
  /// The actions that achieve the literal (atom, negated).
  [[nodiscard]] const std::vector<ActionId>& achievers_of(AtomId a, bool negated) const {
    return negated ? achievers_.deleters[a] : achievers_.adders[a];
  }

 private:
  [[nodiscard]] bool clobbers(const PartialPlan& p, StepId s, const Link& l) const;
  [[nodiscard]] bool threatens(const PartialPlan& p, StepId s, const Link& l) const;
  void link(PartialPlan& p, StepId from, const OpenCondition& c) const;
  StepId add_step(PartialPlan& p, ActionId a) const;

  const statespace::GroundTask& task_;
  Achievers achievers_;
  std::vector<bool> initially_;  // per atom: true at the start
};

}  // namespace aip::pocl::detail
