// Random Allen networks after the A(n, d, l) model of Nebel (1997) and Renz & Nebel (2001),
// reproducible from a seed on every platform.
#pragma once

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "aip/temporal/composition.hpp"
#include "aip/temporal/network.hpp"

namespace aip::bench {

/// SplitMix64 (Steele, Lea & Flood 2014). Fully specified, unlike std::*_distribution, so a
/// seed names the same network with every compiler and standard library.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}

  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  /// Uniform in [0, 1), 53 bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  bool chance(double p) { return uniform() < p; }
  /// Uniform in [0, n) by the multiply-shift map (bias below 2^-32, irrelevant here).
  std::uint32_t below(std::uint32_t n) {
    return static_cast<std::uint32_t>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
  }

 private:
  std::uint64_t state_;
};

/// How a constrained pair's label is drawn; both have mean size l.
enum class LabelModel : std::uint8_t {
  /// Nebel (1997), as GQR's generator `gencsp.pl` implements it: one base relation chosen
  /// uniformly, then each of the 12 others with probability (l - 1) / 12. Never empty.
  nebel,
  /// Each of the 13 base relations independently with probability l / 13, redrawn while empty
  /// (mean l / (1 - (1 - l/13)^13): 6.5008 for l = 6.5).
  independent,
};

/// A(n, d, l): n nodes; each of the n(n-1)/2 pairs i < j is constrained with probability
/// d / (n - 1), so a node has d constraints on average; a constrained pair gets a random label
/// of mean size l. (GQR's generator instead constrains exactly n·d/2 pairs chosen uniformly; the
/// two differ only in the spread of the constraint count.)
struct RandomModel {
  std::size_t n = 100;
  double degree = 9.5;
  double label_size = 6.5;
  LabelModel labels = LabelModel::nebel;
};

/// A random label of mean size `l`; when `must_contain` is given it is the forced base relation.
inline temporal::Relation random_label(Rng& rng, double l, LabelModel model,
                                       const temporal::Base* must_contain = nullptr) {
  using temporal::Base;
  using temporal::Relation;
  const int bases = temporal::base_count;
  if (model == LabelModel::independent && must_contain == nullptr) {
    while (true) {
      Relation r;
      for (int b = 0; b < bases; ++b) {
        if (rng.chance(l / bases)) r |= static_cast<Base>(b);
      }
      if (!r.is_empty()) return r;
    }
  }
  Base first = must_contain ? *must_contain : static_cast<Base>(rng.below(bases));
  Relation r = first;
  const double others = model == LabelModel::nebel ? (l - 1) / (bases - 1) : l / bases;
  for (int b = 0; b < bases; ++b) {
    if (static_cast<Base>(b) != first && rng.chance(others)) r |= static_cast<Base>(b);
  }
  return r;
}

/// An instance of A(n, d, l) drawn from `seed`.
inline temporal::Network random_network(const RandomModel& m, std::uint64_t seed) {
  Rng rng(seed);
  temporal::Network net(m.n);
  const double p = m.n > 1 ? m.degree / static_cast<double>(m.n - 1) : 0.0;
  for (temporal::NodeId i = 0; i < m.n; ++i) {
    for (temporal::NodeId j = i + 1; j < m.n; ++j) {
      if (rng.chance(p)) net.set(i, j, random_label(rng, m.label_size, m.labels));
    }
  }
  return net;
}

/// Intervals as (begin, end) with begin < end.
using Intervals = std::vector<std::pair<int, int>>;

/// As random_network, but every label contains the relation of one hidden scenario (random
/// intervals with endpoints among n points, so that equal endpoints occur): the network is
/// consistent. The scenario's intervals are stored in `hidden` if given.
inline temporal::Network random_consistent_network(const RandomModel& m, std::uint64_t seed,
                                                   Intervals* hidden = nullptr) {
  Rng rng(seed);
  const auto points = static_cast<std::uint32_t>(m.n);
  Intervals intervals(m.n);
  for (auto& [lo, hi] : intervals) {
    auto a = static_cast<int>(rng.below(points)), b = static_cast<int>(rng.below(points));
    while (a == b) b = static_cast<int>(rng.below(points));
    lo = std::min(a, b), hi = std::max(a, b);
  }
  temporal::Network net(m.n);
  const double p = m.n > 1 ? m.degree / static_cast<double>(m.n - 1) : 0.0;
  for (temporal::NodeId i = 0; i < m.n; ++i) {
    for (temporal::NodeId j = i + 1; j < m.n; ++j) {
      if (!rng.chance(p)) continue;
      const auto [x1, x2] = intervals[i];
      const auto [y1, y2] = intervals[j];
      const temporal::Base truth = temporal::relate(x1, x2, y1, y2);
      net.set(i, j, random_label(rng, m.label_size, LabelModel::nebel, &truth));
    }
  }
  if (hidden) *hidden = std::move(intervals);
  return net;
}

}  // namespace aip::bench
