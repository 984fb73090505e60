// The relation sets the planner posts and tests, each named by what it says of the endpoints
// of x in `x R y`. All are pointisable, so path consistency decides networks made of them.
#pragma once

#include "aip/temporal/composition.hpp"

namespace aip::planner::relations {

using temporal::Relation;
using temporal::relations_where;

/// [<, m]: x ends before y starts (or as it starts).
inline constexpr Relation ends_before_start = relations_where([](int, int x2, int y1, int) { return x2 <= y1; });
/// x ends strictly before y ends.
inline constexpr Relation ends_before_end = relations_where([](int, int x2, int, int y2) { return x2 < y2; });
/// x ends strictly after y starts.
inline constexpr Relation ends_after_start = relations_where([](int, int x2, int y1, int) { return x2 > y1; });
/// x ends no earlier than y ends.
inline constexpr Relation ends_no_earlier = relations_where([](int, int x2, int, int y2) { return x2 >= y2; });
/// x and y end at the same instant.
inline constexpr Relation ends_together = relations_where([](int, int x2, int, int y2) { return x2 == y2; });
/// x starts no later than y starts.
inline constexpr Relation starts_no_later = relations_where([](int x1, int, int y1, int) { return x1 <= y1; });
/// [s, d, f, =]: x lies within y.
inline constexpr Relation within = relations_where([](int x1, int x2, int y1, int y2) { return y1 <= x1 && x2 <= y2; });

}  // namespace aip::planner::relations
