// Benchmarks of the temporal core on random A(n, d, l) networks: composition, path consistency,
// the consistency search, assertion and retraction, the lazily built tables; and a mode that
// locates the phase transition of consistency (run with --phase-transition).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "aip/temporal/assertions.hpp"
#include "aip/temporal/composition.hpp"
#include "aip/temporal/path_consistency.hpp"
#include "aip/temporal/search.hpp"
#include "aip/temporal/subclass.hpp"
#include "random_network.hpp"

namespace {

using namespace aip::temporal;
using aip::bench::RandomModel;
using aip::bench::Rng;
using Clock = std::chrono::steady_clock;

/// Options of this program (its own flags, read before Google Benchmark's).
struct Options {
  std::size_t batch = 20;                // networks per search benchmark: seeds 1 … batch
  std::uint64_t max_nodes = 10'000'000;  // search-node limit per network
  std::int64_t timeout_ms = 10'000;      // time limit per network
  bool phase_transition = false;         // run the phase-transition table instead
  std::size_t pt_n = 100;
  std::size_t pt_seeds = 100;
  double pt_from = 7.0, pt_to = 14.0, pt_step = 0.5;
  aip::temporal::SearchStrategy strategy;  // --restarts, --restart-cutoff, --seed, --no-nogoods, --propagation
};

Options options;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

SearchLimits search_limits() {
  SearchLimits limits;
  limits.max_nodes = options.max_nodes;
  limits.timeout = std::chrono::milliseconds(options.timeout_ms);
  limits.strategy = options.strategy;
  return limits;
}

std::vector<Network> batch_of(const RandomModel& model, std::size_t count) {
  std::vector<Network> nets;
  nets.reserve(count);
  for (std::size_t seed = 1; seed <= count; ++seed) nets.push_back(aip::bench::random_network(model, seed));
  return nets;
}

// The q-quantile (0 ≤ q ≤ 1) of v, interpolating between neighbours; 0 for no values.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  double at = q * static_cast<double>(v.size() - 1);
  auto lo = static_cast<std::size_t>(at);
  std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (v[hi] - v[lo]) * (at - static_cast<double>(lo));
}

// --- composition -----------------------------------------------------------------------------

// r ∘ s over random pairs: uniform over the 8191 non-empty sets, or A-model labels of size 6.5.
void compose_sets(benchmark::State& state, bool model_labels) {
  Rng rng(7);
  constexpr std::size_t pairs = 4096;
  std::vector<Relation> r(pairs), s(pairs);
  for (std::size_t i = 0; i < pairs; ++i) {
    if (model_labels) {
      r[i] = aip::bench::random_label(rng, 6.5, aip::bench::LabelModel::nebel);
      s[i] = aip::bench::random_label(rng, 6.5, aip::bench::LabelModel::nebel);
    } else {
      r[i] = Relation(static_cast<Relation::Bits>(1 + rng.below(Relation::all_bits)));
      s[i] = Relation(static_cast<Relation::Bits>(1 + rng.below(Relation::all_bits)));
    }
  }
  const CompositionTable& table = composition_table();
  for (auto _ : state) {
    Relation::Bits acc = 0;
    for (std::size_t i = 0; i < pairs; ++i) acc ^= table.compose(r[i], s[i]).bits();
    benchmark::DoNotOptimize(acc);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * pairs));
}

// --- the lazily built tables -------------------------------------------------------------------

void build_composition_table(benchmark::State& state) {
  for (auto _ : state) {
    CompositionTable t;
    benchmark::DoNotOptimize(&t);
  }
}

void build_ord_horn_splitter(benchmark::State& state) {
  (void)ord_horn_class();  // the class is cached; this measures the split itself
  for (auto _ : state) {
    OrdHornSplitter s;
    benchmark::DoNotOptimize(&s);
  }
}

// First use of each process-wide table, measured once before anything else touches them.
void record_first_use() {
  auto time = [](const char* what, auto&& first_use) {
    Clock::time_point start = Clock::now();
    first_use();
    char text[32];
    std::snprintf(text, sizeof text, "%.3f ms", seconds_since(start) * 1e3);
    benchmark::AddCustomContext(std::string("first use of ") + what, text);
  };
  time("composition_table()", [] { benchmark::DoNotOptimize(&composition_table()); });
  time("pointisable_class()", [] { benchmark::DoNotOptimize(&pointisable_class()); });
  time("ord_horn_class()", [] { benchmark::DoNotOptimize(&ord_horn_class()); });
  time("ord_horn_splitter()", [] { benchmark::DoNotOptimize(&ord_horn_splitter()); });
}

// --- path consistency --------------------------------------------------------------------------

// enforce() on A(n, 9.5, 6.5), cycling through a batch; only the propagation is timed.
void path_consistency(benchmark::State& state, RandomModel model) {
  std::vector<Network> nets = batch_of(model, options.batch);
  std::size_t next = 0, consistent = 0;
  std::uint64_t revisions = 0, pops = 0;
  for (auto _ : state) {
    Network net = nets[next++ % nets.size()];
    PathConsistency pc;
    Clock::time_point start = Clock::now();
    PcOutcome out = pc.enforce(net);
    state.SetIterationTime(seconds_since(start));
    consistent += out.consistent ? 1 : 0;
    revisions += pc.stats().revisions;
    pops += pc.stats().edges_processed;
  }
  auto per_run = benchmark::Counter::kAvgIterations;
  state.counters["pc_consistent"] = benchmark::Counter(static_cast<double>(consistent), per_run);
  state.counters["revisions"] = benchmark::Counter(static_cast<double>(revisions), per_run);
  state.counters["pops"] = benchmark::Counter(static_cast<double>(pops), per_run);
}

// --- the consistency search --------------------------------------------------------------------

// decide_consistency() once on each network of a batch (one network per iteration).
void search(benchmark::State& state, RandomModel model) {
  std::vector<Network> nets = batch_of(model, options.batch);
  SearchLimits limits = search_limits();
  std::size_t next = 0, consistent = 0, unknown = 0;
  std::uint64_t nodes = 0, restarts = 0;
  std::vector<double> times;
  for (auto _ : state) {
    const Network& net = nets[next++ % nets.size()];
    Clock::time_point start = Clock::now();
    SearchResult r = decide_consistency(net, limits);
    double t = seconds_since(start);
    state.SetIterationTime(t);
    times.push_back(t);
    consistent += r.verdict == Verdict::consistent ? 1 : 0;
    unknown += r.verdict == Verdict::unknown ? 1 : 0;
    nodes += r.stats.nodes;
    restarts += r.stats.restarts;
  }
  auto per_run = benchmark::Counter::kAvgIterations;
  state.counters["consistent"] = benchmark::Counter(static_cast<double>(consistent), per_run);
  state.counters["unknown"] = static_cast<double>(unknown);
  state.counters["nodes"] = benchmark::Counter(static_cast<double>(nodes), per_run);
  state.counters["restarts"] = benchmark::Counter(static_cast<double>(restarts), per_run);
  state.counters["median_ms"] = quantile(times, 0.5) * 1e3;
  state.counters["p90_ms"] = quantile(times, 0.9) * 1e3;
  state.counters["max_ms"] = quantile(times, 1.0) * 1e3;
}

// --- assertion and retraction ------------------------------------------------------------------

// On an AssertionNetwork holding a consistent A(100, 9.5, 6.5) network: add one more assertion
// between an unconstrained pair (consistent with the hidden scenario, so always accepted), then
// retract it, which recomputes the closure from the remaining assertions.
void add_then_retract(benchmark::State& state) {
  RandomModel model{100, 9.5, 6.5};
  aip::bench::Intervals hidden;
  Network source = aip::bench::random_consistent_network(model, 1, &hidden);
  AssertionNetwork an(search_limits());
  for (NodeId i = 0; i < model.n; ++i) (void)an.node(std::to_string(i));
  std::vector<Edge> free;
  for (NodeId i = 0; i < model.n; ++i) {
    for (NodeId j = i + 1; j < model.n; ++j) {
      if (source.get(i, j).is_universal()) free.emplace_back(i, j);
      else (void)an.add(i, j, source.get(i, j));
    }
  }
  Rng rng(11);
  std::size_t next = 0, refused = 0, undecided = 0;
  double add_time = 0, retract_time = 0;
  for (auto _ : state) {
    auto [a, b] = free[(next++ * 7919) % free.size()];
    Base truth = relate(hidden[a].first, hidden[a].second, hidden[b].first, hidden[b].second);
    Relation r = aip::bench::random_label(rng, 6.5, aip::bench::LabelModel::nebel, &truth);
    Clock::time_point start = Clock::now();
    AssertionNetwork::AddResult added = an.add(a, b, r);
    Clock::time_point mid = Clock::now();
    std::size_t removed = an.retract(a, b);
    Clock::time_point end = Clock::now();
    benchmark::DoNotOptimize(removed);
    refused += added.accepted ? 0 : 1;
    undecided += added.undecided ? 1 : 0;
    add_time += std::chrono::duration<double>(mid - start).count();
    retract_time += std::chrono::duration<double>(end - mid).count();
    state.SetIterationTime(std::chrono::duration<double>(end - start).count());
  }
  auto runs = static_cast<double>(std::max<benchmark::IterationCount>(1, state.iterations()));
  state.counters["add_ms"] = add_time / runs * 1e3;
  state.counters["retract_ms"] = retract_time / runs * 1e3;
  state.counters["refused"] = static_cast<double>(refused);
  state.counters["undecided"] = static_cast<double>(undecided);
}

// --- the phase transition ----------------------------------------------------------------------

// For d in [from, to]: the share of consistent A(n, d, 6.5) networks over a batch of seeds, and
// where that share crosses one half (by linear interpolation between the two d around it).
int phase_transition() {
  SearchLimits limits = search_limits();
  std::printf("phase transition of A(%zu, d, 6.5): %zu networks per d (seeds 1..%zu), limits %llu nodes, %lld ms\n",
              options.pt_n, options.pt_seeds, options.pt_seeds, static_cast<unsigned long long>(options.max_nodes),
              static_cast<long long>(options.timeout_ms));
  std::printf("%6s %11s %11s %8s %11s %11s %11s %13s\n", "d", "consistent", "pc-refuted", "unknown", "median ms",
              "p90 ms", "max ms", "median nodes");
  double last_d = 0, last_share = 1;
  bool crossed = false;
  for (double d = options.pt_from; d <= options.pt_to + 1e-9; d += options.pt_step) {
    RandomModel model{options.pt_n, d, 6.5};
    std::size_t consistent = 0, by_pc = 0, unknown = 0;
    std::vector<double> times, nodes;
    for (std::size_t seed = 1; seed <= options.pt_seeds; ++seed) {
      Network net = aip::bench::random_network(model, seed);
      Clock::time_point start = Clock::now();
      SearchResult r = decide_consistency(net, limits);
      times.push_back(seconds_since(start));
      nodes.push_back(static_cast<double>(r.stats.nodes));
      consistent += r.verdict == Verdict::consistent ? 1 : 0;
      unknown += r.verdict == Verdict::unknown ? 1 : 0;
      by_pc += r.verdict == Verdict::inconsistent && r.stats.nodes == 0 ? 1 : 0;
    }
    auto share = [&](std::size_t k) { return static_cast<double>(k) / static_cast<double>(options.pt_seeds); };
    std::printf("%6.2f %11.2f %11.2f %8zu %11.3f %11.3f %11.3f %13.0f\n", d, share(consistent), share(by_pc), unknown,
                quantile(times, 0.5) * 1e3, quantile(times, 0.9) * 1e3, quantile(times, 1.0) * 1e3,
                quantile(nodes, 0.5));
    std::fflush(stdout);
    if (!crossed && share(consistent) < 0.5 && d > options.pt_from) {
      double at = last_d + (last_share - 0.5) / (last_share - share(consistent)) * (d - last_d);
      std::printf("       (half of the networks are consistent at d = %.2f)\n", at);
      crossed = true;
    }
    last_d = d, last_share = share(consistent);
  }
  return 0;
}

// --- registration and flags ----------------------------------------------------------------------

void register_benchmarks() {
  using benchmark::kMicrosecond;
  using benchmark::kMillisecond;
  benchmark::RegisterBenchmark("compose/uniform_sets", compose_sets, false);
  benchmark::RegisterBenchmark("compose/label_size_6.5", compose_sets, true);
  benchmark::RegisterBenchmark("tables/build_composition_table", build_composition_table)->Unit(kMicrosecond);
  benchmark::RegisterBenchmark("tables/build_ord_horn_splitter", build_ord_horn_splitter)->Unit(kMillisecond);
  for (std::size_t n : {50, 100, 200, 500}) {
    benchmark::RegisterBenchmark(("enforce/A(" + std::to_string(n) + ",9.5,6.5)").c_str(), path_consistency,
                                 RandomModel{n, 9.5, 6.5})
        ->UseManualTime()
        ->Unit(kMillisecond);
  }
  auto search_one = [](std::size_t n, double d, const char* name) {
    benchmark::RegisterBenchmark(name, search, RandomModel{n, d, 6.5})
        ->UseManualTime()
        ->Iterations(static_cast<benchmark::IterationCount>(options.batch))
        ->Unit(kMillisecond);
  };
  search_one(50, 9.5, "decide/A(50,9.5,6.5)");
  search_one(100, 9.5, "decide/A(100,9.5,6.5)");
  search_one(200, 9.5, "decide/A(200,9.5,6.5)");
  search_one(500, 9.5, "decide/A(500,9.5,6.5)");
  search_one(100, 11, "decide/A(100,11,6.5)");
  // Large and sparse: the completion of the constraint graph holds 3 % and 10 % of the pairs
  // (--propagation=full against the default, docs/performance.md "Sparse networks").
  search_one(1000, 3, "decide/A(1000,3,6.5)");
  search_one(1000, 5, "decide/A(1000,5,6.5)");
  search_one(2000, 4, "decide/A(2000,4,6.5)");
  benchmark::RegisterBenchmark("assertions/add_then_retract/100", add_then_retract)
      ->UseManualTime()
      ->Unit(kMillisecond);
}

// Reads and removes this program's own flags (`--name=value`); the rest go to Google Benchmark.
bool read_own_flags(int& argc, char** argv) {
  auto count = [](std::size_t& into) { return [&into](const char* v) { into = std::strtoull(v, nullptr, 10); }; };
  auto real = [](double& into) { return [&into](const char* v) { into = std::strtod(v, nullptr); }; };
  struct Flag {
    std::string_view name;
    std::function<void(const char*)> set;
  };
  const std::vector<Flag> flags = {
      {"--batch", count(options.batch)},
      {"--search-max-nodes", [](const char* v) { options.max_nodes = std::strtoull(v, nullptr, 10); }},
      {"--search-timeout-ms", [](const char* v) { options.timeout_ms = std::strtoll(v, nullptr, 10); }},
      {"--pt-n", count(options.pt_n)},
      {"--pt-seeds", count(options.pt_seeds)},
      {"--pt-from", real(options.pt_from)},
      {"--pt-to", real(options.pt_to)},
      {"--pt-step", real(options.pt_step)},
      {"--restarts",
       [](const char* v) {
         const std::string_view r = v;
         options.strategy.restarts = r == "none" ? aip::temporal::Restarts::none
                                     : r == "luby" ? aip::temporal::Restarts::luby
                                                   : aip::temporal::Restarts::geometric;
       }},
      {"--restart-cutoff", [](const char* v) { options.strategy.cutoff = std::strtoull(v, nullptr, 10); }},
      {"--seed", [](const char* v) { options.strategy.seed = std::strtoull(v, nullptr, 10); }},
      {"--propagation",
       [](const char* v) {
         const std::string_view p = v;
         options.strategy.propagation = p == "full"      ? aip::temporal::Propagation::full
                                        : p == "partial" ? aip::temporal::Propagation::partial
                                                         : aip::temporal::Propagation::automatic;
       }},
  };
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    std::string_view arg = argv[i];
    bool own = arg == "--phase-transition" || arg == "--no-nogoods";
    if (arg == "--phase-transition") options.phase_transition = true;
    if (arg == "--no-nogoods") options.strategy.nogoods = false;
    for (const Flag& f : flags) {
      if (!own && arg.size() > f.name.size() + 1 && arg.starts_with(f.name) && arg[f.name.size()] == '=') {
        f.set(argv[i] + f.name.size() + 1);
        own = true;
      }
    }
    if (!own) argv[kept++] = argv[i];
  }
  argc = kept;
  argv[argc] = nullptr;
  return options.batch > 0 && options.pt_seeds > 0 && options.pt_step > 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (!read_own_flags(argc, argv)) {
    std::fprintf(stderr, "temporal_bench: --batch, --pt-seeds and --pt-step must be positive\n");
    return 2;
  }
  record_first_use();
  if (options.phase_transition) return phase_transition();
  register_benchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  char limits[64];
  std::snprintf(limits, sizeof limits, "%llu nodes, %lld ms per network",
                static_cast<unsigned long long>(options.max_nodes), static_cast<long long>(options.timeout_ms));
  benchmark::AddCustomContext("search limits", limits);
  benchmark::AddCustomContext("search batch", std::to_string(options.batch) + " networks (seeds 1..batch)");
  benchmark::AddCustomContext("search strategy",
                              std::string(to_string(options.strategy.restarts)) + " restarts, cutoff " +
                                  std::to_string(options.strategy.cutoff) + ", seed " + std::to_string(options.strategy.seed) +
                                  (options.strategy.nogoods ? ", nogoods" : ", no nogoods") + ", " +
                                  std::string(to_string(options.strategy.propagation)) + " propagation");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
