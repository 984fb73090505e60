// Readers for GQR constraint networks and the paper's named notation, with diagnostics.
#include <algorithm>
#include <array>
#include <cctype>
#include <charconv>
#include <optional>

#include "aip/diag/visible.hpp"
#include "aip/support/suggest.hpp"
#include "aip/temporal/io/lexer.hpp"
#include "aip/temporal/io/network_file.hpp"

namespace aip::temporal {

using diag::DiagId;
using diag::SourceRange;
using io::Token;

std::string_view to_string(NetworkFormat f) { return f == NetworkFormat::gqr ? "GQR" : "named"; }

namespace {

// Names people reach for that are not the paper's, with the relation they mean.
constexpr std::array<std::pair<std::string_view, std::string_view>, 9> aliases = {{
    {"b", "<"}, {"bi", ">"}, {"e", "="}, {"eq", "="}, {"==", "="},
    {"mb", "mi"}, {"ob", "oi"}, {"c", "di"}, {"<=", "[<, m]"},
}};

// The relation a mistyped word likely means: an alias, or the first long name within two edits
// (a word under three letters is too short to guess from).
std::optional<std::string_view> suggest(std::string_view word) {
  for (auto [alias, meant] : aliases) {
    if (word == alias) return meant;
  }
  static constexpr std::array<std::string_view, base_count> long_names = {
      "before", "after", "equals", "meets", "met-by", "overlaps", "overlapped-by",
      "during", "contains", "starts", "started-by", "finishes", "finished-by"};
  if (word.size() < 3) return std::nullopt;
  for (std::size_t i = 0; i < long_names.size(); ++i) {
    if (support::edit_distance(word, long_names[i]) <= 2) return base_names[i];
  }
  return std::nullopt;
}

// The count of nodes a GQR header declares, its largest index plus one, in decimal digits: the
// header may be any number of digits, so the sum is done on the text and never overflows.
std::string decimal_successor(std::string_view digits) {
  std::string n(digits.substr(std::min(digits.find_first_not_of('0'), digits.size())));
  std::size_t i = n.size();
  while (i > 0 && n[i - 1] == '9') n[--i] = '0';
  if (i == 0) n.insert(n.begin(), '1');
  else ++n[i - 1];
  return n;
}

// A line holding only `consistent`, `inconsistent` or `unknown`: what the temporal commands print
// instead of a network, which must not read back as a one-node network (the writer spells a node
// of that name `inconsistent [=] inconsistent`).
bool is_lone_verdict(std::string_view line, std::uint32_t start, const Token& first) {
  if (first.kind != Token::Kind::word || !is_verdict_word(first.text)) return false;
  io::LineLexer lex(line, start);
  lex.next();
  return lex.peek().kind == Token::Kind::end;
}

// A node name: a word that starts like an identifier, or an integer (a network read from GQR
// has nodes named 0 … n-1, and converting it to named notation must keep them).
bool is_name(const Token& t) {
  if (t.kind == Token::Kind::integer) return true;
  if (t.kind != Token::Kind::word || t.text.empty()) return false;
  auto c = static_cast<unsigned char>(t.text.front());
  return std::isalpha(c) || c == '_' || c >= 0x80;
}

class Reader {
 public:
  Reader(const diag::SourceManager& sources, diag::FileId file, diag::DiagnosticEngine& diags, const ReadLimits& limits)
      : file_(sources.file(file)), id_(file), diags_(diags), limits_(limits) {}

  NetworkFile read() {
    const std::string& text = file_.text();
    if (auto bad = limits_.require_utf8 ? diag::first_invalid_utf8(text) : std::nullopt) {  // names end up in outputs and JSON: refused whole
      diags_.report(DiagId::net_not_utf8, range(*bad, *bad + 1), static_cast<unsigned>(static_cast<unsigned char>(text[*bad])));
      return std::move(out_);
    }
    bool decided = false;
    for (std::uint32_t line = 1; line <= file_.line_count() && !diags_.saturated(); ++line) {
      std::uint32_t start = file_.line_start(line);
      std::string_view content = file_.line_text(line);
      io::LineLexer lex(content, start);
      Token first = lex.peek();
      if (first.kind == Token::Kind::end) {
        continue;
      }
      if (is_lone_verdict(content, start, first)) {
        diags_.report(DiagId::net_verdict_not_network, range(first), first.text);
        continue;
      }
      if (!decided) {
        io::LineLexer probe(content, start);
        probe.next();
        bool lone_integer = first.kind == Token::Kind::integer && probe.peek().kind == Token::Kind::end;
        out_.format = lone_integer ? NetworkFormat::gqr : NetworkFormat::named;
        decided = true;
      }
      if (out_.format == NetworkFormat::gqr) gqr_line(lex, range(start, start + static_cast<std::uint32_t>(content.size())));
      else named_line(lex, range(start, start + static_cast<std::uint32_t>(content.size())));
    }
    (void)text;
    if (open_ && out_.format == NetworkFormat::gqr) {
      diags_.report(DiagId::net_missing_terminator, current().where)
          .note(DiagId::note_network_starts_here, current().where);
    }
    if (out_.networks.empty() && !diags_.has_errors()) {
      diags_.report(DiagId::net_no_network, range(0, 0));
    }
    return std::move(out_);
  }

  // The parts below are used line by line, and by read_relation for a single set.
  SourceRange range(std::uint32_t b, std::uint32_t e) const { return {id_, b, e}; }
  SourceRange range(const Token& t) const { return range(t.offset, t.end_offset()); }
  ParsedNetwork& current() { return out_.networks.back(); }

  bool is_terminator(io::LineLexer& lex) {
    Token t = lex.peek();
    if (t.kind != Token::Kind::word || t.text != ".") return false;
    io::LineLexer copy = lex;
    copy.next();
    return copy.peek().kind == Token::Kind::end;
  }

  void expect_end(io::LineLexer& lex) {
    Token t = lex.next();
    if (t.kind != Token::Kind::end) diags_.report(DiagId::net_expected_end_of_line, range(t), describe(t));
  }

  // --- GQR ---------------------------------------------------------------------------------------
  void gqr_line(io::LineLexer& lex, SourceRange line) {
    if (is_terminator(lex)) {
      open_ = false;
      skipping_ = false;
      return;
    }
    if (skipping_) return;
    if (!open_) {
      Token t = lex.next();
      if (t.kind != Token::Kind::integer || lex.peek().kind != Token::Kind::end) {
        diags_.report(DiagId::net_expected_max_index, range(t), describe(t));
        return;
      }
      std::uint64_t max_index = 0;
      auto [p, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), max_index);
      (void)p;
      // Compared as an index, not as index + 1: 2^64 - 1 would wrap the count to 0.
      if (ec != std::errc() || max_index >= limits_.max_nodes) {
        diags_.report(DiagId::net_too_many_nodes, range(t), decimal_successor(t.text), limits_.max_nodes);
        skipping_ = true;  // its constraint lines are not headers: skip them up to its '.'
        return;
      }
      out_.networks.push_back({std::string(lex.comment()), line, Network(max_index + 1), {}});
      open_ = true;
      return;
    }
    std::optional<NodeId> i = gqr_index(lex);
    if (!i) return;
    std::optional<NodeId> j = gqr_index(lex);
    if (!j) return;
    Token open = lex.next();
    if (open.kind != Token::Kind::lparen) {
      diags_.report(DiagId::net_expected_open, range(open), "(", describe(open));
      return;
    }
    Relation r;
    std::uint32_t set_begin = open.offset;
    while (true) {
      Token t = lex.next();
      if (t.kind == Token::Kind::rparen) {
        finish_constraint(*i, *j, r, range(set_begin, t.end_offset()), line);
        expect_end(lex);
        return;
      }
      if (t.kind != Token::Kind::word) {
        diags_.report(DiagId::net_expected_close, range(t), ")", describe(t));
        return;
      }
      if (!add_base(r, t)) return;
    }
  }

  std::optional<NodeId> gqr_index(io::LineLexer& lex) {
    Token t = lex.next();
    if (t.kind != Token::Kind::integer) {
      diags_.report(DiagId::net_expected_index, range(t), describe(t));
      return std::nullopt;
    }
    std::uint64_t v = 0;
    auto [p, ec] = std::from_chars(t.text.data(), t.text.data() + t.text.size(), v);
    (void)p;
    std::size_t size = current().network.size();
    std::size_t max = size == 0 ? 0 : size - 1;
    if (ec != std::errc() || v >= size) {
      diags_.report(DiagId::net_index_too_large, range(t), t.text, max)
          .note(DiagId::note_network_starts_here, current().where);
      return std::nullopt;
    }
    return static_cast<NodeId>(v);
  }

  // --- named notation ----------------------------------------------------------------------------
  void named_line(io::LineLexer& lex, SourceRange line) {
    if (is_terminator(lex)) {
      open_ = false;
      return;
    }
    if (!open_) {
      out_.networks.push_back({"", line, Network(), {}});
      open_ = true;
    }
    Token a = lex.next();
    if (!is_name(a)) {
      diags_.report(DiagId::net_expected_node_name, range(a), describe(a));
      return;
    }
    // `0 1 ( < )` and a lone `2` are GQR; a node with a numeric name is written `2 [=] 2` alone.
    if (a.kind == Token::Kind::integer &&
        (lex.peek().kind == Token::Kind::integer || lex.peek().kind == Token::Kind::end)) {
      diags_.report(DiagId::net_mixed_formats, range(a), "named", "GQR");
      return;
    }
    if (lex.peek().kind == Token::Kind::end) {  // a node on its own
      named_node(a);
      return;
    }
    std::optional<std::pair<Relation, SourceRange>> r = named_relation(lex);
    if (!r) return;
    Token b = lex.next();
    if (!is_name(b)) {
      diags_.report(DiagId::net_expected_node_name, range(b), describe(b));
      return;
    }
    expect_end(lex);
    std::optional<NodeId> ia = named_node(a);
    std::optional<NodeId> ib = named_node(b);
    if (ia && ib) finish_constraint(*ia, *ib, r->first, r->second, line);
  }

  std::optional<NodeId> named_node(const Token& t) {
    Network& net = current().network;
    if (auto id = net.find(t.text)) return id;
    if (net.size() >= limits_.max_nodes) {
      if (!node_limit_reported_) {
        diags_.report(DiagId::net_too_many_nodes, range(t), net.size() + 1, limits_.max_nodes);
        node_limit_reported_ = true;
      }
      return std::nullopt;
    }
    return net.add_node(std::string(t.text), range(t));
  }

  std::optional<std::pair<Relation, SourceRange>> named_relation(io::LineLexer& lex) {
    Token open = lex.next();
    Relation r;
    if (open.kind == Token::Kind::word) {  // a single base relation: `t1 < t2`
      if (!add_base(r, open)) return std::nullopt;
      return std::pair{r, range(open)};
    }
    bool bracket = open.kind == Token::Kind::lbracket;
    if (!bracket && open.kind != Token::Kind::lparen) {
      diags_.report(DiagId::net_expected_open, range(open), "[", describe(open));
      return std::nullopt;
    }
    if (!bracket) {  // GQR style: ( < s o )
      while (true) {
        Token t = lex.next();
        if (t.kind == Token::Kind::rparen) return std::pair{r, range(open.offset, t.end_offset())};
        if (t.kind != Token::Kind::word) {
          diags_.report(DiagId::net_expected_close, range(t), ")", describe(t));
          return std::nullopt;
        }
        if (!add_base(r, t)) return std::nullopt;
      }
    }
    Token t = lex.next();  // the paper's style: [<, s, o]
    if (t.kind == Token::Kind::rbracket) return std::pair{r, range(open.offset, t.end_offset())};
    while (true) {
      if (t.kind != Token::Kind::word) {
        diags_.report(DiagId::net_expected_relation, range(t), describe(t));
        return std::nullopt;
      }
      if (!add_base(r, t)) return std::nullopt;
      t = lex.next();
      if (t.kind == Token::Kind::rbracket) return std::pair{r, range(open.offset, t.end_offset())};
      if (t.kind != Token::Kind::comma) {
        diags_.report(DiagId::net_expected_comma, range(t), describe(t));
        return std::nullopt;
      }
      t = lex.next();
    }
  }

  // --- shared --------------------------------------------------------------------------------------
  bool add_base(Relation& r, const Token& t) {
    std::optional<Base> b = parse_base(t.text);
    if (!b) {
      if (auto s = suggest(t.text)) diags_.report(DiagId::net_unknown_relation_suggest, range(t), t.text, *s);
      else diags_.report(DiagId::net_unknown_relation, range(t), t.text);
      return false;
    }
    if (r.contains(*b)) diags_.report(DiagId::net_duplicate_base, range(t), t.text);
    r |= *b;
    return true;
  }

  void finish_constraint(NodeId i, NodeId j, Relation r, SourceRange set, SourceRange line) {
    ParsedNetwork& pn = current();
    if (i == j) {
      if (!r.contains(Base::equal)) {
        diags_.report(DiagId::net_self_constraint, set, pn.network.node(i).name, to_string(r));
      }
      return;
    }
    if (r.is_empty()) diags_.report(DiagId::net_empty_set, set);
    pn.assertions.push_back({i, j, r, line});
    pn.network.constrain(i, j, r);
  }


 private:
  const diag::SourceFile& file_;
  diag::FileId id_;
  diag::DiagnosticEngine& diags_;
  const ReadLimits& limits_;
  NetworkFile out_;
  bool open_ = false;
  bool skipping_ = false;  ///< inside a GQR network whose header was refused
  bool node_limit_reported_ = false;
};

}  // namespace

std::optional<Relation> read_relation(const diag::SourceManager& sources, diag::FileId file,
                                      diag::DiagnosticEngine& diags) {
  ReadLimits limits;
  Reader reader(sources, file, diags, limits);
  const diag::SourceFile& f = sources.file(file);
  std::string_view text = f.text();
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.remove_suffix(1);
  io::LineLexer lex(text, 0);
  if (lex.peek().kind == Token::Kind::end) {
    diags.report(DiagId::net_expected_open, {file, 0, 0}, "[", "nothing");
    return std::nullopt;
  }
  std::size_t before = diags.error_count();
  auto r = reader.named_relation(lex);
  if (!r) return std::nullopt;
  reader.expect_end(lex);
  if (diags.error_count() > before) return std::nullopt;
  return r->first;
}

NetworkFile read_networks(const diag::SourceManager& sources, diag::FileId file, diag::DiagnosticEngine& diags,
                          const ReadLimits& limits) {
  return Reader(sources, file, diags, limits).read();
}

}  // namespace aip::temporal
