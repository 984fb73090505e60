// Watching the planner's search: an observer passed in the options is told of every
// refinement tried, every dead end and every backtrack, for tracing and tests. The library
// itself never prints; PlanTrace writes the events as text to a stream the caller chooses.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <string>

#include "aip/diag/source.hpp"

namespace aip::planner {

enum class FlawKind : std::uint8_t { open_condition, threat, clash };

/// A refinement the search tried: the `choice`-th (from 1) of the `choices` ways of repairing
/// a flaw, at `depth` (the number of choices it stands on, itself included). Every refinement
/// counts in PlanStats::nodes.
struct Refinement {
  std::size_t depth = 0;
  std::size_t choice = 0, choices = 0;
  FlawKind kind = FlawKind::open_condition;
  std::string flaw;  ///< as the plan stood: `a.clean = no for goal`, `threat grasp-2 to …`
  std::string how;   ///< `reuse grasp-2`, `insert clean(a)`, `promote`, `end first vent-1`, …
  bool applied = false;  ///< false: it made the plan inconsistent at once and was undone
};

/// A flaw nothing can repair in the plan as it stands; its repair would have been at `depth`.
struct DeadEnd {
  std::size_t depth = 0;
  FlawKind kind = FlawKind::open_condition;
  std::string flaw;
  diag::SourceRange where;  ///< where its condition was written, as PlanResult::failure_where
  int step = -1;            ///< the step whose condition it is, as PlanResult::failure_step
};

/// Receives the search's events as they happen. Every member does nothing by default; the
/// texts are only made when an observer is given. An observer must not throw.
class PlanObserver {
 public:
  PlanObserver() = default;
  PlanObserver(const PlanObserver&) = default;
  PlanObserver& operator=(const PlanObserver&) = default;
  virtual ~PlanObserver() = default;

  virtual void refinement(const Refinement& /*r*/) {}
  virtual void dead_end(const DeadEnd& /*d*/) {}
  /// The search went back from `from_depth` choices to `to_depth`: from_depth - to_depth
  /// refinements undone, which PlanStats::backtracks counts.
  virtual void backtrack(std::size_t /*from_depth*/, std::size_t /*to_depth*/) {}
};

/// Writes every event as a line, indented by depth: `[1/3] a.clean = no for goal: insert
/// clean(a)`, with `  FAILED` after a refinement that failed at once.
class PlanTrace : public PlanObserver {
 public:
  explicit PlanTrace(std::ostream& out) : out_(out) {}
  void refinement(const Refinement& r) override;
  void dead_end(const DeadEnd& d) override;
  void backtrack(std::size_t from_depth, std::size_t to_depth) override;

 private:
  std::ostream& out_;
};

}  // namespace aip::planner
