// The independent plan checker. It knows nothing of how a plan was found: it takes ground steps
// (conditions at their start, effects at their end), the temporal network over them and the
// initial state, fixes the network to scenarios, orders the endpoints linearly and executes the
// plan symbolically in each order, verifying every condition and then the goal.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aip/planner/world.hpp"
#include "aip/temporal/network.hpp"
#include "aip/temporal/search.hpp"

namespace aip::planner {

/// A ground condition; with `binding`, `lhs op value` between constants (no state).
struct GroundCondition {
  Fluent fluent;
  Op op = Op::eq;
  ConstId value = 0;
  bool binding = false;
  ConstId lhs = 0;
  std::string text;  ///< as printed in failures
};

/// A quantified condition with the scope's variables bound: the checker reads its range and body
/// itself, in the state, for every object of the world that has its characteristic.
struct GroundForall {
  const model::Forall* forall = nullptr;
  std::map<std::string, ConstId> names;  ///< the scope's variables
  std::optional<ConstId> self;
  std::string text;  ///< as printed in failures
};

struct GroundStep {
  std::string name;
  std::vector<GroundCondition> conditions;          ///< must hold as the step starts
  std::vector<std::pair<Fluent, ConstId>> effects;  ///< hold from its end on
  bool maintained = false;                          ///< conditions hold while it runs, too (primitives)
  std::vector<GroundForall> quantified = {};        ///< quantified conditions, held as `conditions` are
};

struct GroundPlan {
  std::vector<GroundStep> steps;
  temporal::Network network;  ///< node i is step i
  std::vector<GroundForall> goal_quantified;  ///< must hold at the end
};

struct CheckOptions {
  std::size_t scenarios = 4;       ///< scenarios of the network tried (the first always)
  std::uint64_t seed = 1;          ///< chooses the pair fixed first for each scenario after the first
  temporal::SearchLimits limits{200'000, {}};
};

struct CheckResult {
  bool ok = false;
  std::string failure;        ///< what went wrong, in the first order that failed
  std::size_t orders = 0;     ///< endpoint orders executed: one per scenario (a scenario orders every two endpoints)
};

[[nodiscard]] CheckResult check_plan(const Domain& d, const State& initial, const GroundPlan& plan,
                                     const std::vector<GroundCondition>& goals, const CheckOptions& options = {});
/// The same with the network given apart (`plan.network` is not read): the planner checks its
/// plan against its own network rather than a copy, which at thousands of steps is hundreds
/// of MB.
[[nodiscard]] CheckResult check_plan(const Domain& d, const State& initial, const GroundPlan& plan, const temporal::Network& network,
                                     const std::vector<GroundCondition>& goals, const CheckOptions& options = {});

}  // namespace aip::planner
