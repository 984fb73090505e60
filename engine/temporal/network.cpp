// Dense storage of temporal networks with amortised growth.
#include "aip/temporal/network.hpp"

#include <algorithm>
#include <cassert>

namespace aip::temporal {

Network::Network(std::size_t n) {
  grow(n);
  for (std::size_t i = 0; i < n; ++i) add_node(std::to_string(i));
}

Network::Network(const Network& other) { *this = other; }

Network& Network::operator=(const Network& other) {
  if (this == &other) return *this;
  nodes_ = other.nodes_;
  by_name_ = other.by_name_;
  const std::size_t n = other.nodes_.size();
  rel_.resize(n * n);  // keeps this one's allocation where it is large enough
  for (std::size_t i = 0; i < n; ++i) {
    std::copy_n(other.rel_.begin() + static_cast<std::ptrdiff_t>(i * other.stride_), n,
                rel_.begin() + static_cast<std::ptrdiff_t>(i * n));
  }
  stride_ = n;
  return *this;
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
  // Every label outside the nodes' square is universal (grow fills new room so, truncate
  // resets what it drops): the new row and column need nothing but their diagonal, and a
  // node added to thousands costs no walk down a column.
  rel_[id * stride_ + id] = Base::equal;
  return id;
}

std::optional<NodeId> Network::find(std::string_view name) const {
  auto it = by_name_.find(std::string(name));
  if (it == by_name_.end()) return std::nullopt;
  return it->second;
}

void Network::copy_block(const Network& from, NodeId at) {
  const std::size_t k = from.size();
  assert(at + k <= size());
  for (std::size_t a = 0; a < k; ++a) {
    std::copy_n(from.rel_.begin() + static_cast<std::ptrdiff_t>(a * from.stride_), k,
                rel_.begin() + static_cast<std::ptrdiff_t>((at + a) * stride_ + at));
  }
}

void Network::truncate(std::size_t n) {
  const std::size_t size = nodes_.size();
  if (n >= size) return;
  // The dropped rows and columns go back to universal, as add_node expects of unused room.
  for (std::size_t i = 0; i < size; ++i) {
    const std::size_t from = i < n ? n : 0;
    std::fill_n(rel_.begin() + static_cast<std::ptrdiff_t>(i * stride_ + from), size - from, Relation::universal());
  }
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
