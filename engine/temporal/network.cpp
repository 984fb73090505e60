// Dense storage of temporal networks with amortised growth.
#include "aip/temporal/network.hpp"

#include <algorithm>

namespace aip::temporal {

Network::Network(std::size_t n) {
  grow(n);
  for (std::size_t i = 0; i < n; ++i) add_node(std::to_string(i));
}

void Network::grow(std::size_t capacity) {
  if (capacity <= stride_) return;
  std::vector<Relation> next(capacity * capacity, Relation::universal());
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    std::copy_n(rel_.begin() + static_cast<std::ptrdiff_t>(i * stride_), nodes_.size(),
                next.begin() + static_cast<std::ptrdiff_t>(i * capacity));
  }
  rel_ = std::move(next);
  stride_ = capacity;
}

NodeId Network::add_node(std::string name, diag::SourceRange where) {
  if (auto it = by_name_.find(name); it != by_name_.end()) return it->second;
  auto id = static_cast<NodeId>(nodes_.size());
  if (nodes_.size() == stride_) grow(std::max<std::size_t>(8, stride_ * 2));
  by_name_.emplace(name, id);
  nodes_.push_back({std::move(name), where});
  for (NodeId k = 0; k < id; ++k) set(k, id, Relation::universal());
  rel_[id * stride_ + id] = Base::equal;
  return id;
}

std::optional<NodeId> Network::find(std::string_view name) const {
  auto it = by_name_.find(std::string(name));
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

void Network::truncate(std::size_t n) {
  while (nodes_.size() > n) {
    by_name_.erase(nodes_.back().name);
    nodes_.pop_back();
  }
}

void Network::reset_labels() {
  for (NodeId i = 0; i < size(); ++i) {
    for (NodeId j = 0; j < size(); ++j) rel_[i * stride_ + j] = i == j ? Relation(Base::equal) : Relation::universal();
  }
}

std::size_t Network::constraint_count() const {
  std::size_t n = 0;
  for (NodeId i = 0; i < size(); ++i)
    for (NodeId j = i + 1; j < size(); ++j) n += get(i, j).is_universal() ? 0 : 1;
  return n;
}

bool Network::is_scenario() const {
  for (NodeId i = 0; i < size(); ++i)
    for (NodeId j = i + 1; j < size(); ++j)
      if (!get(i, j).is_base()) return false;
  return true;
}

bool Network::has_empty_label() const {
  for (NodeId i = 0; i < size(); ++i)
    for (NodeId j = i + 1; j < size(); ++j)
      if (get(i, j).is_empty()) return true;
  return false;
}

bool operator==(const Network& a, const Network& b) {
  if (a.size() != b.size()) return false;
  for (NodeId i = 0; i < a.size(); ++i)
    for (NodeId j = i + 1; j < a.size(); ++j)
      if (a.get(i, j) != b.get(i, j)) return false;
  return true;
}

}  // namespace aip::temporal
