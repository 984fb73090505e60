// Computes the pointisable and ORD-Horn subclasses from the endpoint orderings of the 13 base
// relations, and the greedy ORD-Horn split of every relation.
#include "aip/temporal/subclass.hpp"

#include <algorithm>
#include <array>

#include "aip/temporal/composition.hpp"

namespace aip::temporal {

namespace {

// Endpoints of a pair of intervals: x-, x+, y-, y+.
constexpr int endpoint_count = 4;
using Endpoints = std::array<int, endpoint_count>;

// One placement of x and y on a few points realising each base relation.
std::array<Endpoints, base_count> representatives() {
  std::array<Endpoints, base_count> rep{};
  std::array<bool, base_count> seen{};
  for (int x1 = 0; x1 < 4; ++x1)
    for (int x2 = x1 + 1; x2 < 4; ++x2)
      for (int y1 = 0; y1 < 4; ++y1)
        for (int y2 = y1 + 1; y2 < 4; ++y2) {
          auto b = static_cast<std::size_t>(relate(x1, x2, y1, y2));
          if (!seen[b]) rep[b] = {x1, x2, y1, y2}, seen[b] = true;
        }
  return rep;
}

// Point-algebra relations as 3-bit sets over {<, =, >}.
constexpr unsigned lt = 1, eq = 2, gt = 4;
unsigned sign(int a, int b) { return a < b ? lt : (a == b ? eq : gt); }

// The base relations whose endpoints p and q stand in a point relation within `allowed`.
Relation where(const std::array<Endpoints, base_count>& rep, int p, int q, unsigned allowed) {
  Relation r;
  for (int b = 0; b < base_count; ++b) {
    const Endpoints& e = rep[static_cast<std::size_t>(b)];
    if (sign(e[static_cast<std::size_t>(p)], e[static_cast<std::size_t>(q)]) & allowed) r |= static_cast<Base>(b);
  }
  return r;
}

RelationClass compute_pointisable() {
  auto rep = representatives();
  // The four pairs that relate an endpoint of x to an endpoint of y.
  constexpr std::array<std::array<int, 2>, 4> cross = {{{0, 2}, {0, 3}, {1, 2}, {1, 3}}};
  RelationClass c;
  c.insert(Relation::empty());  // the conjunction that no endpoint ordering satisfies
  for (unsigned a = 1; a < 8; ++a)
    for (unsigned b = 1; b < 8; ++b)
      for (unsigned d = 1; d < 8; ++d)
        for (unsigned e = 1; e < 8; ++e) {
          std::array<unsigned, 4> choice = {a, b, d, e};
          Relation r = Relation::universal();
          for (std::size_t k = 0; k < cross.size(); ++k) r &= where(rep, cross[k][0], cross[k][1], choice[k]);
          if (!r.is_empty()) c.insert(r);
        }
  return c;
}

RelationClass compute_ord_horn() {
  auto rep = representatives();
  std::vector<std::array<int, 2>> pairs;  // unordered pairs of distinct endpoints
  for (int p = 0; p < endpoint_count; ++p)
    for (int q = p + 1; q < endpoint_count; ++q) pairs.push_back({p, q});

  // Every ORD-Horn clause: a set of `p ≠ q` literals and at most one positive literal.
  std::vector<Relation> positives = {Relation::empty()};
  for (auto [p, q] : pairs) {
    positives.push_back(where(rep, p, q, eq));
    positives.push_back(where(rep, p, q, lt | eq));
    positives.push_back(where(rep, q, p, lt | eq));
  }
  // Many clauses denote the same relation, and a universal one constrains nothing: keep each
  // distinct proper one once (the closure below costs clauses × members).
  std::vector<Relation> clauses;
  RelationClass listed;
  listed.insert(Relation::universal());
  for (unsigned negs = 0; negs < (1U << pairs.size()); ++negs) {
    Relation neg;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if (negs & (1U << k)) neg |= where(rep, pairs[k][0], pairs[k][1], lt | gt);
    }
    for (Relation pos : positives) {
      if (negs == 0 && pos.is_empty()) continue;  // the empty clause is no constraint on relations
      if (!listed.contains(neg | pos)) listed.insert(neg | pos), clauses.push_back(neg | pos);
    }
  }
  // The class is every conjunction of clauses: close the universal relation under intersection.
  std::vector<Relation> members = {Relation::universal()};
  RelationClass c;
  c.insert(Relation::universal());
  c.insert(Relation::empty());  // the empty clause
  for (Relation clause : clauses) {
    std::size_t n = members.size();
    for (std::size_t i = 0; i < n; ++i) {
      Relation r = members[i] & clause;
      if (!r.is_empty() && !c.contains(r)) {
        c.insert(r);
        members.push_back(r);
      }
    }
  }
  return c;
}

}  // namespace

const RelationClass& pointisable_class() {
  static const RelationClass c = compute_pointisable();
  return c;
}

const RelationClass& ord_horn_class() {
  static const RelationClass c = compute_ord_horn();
  return c;
}

OrdHornSplitter::OrdHornSplitter() {
  const RelationClass& h = ord_horn_class();
  constexpr unsigned relation_count = 1U << base_count;
  using Bits = Relation::Bits;
  std::vector<std::uint8_t> size(relation_count, 0);  // popcount, which may be a library call
  for (unsigned bits = 1; bits < relation_count; ++bits) {
    size[bits] = static_cast<std::uint8_t>(size[bits & (bits - 1)] + 1);
  }

  // The greedy cover below only ever picks a maximal ORD-Horn subset of r: a strict superset
  // within r gains at least as much and is larger. Those are computed for every r in ascending
  // order from the r∖{b}: every maximal one of r is a maximal one of some r∖{b}, so they are
  // the maximal sets among the union of theirs. That takes a few million steps fewer than
  // testing every ORD-Horn relation against every relation.
  std::vector<Bits> maximal;                  // maximal ORD-Horn subsets of r, for every r in turn
  std::vector<std::uint32_t> from(relation_count + 1, 0);
  std::vector<std::uint16_t> seen(relation_count, 0);  // seen[m] == r: m already gathered for r
  std::vector<Bits> gathered;
  std::vector<Relation> chosen;
  maximal.reserve(std::size_t{4} * relation_count);
  parts_.reserve(std::size_t{3} * relation_count);  // 20752 parts in all
  offset_.reserve(relation_count + 1);
  offset_.push_back(0);
  for (unsigned bits = 0; bits < relation_count; ++bits) {
    const auto r = static_cast<Bits>(bits);
    chosen.clear();
    if (r == 0) {
      // no parts: nothing can satisfy it
    } else if (h.contains(Relation(r))) {
      maximal.push_back(r);
      chosen.emplace_back(r);
    } else {
      gathered.clear();
      for (Bits rest = r; rest; rest &= static_cast<Bits>(rest - 1)) {
        const auto sub = static_cast<Bits>(r & ~(rest & (~rest + 1U)));
        for (std::uint32_t c = from[sub]; c < from[sub + 1U]; ++c) {
          if (seen[maximal[c]] != r) seen[maximal[c]] = r, gathered.push_back(maximal[c]);
        }
      }
      for (Bits m : gathered) {
        bool dominated = false;
        for (Bits o : gathered) {
          if (o != m && (m & ~o) == 0) {
            dominated = true;
            break;
          }
        }
        if (!dominated) maximal.push_back(m);
      }
      // Greedy set cover: the part covering most of what is left; on ties the larger, then the
      // one with the lowest bits.
      const std::uint32_t first = from[bits], last = static_cast<std::uint32_t>(maximal.size());
      Bits left = r;
      while (left != 0) {
        Bits best = 0;
        int best_gain = -1;
        for (std::uint32_t c = first; c < last; ++c) {
          const Bits m = maximal[c];
          const int gain = size[m & left];
          const bool larger = size[m] > size[best] || (size[m] == size[best] && m < best);
          if (gain > best_gain || (gain == best_gain && larger)) best = m, best_gain = gain;
        }
        chosen.emplace_back(best);
        left &= static_cast<Bits>(~best);
      }
      // Largest first, in pick order among equals (an insertion sort: there are five at most).
      for (std::size_t k = 1; k < chosen.size(); ++k) {
        for (std::size_t l = k; l > 0 && size[chosen[l - 1].bits()] < size[chosen[l].bits()]; --l) {
          std::swap(chosen[l - 1], chosen[l]);
        }
      }
    }
    from[bits + 1] = static_cast<std::uint32_t>(maximal.size());
    parts_.insert(parts_.end(), chosen.begin(), chosen.end());
    offset_.push_back(static_cast<std::uint32_t>(parts_.size()));
  }
}

const OrdHornSplitter& ord_horn_splitter() {
  static const OrdHornSplitter s;
  return s;
}

}  // namespace aip::temporal
