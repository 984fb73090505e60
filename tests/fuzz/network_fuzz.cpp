// libFuzzer target for the temporal network readers (GQR's format and the named notation). Any
// bytes must be read without crashing, hanging or leaking; every diagnostic must point inside
// the file; a file read without errors must write back, in both formats, to text that reads
// again to the same networks; and the consistency search must give every network it decides
// the same verdict over every pair as over the chordal completion. See docs/fuzzing.md.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <unordered_map>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/temporal/io/network_file.hpp"
#include "aip/temporal/search.hpp"

namespace {

using namespace aip;

[[noreturn]] void fail(const std::string& what, const std::string& detail) {
  std::fprintf(stderr, "aip_network_fuzz: %s\n%s\n", what.c_str(), detail.c_str());
  std::abort();
}

// Small networks keep one input fast (a dense network of n nodes is 2·n² bytes).
constexpr temporal::ReadLimits limits{64, true};

temporal::NetworkFile read(const std::string& text, diag::DiagnosticEngine& diags) {
  diag::SourceManager sources;
  const diag::FileId id = sources.add("fuzz.net", text);
  temporal::NetworkFile f = temporal::read_networks(sources, id, diags, limits);
  const auto size = static_cast<std::uint32_t>(text.size());
  for (const diag::Diagnostic& d : diags.diagnostics()) {
    if (!d.range.valid()) continue;
    if (d.range.file != id || d.range.begin > d.range.end || d.range.end > size + 1)
      fail("a diagnostic points outside its file", d.message);
  }
  return f;
}

// The named notation introduces nodes in the order the written constraints name them, so its
// networks are compared node by node through their names; GQR's keep their indices (and lose
// the names, which the format has no place for).
void same(const temporal::ParsedNetwork& a, const temporal::ParsedNetwork& b, bool by_name, const std::string& text) {
  const temporal::Network& x = a.network;
  const temporal::Network& y = b.network;
  if (x.size() != y.size()) fail("writing changes the number of nodes", text);
  std::unordered_map<std::string, temporal::NodeId> in_y;
  for (temporal::NodeId j = 0; j < y.size(); ++j) in_y.emplace(y.node(j).name, j);
  std::vector<temporal::NodeId> to(x.size());
  for (temporal::NodeId i = 0; i < x.size(); ++i) {
    if (!by_name) {
      to[i] = i;
      continue;
    }
    auto it = in_y.find(x.node(i).name);
    if (it == in_y.end()) fail("writing loses the node " + x.node(i).name, text);
    to[i] = it->second;
  }
  for (temporal::NodeId i = 0; i < x.size(); ++i) {
    for (temporal::NodeId j = 0; j < x.size(); ++j) {
      if (x.get(i, j) != y.get(to[i], to[j])) fail("writing changes a relation", text);
    }
  }
}

void round_trip(const temporal::NetworkFile& f, temporal::NetworkFormat format) {
  std::ostringstream out;
  for (const temporal::ParsedNetwork& p : f.networks) temporal::write_network(out, format, p.network, p.name);
  const std::string text = out.str();
  diag::DiagnosticEngine diags;
  temporal::NetworkFile again = read(text, diags);
  if (diags.has_errors()) fail("the written form does not read back", text);
  if (again.networks.size() != f.networks.size()) fail("writing changes the number of networks", text);
  for (std::size_t n = 0; n < f.networks.size(); ++n) same(f.networks[n], again.networks[n], format == temporal::NetworkFormat::named, text);
}

// Full and partial propagation decide alike (docs/temporal.md, "Sparse networks"); a few thousand
// search nodes each keep one input fast, and a network either leaves undecided is skipped.
void same_verdicts(const temporal::NetworkFile& f, const std::string& text) {
  for (const temporal::ParsedNetwork& p : f.networks) {
    temporal::SearchLimits budget(4000);
    budget.strategy.propagation = temporal::Propagation::full;
    const temporal::Verdict full = temporal::decide_consistency(p.network, budget).verdict;
    budget.strategy.propagation = temporal::Propagation::partial;
    const temporal::Verdict partial = temporal::decide_consistency(p.network, budget).verdict;
    if (full != temporal::Verdict::unknown && partial != temporal::Verdict::unknown && full != partial)
      fail("full and partial propagation disagree", text);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  diag::DiagnosticEngine diags;
  const temporal::NetworkFile f = read(text, diags);
  if (diags.has_errors() || f.networks.empty()) return 0;
  round_trip(f, temporal::NetworkFormat::gqr);
  round_trip(f, temporal::NetworkFormat::named);
  same_verdicts(f, text);
  return 0;
}
