// Nogoods of the consistency search: recording, and checking them as labels narrow.
#include "aip/temporal/detail/nogoods.hpp"

#include <algorithm>

#include "aip/temporal/sparse.hpp"

namespace aip::temporal::detail {

void Nogoods::add(std::vector<Decision> literals) {
  if (literals.empty()) return;
  auto by_edge = [](const Decision& a, const Decision& b) {
    return a.edge != b.edge ? a.edge < b.edge : a.part.bits() < b.part.bits();
  };
  std::sort(literals.begin(), literals.end(), by_edge);
  // The same nogood again (a restart can find it twice) adds nothing.
  if (const auto first = on_.find(index(literals.front().edge)); first != on_.end()) {
    for (std::uint32_t id : first->second) {
      const std::vector<Decision>& other = all_[id].literals;
      if (other.size() == literals.size() && std::equal(other.begin(), other.end(), literals.begin(), [](const auto& a, const auto& b) {
            return a.edge == b.edge && a.part == b.part;
          })) {
        return;
      }
    }
  }
  const auto id = static_cast<std::uint32_t>(all_.size());
  for (const Decision& d : literals) {
    std::vector<std::uint32_t>& on = on_[index(d.edge)];
    if (on.empty() || on.back() != id) on.push_back(id);
  }
  literals_ += literals.size();
  all_.push_back({std::move(literals), 0});
}

template <typename Net>
Nogoods::Outcome Nogoods::propagate(const Net& net, const std::vector<Edge>& changed) {
  Outcome out;
  ++calls_;
  for (Edge e : changed) {
    const auto on = on_.find(index(e));
    if (on == on_.end()) continue;
    for (std::uint32_t id : on->second) {
      Nogood& g = all_[id];
      if (g.seen == calls_) continue;
      g.seen = calls_;
      const Decision* open = nullptr;
      std::size_t open_count = 0;
      bool satisfied = false;
      for (const Decision& d : g.literals) {
        if (holds(net, d)) continue;
        if (refuted(net, d)) {
          satisfied = true;
          break;
        }
        open = &d;
        if (++open_count > 1) break;
      }
      if (satisfied || open_count > 1) continue;
      if (open_count == 0) {
        out.conflict = true;
        return out;
      }
      out.units.push_back(*open);
    }
  }
  return out;
}

template Nogoods::Outcome Nogoods::propagate(const Network&, const std::vector<Edge>&);
template Nogoods::Outcome Nogoods::propagate(const SparseNetwork&, const std::vector<Edge>&);

}  // namespace aip::temporal::detail
