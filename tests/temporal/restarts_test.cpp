// Restarts and nogoods in the consistency search: every strategy gives the verdict of brute force
// on small networks and of the search without restarts on larger ones, a seed gives the same
// search twice, and the Luby sequence is Luby's.
#include <gtest/gtest.h>

#include <random>
#include <string>

#include "aip/temporal/search.hpp"
#include "temporal/brute_force.hpp"

namespace aip::temporal {
namespace {

SearchLimits with(Restarts restarts, std::uint64_t cutoff, bool nogoods, std::uint64_t seed = 1) {
  SearchLimits l;
  l.strategy.restarts = restarts;
  l.strategy.cutoff = cutoff;
  l.strategy.nogoods = nogoods;
  l.strategy.seed = seed;
  return l;
}

// Tiny cutoffs restart after every backtrack or two, so that nogoods are recorded and used on
// networks small enough for brute force.
TEST(Restarts, EveryStrategyAgreesWithBruteForce) {
  std::mt19937 rng(4242);
  int restarted = 0, learnt = 0, consistent = 0;
  std::vector<Network> sample = brute::hard_networks();
  // Complete networks of tight labels near the phase transition backtrack most.
  for (int k = 0; k < 300; ++k) sample.push_back(brute::random_network(rng, 8 + k % 2, 1.0, 0.42 + 0.04 * (k % 3)));
  for (std::size_t k = 0; k < sample.size(); ++k) {
    const Network& net = sample[k];
    const bool truth = brute::consistent(net);
    consistent += truth ? 1 : 0;
    for (Restarts r : {Restarts::none, Restarts::geometric, Restarts::luby}) {
      for (bool nogoods : {false, true}) {
        SCOPED_TRACE(std::string(to_string(r)) + (nogoods ? " with nogoods, case " : " without nogoods, case ") +
                     std::to_string(k));
        const SearchResult d = decide_consistency(net, with(r, 1, nogoods));
        ASSERT_NE(d.verdict, Verdict::unknown);
        ASSERT_EQ(d.verdict == Verdict::consistent, truth);
        const SearchResult s = find_scenario(net, with(r, 1, nogoods));
        ASSERT_EQ(s.verdict == Verdict::consistent, truth);
        if (truth) ASSERT_TRUE(s.network.is_scenario() && brute::refines(s.network, net));
        restarted += d.stats.restarts > 0 ? 1 : 0;
        learnt += d.stats.nogoods > 0 ? 1 : 0;
      }
    }
  }
  // The sample exercised what it is about.
  EXPECT_GE(restarted, 40);
  EXPECT_GE(learnt, 10);
  EXPECT_GT(consistent, 30);
  EXPECT_LT(consistent, static_cast<int>(sample.size()) - 30);
}

// Near the phase transition, on networks too large for brute force: the verdict of the search
// without restarts, whatever the schedule; and a seed gives the same search again.
TEST(Restarts, AgreeWithTheSearchWithoutRestartsOnHardNetworks) {
  int restarted = 0;
  std::mt19937 rng(99);
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    // About A(30, 9.5, 6.5): each pair constrained with probability 9.5 / 29, each base
    // relation in a label with probability 1/2.
    const Network net = brute::random_network(rng, 30, 9.5 / 29, 0.5);
    const SearchResult plain = decide_consistency(net, with(Restarts::none, 10, false));
    ASSERT_NE(plain.verdict, Verdict::unknown);
    for (Restarts r : {Restarts::geometric, Restarts::luby}) {
      for (std::uint64_t cutoff : {1U, 3U, 10U}) {
        SCOPED_TRACE(std::string(to_string(r)) + " cutoff " + std::to_string(cutoff) + " network " + std::to_string(seed));
        const SearchResult d = decide_consistency(net, with(r, cutoff, true, seed));
        ASSERT_EQ(d.verdict, plain.verdict);
        restarted += d.stats.restarts > 0 ? 1 : 0;
        const SearchResult again = decide_consistency(net, with(r, cutoff, true, seed));
        ASSERT_EQ(again.stats.nodes, d.stats.nodes);
        ASSERT_EQ(again.stats.restarts, d.stats.restarts);
      }
    }
  }
  EXPECT_GT(restarted, 5);
}

// A network decided before the first cutoff is searched exactly as without restarts.
TEST(Restarts, AnEasyNetworkIsSearchedAsWithoutThem) {
  Network net(4);
  for (NodeId i = 0; i < 4; ++i)
    for (NodeId j = i + 1; j < 4; ++j) net.set(i, j, Relation(Base::before) | Base::after);
  const SearchResult plain = find_scenario(net, with(Restarts::none, 10, false));
  const SearchResult restarting = find_scenario(net, SearchLimits{});
  ASSERT_EQ(plain.verdict, Verdict::consistent);
  EXPECT_EQ(restarting.stats.restarts, 0U);
  EXPECT_EQ(restarting.stats.nodes, plain.stats.nodes);
  EXPECT_TRUE(brute::same_labels(restarting.network, plain.network));
}

TEST(Restarts, TheLubySequence) {
  const std::uint64_t expected[] = {1, 1, 2, 1, 1, 2, 4, 1, 1, 2, 1, 1, 2, 4, 8, 1};
  for (std::uint64_t i = 1; i <= 16; ++i) EXPECT_EQ(detail::luby(i), expected[i - 1]) << i;
}

TEST(Restarts, NamesOfTheSchedules) {
  EXPECT_EQ(to_string(Restarts::none), "none");
  EXPECT_EQ(to_string(Restarts::geometric), "geometric");
  EXPECT_EQ(to_string(Restarts::luby), "luby");
}

}  // namespace
}  // namespace aip::temporal
