// The text trace of a search.
#include "aip/planner/observer.hpp"

#include <ostream>

namespace aip::planner {

void PlanTrace::refinement(const Refinement& r) {
  out_ << std::string(r.depth, ' ') << '[' << r.choice << '/' << r.choices << "] " << r.flaw << ": " << r.how
       << (r.applied ? "" : "  FAILED") << '\n';
}

void PlanTrace::dead_end(const DeadEnd& d) {
  out_ << std::string(d.depth, ' ') << "dead end: nothing " << (d.kind == FlawKind::open_condition ? "achieves " : "resolves ")
       << d.flaw << '\n';
}

void PlanTrace::backtrack(std::size_t from_depth, std::size_t to_depth) {
  out_ << std::string(to_depth, ' ') << "back from depth " << from_depth << " to " << to_depth << '\n';
}

}  // namespace aip::planner
