// Network files: write-then-read round trips in both formats, format recognition, and the
// readers' diagnostics (id, line and column) on malformed input.
#include <gtest/gtest.h>

#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/diag/source.hpp"
#include "aip/temporal/io/network_file.hpp"
#include "temporal/brute_force.hpp"

namespace aip::temporal {
namespace {

using diag::DiagId;

struct Read {
  diag::SourceManager sources;
  diag::DiagnosticEngine diags;
  NetworkFile file;

  diag::LineCol at(std::size_t k) const { return sources.position(diags.diagnostics().at(k).range); }
  std::string listing() const {
    std::string out;
    for (const diag::Diagnostic& d : diags.diagnostics()) {
      diag::LineCol lc = sources.position(d.range);
      out += std::to_string(lc.line) + ":" + std::to_string(lc.column) + ": " + d.message + "\n";
    }
    return out;
  }
};

std::unique_ptr<Read> read(std::string text, ReadLimits limits = {}) {
  auto r = std::make_unique<Read>();
  diag::FileId id = r->sources.add("test.net", std::move(text));
  r->file = read_networks(r->sources, id, r->diags, limits);
  return r;
}

/// Expects exactly one diagnostic, with this id, at this line and column.
void expect_one(const Read& r, DiagId id, std::uint32_t line, std::uint32_t column) {
  ASSERT_EQ(r.diags.diagnostics().size(), 1U) << r.listing();
  const diag::Diagnostic& d = r.diags.diagnostics()[0];
  EXPECT_EQ(d.id, id) << r.listing();
  diag::LineCol lc = r.at(0);
  EXPECT_EQ(lc.line, line) << r.listing();
  EXPECT_EQ(lc.column, column) << r.listing();
}

// --- round trips -----------------------------------------------------------------------------------

Network random_named_network(std::mt19937& rng) {
  static const std::vector<std::string> pool = {"t1", "t2", "pump", "valve_2", "remove-old", "m", "d", "x.y",
                                                "install", "Fetch", "_tmp", "schritt_\xc3\xa4", "a1b2", "o"};
  std::vector<std::string> names = pool;
  std::shuffle(names.begin(), names.end(), rng);
  std::size_t n = std::uniform_int_distribution<std::size_t>(1, 7)(rng);
  Network net;
  for (std::size_t i = 0; i < n; ++i) net.add_node(names[i]);
  std::bernoulli_distribution constrained(0.5);
  for (NodeId i = 0; i < n; ++i)
    for (NodeId j = i + 1; j < n; ++j)
      if (constrained(rng)) net.set(i, j, brute::random_relation(rng, 0.4, true));
  return net;
}

/// Same node names and, pair by pair through the names, the same labels.
void expect_same_by_name(const Network& read_back, const Network& written) {
  ASSERT_EQ(read_back.size(), written.size());
  for (NodeId i = 0; i < written.size(); ++i) {
    std::optional<NodeId> ri = read_back.find(written.node(i).name);
    ASSERT_TRUE(ri.has_value()) << written.node(i).name;
    for (NodeId j = 0; j < written.size(); ++j) {
      std::optional<NodeId> rj = read_back.find(written.node(j).name);
      ASSERT_TRUE(rj.has_value());
      ASSERT_EQ(read_back.get(*ri, *rj), written.get(i, j)) << written.node(i).name << " " << written.node(j).name;
    }
  }
}

TEST(NetworkFile, GqrRoundTripsSeveralNetworksPerFile) {
  std::mt19937 rng(5);
  for (int k = 0; k < 200; ++k) {
    std::vector<Network> nets;
    std::ostringstream out;
    std::size_t count = std::uniform_int_distribution<std::size_t>(1, 4)(rng);
    for (std::size_t c = 0; c < count; ++c) {
      nets.push_back(brute::random_network(rng, std::uniform_int_distribution<std::size_t>(1, 8)(rng), 0.5, 0.4));
      // Leave the last node unconstrained now and then: GQR lists no line for it.
      Network& last = nets.back();
      if (c % 2 == 1 && last.size() >= 2)
        for (NodeId i = 0; i + 1 < last.size(); ++i) last.set(i, static_cast<NodeId>(last.size() - 1), Relation::universal());
      write_gqr(out, nets.back(), "net " + std::to_string(c));
    }
    SCOPED_TRACE(out.str());
    auto r = read(out.str());
    EXPECT_FALSE(r->diags.has_errors()) << r->listing();
    ASSERT_EQ(r->file.format, NetworkFormat::gqr);
    ASSERT_EQ(r->file.networks.size(), nets.size());
    for (std::size_t c = 0; c < nets.size(); ++c) {
      const ParsedNetwork& p = r->file.networks[c];
      EXPECT_EQ(p.name, "net " + std::to_string(c));
      ASSERT_TRUE(brute::same_labels(p.network, nets[c])) << brute::describe(p.network);
      for (NodeId i = 0; i < p.network.size(); ++i) EXPECT_EQ(p.network.node(i).name, std::to_string(i));
      EXPECT_EQ(p.assertions.size(), nets[c].constraint_count());
      for (const Assertion& a : p.assertions) EXPECT_EQ(a.relation, nets[c].get(a.from, a.to));
    }
  }
}

TEST(NetworkFile, NamedRoundTripsSeveralNetworksPerFile) {
  std::mt19937 rng(6);
  for (int k = 0; k < 200; ++k) {
    std::vector<Network> nets;
    std::ostringstream out;
    std::size_t count = std::uniform_int_distribution<std::size_t>(1, 4)(rng);
    for (std::size_t c = 0; c < count; ++c) {
      nets.push_back(random_named_network(rng));
      write_named(out, nets.back());
    }
    SCOPED_TRACE(out.str());
    auto r = read(out.str());
    EXPECT_FALSE(r->diags.has_errors()) << r->listing();
    ASSERT_EQ(r->file.format, NetworkFormat::named);
    ASSERT_EQ(r->file.networks.size(), nets.size());
    for (std::size_t c = 0; c < nets.size(); ++c) {
      expect_same_by_name(r->file.networks[c].network, nets[c]);
      // Writing what was read gives the same file again.
      std::ostringstream again;
      write_named(again, r->file.networks[c].network);
      auto r2 = read(again.str());
      ASSERT_EQ(r2->file.networks.size(), 1U);
      expect_same_by_name(r2->file.networks[0].network, nets[c]);
    }
  }
}

// Known limitation, kept as a disabled test until it is fixed: the named notation requires names
// to start with a letter, so a network read from GQR (nodes "0" … "n-1") written with
// --format named does not read back.
TEST(NetworkFile, NamedRoundTripOfANetworkWithNumericNames) {
  // A network read from a GQR file has nodes "0" … "n-1"; converting it to named notation must
  // give a file that reads back as the same network.
  Network net(3);
  net.set(0, 2, Relation(Base::before));
  std::ostringstream out;
  write_named(out, net);
  SCOPED_TRACE(out.str());
  auto r = read(out.str());
  EXPECT_FALSE(r->diags.has_errors()) << r->listing();
  EXPECT_EQ(r->file.format, NetworkFormat::named);
  ASSERT_EQ(r->file.networks.size(), 1U);
  expect_same_by_name(r->file.networks[0].network, net);
}

TEST(NetworkFile, WriteNetworkDispatchesOnTheFormat) {
  Network net;
  for (const char* name : {"a", "b", "c"}) net.add_node(name);
  net.set(0, 2, Relation(Base::before) | Base::meets);
  std::ostringstream gqr, named;
  write_network(gqr, NetworkFormat::gqr, net, "x");
  write_network(named, NetworkFormat::named, net, "x");
  EXPECT_EQ(gqr.str(), "2 #x\n0 2 ( < m )\n.\n");
  EXPECT_EQ(named.str(), "a [<, m] c\nb\n.\n");
}

TEST(NetworkFile, AnUnconstrainedNumericNodeIsWrittenAsASelfEquality) {
  Network net(3);  // nodes "0", "1", "2"; 1 is in no constraint
  net.set(0, 2, Relation(Base::meets));
  std::ostringstream out;
  write_named(out, net);
  EXPECT_EQ(out.str(), "0 [m] 2\n1 [=] 1\n.\n");
  auto r = read(out.str());
  ASSERT_FALSE(r->diags.has_errors()) << r->listing();
  ASSERT_EQ(r->file.networks.size(), 1U);
  expect_same_by_name(r->file.networks[0].network, net);

  std::ostringstream lonely;
  write_named(lonely, Network(2));
  EXPECT_EQ(lonely.str(), "0 [=] 0\n1 [=] 1\n.\n");
  auto l = read(lonely.str());
  ASSERT_FALSE(l->diags.has_errors()) << l->listing();
  EXPECT_EQ(l->file.format, NetworkFormat::named);
  EXPECT_EQ(l->file.networks.at(0).network.size(), 2U);
}

TEST(NetworkFile, TwoLeadingIntegersInANamedFileAreGqr) {
  auto r = read("a [<] b\n0 1 ( < )\n.\n");
  EXPECT_TRUE(r->diags.has_errors());
  EXPECT_NE(r->listing().find("GQR"), std::string::npos) << r->listing();
}

// --- format recognition ------------------------------------------------------------------------------

TEST(NetworkFile, RecognisesGqrByALoneIntegerAfterCommentsAndBlankLines) {
  auto r = read("# a comment\n\n   \n3 #four nodes\n0 1 ( < m )\n2 3 ( d )\n.\n");
  EXPECT_TRUE(r->diags.diagnostics().empty()) << r->listing();
  EXPECT_EQ(r->file.format, NetworkFormat::gqr);
  ASSERT_EQ(r->file.networks.size(), 1U);
  EXPECT_EQ(r->file.networks[0].name, "four nodes");
  EXPECT_EQ(r->file.networks[0].network.size(), 4U);
  EXPECT_EQ(r->file.networks[0].network.get(0, 1), Relation(Base::before) | Base::meets);
  EXPECT_EQ(r->sources.position(r->file.networks[0].where).line, 4U);
}

TEST(NetworkFile, RecognisesNamedNotation) {
  for (const char* text : {"t1 [s] t2\nt2 o t3\n.\n", "# header\nlonely\nt1 [<, m] t2\n"}) {
    auto r = read(text);
    EXPECT_TRUE(r->diags.diagnostics().empty()) << r->listing();
    EXPECT_EQ(r->file.format, NetworkFormat::named) << text;
    ASSERT_EQ(r->file.networks.size(), 1U);
  }
  auto r = read("t1 [s] t2\nt2 o t3\n.\nu [<, m] v\n.\n");
  ASSERT_EQ(r->file.networks.size(), 2U);
  const Network& first = r->file.networks[0].network;
  EXPECT_EQ(first.get(*first.find("t1"), *first.find("t2")), Relation(Base::starts));
  EXPECT_EQ(first.get(*first.find("t3"), *first.find("t2")), Relation(Base::overlapped_by));
  EXPECT_EQ(r->file.networks[0].assertions.size(), 2U);
  EXPECT_EQ(r->sources.position(r->file.networks[1].where).line, 4U);
}

TEST(NetworkFile, NamedNotationAcceptsGqrStyleSets) {
  // The named reader takes `( < m )` as well as `[<, m]` (no commas inside parentheses).
  for (const char* text : {"t1 ( < ) t2\n", "t1 ( < m ) t2\n", "t1 ( ) t2\n"}) {
    auto r = read(text);
    EXPECT_FALSE(r->diags.has_errors()) << text << r->listing();
    ASSERT_EQ(r->file.networks.size(), 1U);
    EXPECT_EQ(r->file.networks[0].assertions.size(), 1U) << text;
  }
  auto r = read("t1 ( < m ) t2\n");
  ASSERT_EQ(r->file.networks.size(), 1U);
  const Network& net = r->file.networks[0].network;
  ASSERT_TRUE(net.find("t1") && net.find("t2")) << r->listing();
  EXPECT_EQ(net.get(*net.find("t1"), *net.find("t2")), Relation(Base::before) | Base::meets);
}

TEST(NetworkFile, AnEmptyFileHoldsNoNetwork) {
  auto r = read("# nothing here\n\n");
  expect_one(*r, DiagId::net_no_network, 1, 1);
  EXPECT_TRUE(r->file.networks.empty());
}

// --- diagnostics -------------------------------------------------------------------------------------

TEST(NetworkFileDiagnostics, UnknownRelationWithoutSuggestion) {
  auto r = read("t1 [<, q] t2\n");
  expect_one(*r, DiagId::net_unknown_relation, 1, 8);
  auto g = read("1 #n\n0 1 ( < zz )\n.\n");
  expect_one(*g, DiagId::net_unknown_relation, 2, 9);
}

TEST(NetworkFileDiagnostics, UnknownRelationWithSuggestion) {
  auto r = read("t1 [b] t2\n");
  expect_one(*r, DiagId::net_unknown_relation_suggest, 1, 5);
  EXPECT_NE(r->diags.diagnostics()[0].message.find("'<'"), std::string::npos) << r->listing();
  auto misspelt = read("a [m, overlapz] b\n");
  expect_one(*misspelt, DiagId::net_unknown_relation_suggest, 1, 7);
  EXPECT_NE(misspelt->diags.diagnostics()[0].message.find("'o'"), std::string::npos) << misspelt->listing();
  auto g = read("1 #n\n0 1 ( eq )\n.\n");
  expect_one(*g, DiagId::net_unknown_relation_suggest, 2, 7);
  EXPECT_NE(g->diags.diagnostics()[0].message.find("'='"), std::string::npos) << g->listing();
}

TEST(NetworkFileDiagnostics, IndexOutOfRange) {
  auto r = read("2 #n\n0 3 ( < )\n.\n");
  expect_one(*r, DiagId::net_index_too_large, 2, 3);
  ASSERT_EQ(r->diags.diagnostics()[0].notes.size(), 1U);
  EXPECT_EQ(r->diags.diagnostics()[0].notes[0].id, DiagId::note_network_starts_here);
  EXPECT_EQ(r->sources.position(r->diags.diagnostics()[0].notes[0].range).line, 1U);
  auto huge = read("2 #n\n99999999999999999999999 1 ( < )\n.\n");
  expect_one(*huge, DiagId::net_index_too_large, 2, 1);
  auto word = read("2 #n\n0 x ( < )\n.\n");
  expect_one(*word, DiagId::net_expected_index, 2, 3);
}

TEST(NetworkFileDiagnostics, MissingClosingParenthesisOrBracket) {
  auto g = read("2 #n\n0 1 ( < m\n.\n");
  expect_one(*g, DiagId::net_expected_close, 2, 10);
  auto paren = read("t1 ( < m\n");
  expect_one(*paren, DiagId::net_expected_close, 1, 9);
  // In brackets a relation is followed by ',' or ']'.
  auto bracket = read("t1 [<, m\n");
  expect_one(*bracket, DiagId::net_expected_comma, 1, 9);
  EXPECT_NE(bracket->diags.diagnostics()[0].message.find("']'"), std::string::npos);
  auto open = read("2 #n\n0 1 < )\n.\n");
  expect_one(*open, DiagId::net_expected_open, 2, 5);
}

TEST(NetworkFileDiagnostics, MissingComma) {
  auto r = read("t1 [< m] t2\n");
  expect_one(*r, DiagId::net_expected_comma, 1, 7);
}

TEST(NetworkFileDiagnostics, MissingRelationName) {
  auto trailing = read("t1 [<, ] t2\n");
  expect_one(*trailing, DiagId::net_expected_relation, 1, 8);
  auto leading = read("t1 [, <] t2\n");
  expect_one(*leading, DiagId::net_expected_relation, 1, 5);
}

TEST(NetworkFileDiagnostics, SelfConstraintWithoutEqual) {
  auto r = read("t1 [<, m] t1\n");
  expect_one(*r, DiagId::net_self_constraint, 1, 4);
  EXPECT_TRUE(r->file.networks.at(0).assertions.empty());
  auto g = read("1 #n\n0 0 ( < )\n.\n");
  expect_one(*g, DiagId::net_self_constraint, 2, 5);
  auto fine = read("t1 [=, <] t1\n");
  EXPECT_FALSE(fine->diags.has_errors()) << fine->listing();
}

TEST(NetworkFileDiagnostics, TrailingTokens) {
  auto r = read("t1 [<] t2 t3\n");
  expect_one(*r, DiagId::net_expected_end_of_line, 1, 11);
  auto g = read("1 #n\n0 1 ( < ) x\n.\n");
  expect_one(*g, DiagId::net_expected_end_of_line, 2, 11);
  auto header = read("1 #a\n0 1 ( < )\n.\n3 4\n.\n");
  expect_one(*header, DiagId::net_expected_max_index, 4, 1);
}

TEST(NetworkFileDiagnostics, TooManyNodes) {
  ReadLimits limits;
  limits.max_nodes = 3;
  auto g = read("3 #n\n0 1 ( < )\n.\n", limits);
  ASSERT_GE(g->diags.diagnostics().size(), 1U);
  EXPECT_EQ(g->diags.diagnostics()[0].id, DiagId::net_too_many_nodes) << g->listing();
  EXPECT_EQ(g->at(0).line, 1U);
  EXPECT_EQ(g->at(0).column, 1U);
  auto fits = read("2 #n\n0 1 ( < )\n.\n", limits);
  EXPECT_TRUE(fits->diags.diagnostics().empty()) << fits->listing();
  auto named = read("a [<] b\nc [<] d\nd [<] e\n", limits);
  expect_one(*named, DiagId::net_too_many_nodes, 2, 7);
  EXPECT_EQ(named->file.networks.at(0).network.size(), 3U);
}

TEST(NetworkFileDiagnostics, AHeaderThatWrapsTheNodeCountIsRefused) {
  // 2^64 - 1 as the largest index: its count does not fit in 64 bits and must not wrap to 0.
  auto r = read("18446744073709551615 #n\n0 1 ( < )\n5 7 ( > )\n.\n");
  expect_one(*r, DiagId::net_too_many_nodes, 1, 1);
  EXPECT_NE(r->diags.diagnostics()[0].message.find("18446744073709551616 nodes"), std::string::npos) << r->listing();
  EXPECT_TRUE(r->file.networks.empty());
}

TEST(NetworkFileDiagnostics, ALongHeaderReportsItsNodeCountExactly) {
  // 19 and 25 digits: the count is the largest index plus one, however long the number.
  auto r = read("1000000000000000000\n.\n");
  expect_one(*r, DiagId::net_too_many_nodes, 1, 1);
  EXPECT_NE(r->diags.diagnostics()[0].message.find("1000000000000000001 nodes"), std::string::npos) << r->listing();
  auto longer = read("9999999999999999999999999\n.\n");
  expect_one(*longer, DiagId::net_too_many_nodes, 1, 1);
  EXPECT_NE(longer->diags.diagnostics()[0].message.find("10000000000000000000000000 nodes"), std::string::npos)
      << longer->listing();
  auto zeros = read("000000000000000000000003\n0 3 ( < )\n.\n");
  EXPECT_FALSE(zeros->diags.has_errors()) << zeros->listing();
  ASSERT_EQ(zeros->file.networks.size(), 1U);
  EXPECT_EQ(zeros->file.networks[0].network.size(), 4U);
}

TEST(NetworkFileDiagnostics, AVerdictIsNotReadAsANetwork) {
  // `aipc temporal close` prints `inconsistent` for a network without a closure: read back, the
  // word must not become a one-node network that is consistent.
  auto named = read("a [<] b\n.\ninconsistent\n");
  expect_one(*named, DiagId::net_verdict_not_network, 3, 1);
  auto gqr = read("1\n0 1 ( < )\n.\nunknown\n");
  expect_one(*gqr, DiagId::net_verdict_not_network, 4, 1);
  auto alone = read("consistent\n");
  expect_one(*alone, DiagId::net_verdict_not_network, 1, 1);
}

TEST(NetworkFile, NodesNamedLikeVerdictsRoundTrip) {
  Network net;
  net.add_node("inconsistent");
  net.add_node("unknown");
  net.add_node("a");
  std::ostringstream out;
  write_named(out, net);
  auto r = read(out.str());
  EXPECT_TRUE(r->diags.diagnostics().empty()) << out.str() << r->listing();
  ASSERT_EQ(r->file.networks.size(), 1U);
  expect_same_by_name(r->file.networks[0].network, net);
}

TEST(NetworkFileDiagnostics, ARefusedGqrHeaderSkipsItsNetwork) {
  // One error for the header; the constraint lines of the refused network are not headers.
  ReadLimits limits;
  limits.max_nodes = 3;
  auto r = read("3 #n\n0 1 ( < )\n0 2 ( < )\n1 2 ( < )\n.\n1 #m\n0 1 ( > )\n.\n", limits);
  expect_one(*r, DiagId::net_too_many_nodes, 1, 1);
  ASSERT_EQ(r->file.networks.size(), 1U);
  EXPECT_EQ(r->file.networks[0].name, "m");
}

TEST(NetworkFileDiagnostics, GqrWithoutTerminatorWarns) {
  auto r = read("1 #n\n0 1 ( < )\n");
  expect_one(*r, DiagId::net_missing_terminator, 1, 1);
  EXPECT_EQ(r->diags.diagnostics()[0].severity, diag::Severity::warning);
  EXPECT_FALSE(r->diags.has_errors());
  ASSERT_EQ(r->file.networks.size(), 1U);
  EXPECT_EQ(r->file.networks[0].network.get(0, 1), Relation(Base::before));
}

TEST(NetworkFileDiagnostics, WarningsForDuplicateAndEmptySets) {
  auto dup = read("t1 [<, m, <] t2\n");
  expect_one(*dup, DiagId::net_duplicate_base, 1, 11);
  auto empty = read("t1 [] t2\n");
  expect_one(*empty, DiagId::net_empty_set, 1, 4);
  EXPECT_TRUE(empty->file.networks.at(0).network.get(0, 1).is_empty());
}

TEST(NetworkFileDiagnostics, MixedFormats) {
  auto r = read("t1 [<] t2\n0 1 ( < )\n");
  expect_one(*r, DiagId::net_mixed_formats, 2, 1);
}

TEST(NetworkFileDiagnostics, ReadingRecoversAtTheNextLine) {
  auto r = read("t1 [q] t2\nt3 [<] t4\nt5 [< m] t6\nt3 [o, d] t5\n.\n");
  ASSERT_EQ(r->diags.error_count(), 2U) << r->listing();
  EXPECT_EQ(r->at(0).line, 1U);
  EXPECT_EQ(r->at(1).line, 3U);
  ASSERT_EQ(r->file.networks.size(), 1U);
  const ParsedNetwork& p = r->file.networks[0];
  EXPECT_EQ(p.assertions.size(), 2U);
  ASSERT_TRUE(p.network.find("t3") && p.network.find("t4") && p.network.find("t5"));
  EXPECT_EQ(p.network.get(*p.network.find("t3"), *p.network.find("t4")), Relation(Base::before));
  EXPECT_EQ(p.network.get(*p.network.find("t3"), *p.network.find("t5")), Relation(Base::overlaps) | Base::during);
  EXPECT_EQ(r->sources.position(p.assertions[0].where).line, 2U);
}

}  // namespace
}  // namespace aip::temporal
