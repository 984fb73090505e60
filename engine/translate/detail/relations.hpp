// The relations between two steps that orderings in stages decide: one in a later stage than the
// other, or both in one stage at once.
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include "aip/temporal/relation.hpp"

namespace aip::translate::detail {

/// One ends in a stage before the other starts.
constexpr temporal::Relation before_or_meets() {
  return temporal::Relation(temporal::Base::before) | temporal::Base::meets;
}
constexpr temporal::Relation after_or_met() {
  return temporal::Relation(temporal::Base::after) | temporal::Base::met_by;
}
/// They share a stage.
constexpr temporal::Relation overlapping() { return ~(before_or_meets() | after_or_met()); }

}  // namespace aip::translate::detail
