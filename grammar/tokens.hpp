// The lexical level of .aip as X3 parsers: names, variables, numbers, strings, keywords,
// relation names. Each scans bytes itself, so UTF-8 and the paper's hyphenated names are exact.
#pragma once

#include <array>
#include <string>
#include <string_view>

#include <boost/spirit/home/x3.hpp>

namespace aip::grammar::tokens {

namespace x3 = boost::spirit::x3;

inline constexpr std::array<std::string_view, 27> keywords = {
    "import", "primitive", "characteristic", "object", "agent", "on", "task", "problem", "subgoals",
    "preconditions", "main-effects", "side-effects", "emit", "can", "perform", "goal", "init", "agents",
    "self", "yes", "no", "nil", "of", "set", "true", "false", "forall"};

inline bool is_keyword(std::string_view s) {
  for (std::string_view k : keywords)
    if (k == s) return true;
  return false;
}

/// Layout between tokens (the skipper's whitespace). A relation name ends at any of it.
inline bool layout(unsigned char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
inline bool name_start(unsigned char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c >= 0x80; }
inline bool name_char(unsigned char c) { return name_start(c) || (c >= '0' && c <= '9') || c == '-'; }
inline bool digit(unsigned char c) { return c >= '0' && c <= '9'; }

/// Length of the name starting at p (0 if none). A trailing '-' is not part of a name.
inline std::size_t scan_name(const char* p, const char* end) {
  if (p == end || !name_start(static_cast<unsigned char>(*p))) return 0;
  const char* q = p + 1;
  while (q != end && name_char(static_cast<unsigned char>(*q))) ++q;
  while (q - p > 1 && q[-1] == '-') --q;
  return static_cast<std::size_t>(q - p);
}

/// A parser over one token kind. `Scan(p, end, text)` returns the length matched (0: no match)
/// and sets the attribute text.
template <typename Scan>
struct token_parser : x3::parser<token_parser<Scan>> {
  using attribute_type = std::string;
  static bool const has_attribute = true;

  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr& attr) const {
    x3::skip_over(first, last, ctx);
    if (first == last) return false;
    std::string text;
    std::size_t n = Scan{}(&*first, &*first + (last - first), text);
    if (n == 0) return false;
    x3::traits::move_to(text, attr);
    first += static_cast<std::ptrdiff_t>(n);
    return true;
  }
};

struct scan_identifier {
  std::size_t operator()(const char* p, const char* end, std::string& text) const {
    std::size_t n = scan_name(p, end);
    if (n == 0 || (p + n != end && p[n] == '?')) return 0;
    text.assign(p, n);
    return is_keyword(text) ? 0 : n;
  }
};

/// A keyword where a name was meant (a subtask's label): the same spelling, not followed by '?'.
struct scan_keyword {
  std::size_t operator()(const char* p, const char* end, std::string& text) const {
    std::size_t n = scan_name(p, end);
    if (n == 0 || (p + n != end && p[n] == '?')) return 0;
    text.assign(p, n);
    return is_keyword(text) ? n : 0;
  }
};

/// A name used as a value or a type: keywords other than the literals are allowed here
/// (`power-status = on`, `attached-to : object`).
struct scan_symbol {
  std::size_t operator()(const char* p, const char* end, std::string& text) const {
    std::size_t n = scan_name(p, end);
    if (n == 0 || (p + n != end && p[n] == '?')) return 0;
    text.assign(p, n);
    for (std::string_view literal : {"yes", "no", "nil", "true", "false", "self"})
      if (text == literal) return 0;
    return n;
  }
};

struct scan_variable {
  std::size_t operator()(const char* p, const char* end, std::string& text) const {
    std::size_t n = scan_name(p, end);
    if (n == 0 || p + n == end || p[n] != '?') return 0;
    text.assign(p, n);
    return n + 1;
  }
};

/// -?digits(.digits)?([eE][+-]?digits)?, not followed by a name character.
struct scan_number {
  std::size_t operator()(const char* p, const char* end, std::string& text) const {
    const char* q = p;
    if (q != end && (*q == '-' || *q == '+')) ++q;
    const char* digits = q;
    while (q != end && digit(static_cast<unsigned char>(*q))) ++q;
    if (q == digits) return 0;
    if (q + 1 < end && *q == '.' && digit(static_cast<unsigned char>(q[1]))) {
      q += 2;
      while (q != end && digit(static_cast<unsigned char>(*q))) ++q;
    }
    if (q != end && (*q == 'e' || *q == 'E')) {
      const char* e = q + 1;
      if (e != end && (*e == '+' || *e == '-')) ++e;
      if (e != end && digit(static_cast<unsigned char>(*e))) {
        q = e;
        while (q != end && digit(static_cast<unsigned char>(*q))) ++q;
      }
    }
    if (q != end && name_char(static_cast<unsigned char>(*q)) && !(*q == '-')) return 0;  // 3kg is not a number
    text.assign(p, static_cast<std::size_t>(q - p));
    return static_cast<std::size_t>(q - p);
  }
};

/// A string literal; the attribute is the raw text between the quotes (escapes are resolved
/// later, where errors can be reported with positions). No newline inside.
struct scan_string {
  std::size_t operator()(const char* p, const char* end, std::string& text) const {
    if (p == end || *p != '"') return 0;
    const char* q = p + 1;
    while (q != end && *q != '"' && *q != '\n') {
      if (*q == '\\' && q + 1 != end && q[1] != '\n') ++q;
      ++q;
    }
    if (q == end || *q != '"') return 0;
    text.assign(p + 1, static_cast<std::size_t>(q - p - 1));
    return static_cast<std::size_t>(q - p + 1);
  }
};

/// A relation name inside a relation set: a name (`m`, `mi`, or a typo such as `mj`, left to the
/// analyser, which names the 13), or a run of other characters (`<`, or a typo such as `=<`), so
/// that `a<b` splits as the reader sees it. It ends at layout and at the punctuation of a link.
struct scan_relation_name {
  std::size_t operator()(const char* p, const char* end, std::string& text) const {
    std::size_t n = scan_name(p, end);
    if (n == 0) {
      auto other = [](unsigned char c) {
        return !layout(c) && !name_char(c) && c != ',' && c != '[' && c != ']' && c != '(' && c != ')' &&
               c != '#' && c != '{' && c != '}' && c != '?';
      };
      while (p + n != end && other(static_cast<unsigned char>(p[n]))) ++n;
    }
    text.assign(p, n);
    return n;
  }
};

/// A relation written alone between two labels (`a < b`, `a m b`): one of the 13 names exactly.
/// Anything else there is more likely a subtask without its ':' than a misspelt relation.
struct scan_base_relation {
  std::size_t operator()(const char* p, const char* end, std::string& text) const {
    static constexpr std::array<std::string_view, 13> relations = {"<", ">", "=", "m", "mi", "o", "oi",
                                                                   "d", "di", "s", "si", "f", "fi"};
    std::size_t n = scan_relation_name{}(p, end, text);
    for (std::string_view r : relations)
      if (r == text) return n;
    return 0;
  }
};

/// A unit name (not the start of a path).
struct scan_unit {
  std::size_t operator()(const char* p, const char* end, std::string& text) const {
    static constexpr std::array<std::string_view, 16> units = {"kg", "g", "m", "cm", "mm", "km", "N", "kN",
                                                               "rad", "deg", "s", "ms", "min", "h", "Nm", "mNm"};
    std::size_t n = scan_name(p, end);
    if (n == 0 || (p + n != end && (p[n] == '.' || p[n] == '?'))) return 0;
    std::string_view word(p, n);
    for (std::string_view u : units) {
      if (u == word) {
        text.assign(word);
        return n;
      }
    }
    return 0;
  }
};

/// The unit of a quantity: on the number's line, after spaces or tabs only. Otherwise a property
/// named like a unit would be read as the unit of a number on the line before (`count = 3`, then
/// `s = 4`). This parser does its own skipping: the skipper would cross line breaks and comments.
struct unit_parser : x3::parser<unit_parser> {
  using attribute_type = std::string;
  static bool const has_attribute = true;

  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const&, RCtx&, Attr& attr) const {
    It p = first;
    while (p != last && (*p == ' ' || *p == '\t')) ++p;
    if (p == last) return false;
    std::string text;
    std::size_t n = scan_unit{}(&*p, &*p + (last - p), text);
    if (n == 0) return false;
    x3::traits::move_to(text, attr);
    first = p + static_cast<std::ptrdiff_t>(n);
    return true;
  }
};

inline unit_parser const unit_token{};
inline token_parser<scan_identifier> const identifier_token{};
inline token_parser<scan_symbol> const symbol_token{};
inline token_parser<scan_keyword> const keyword_token{};
inline token_parser<scan_variable> const variable_token{};
inline token_parser<scan_number> const number_token{};
inline token_parser<scan_string> const string_token{};
inline token_parser<scan_relation_name> const relation_name_token{};
inline token_parser<scan_base_relation> const base_relation_token{};

/// A keyword: the exact word, not followed by a name character or '?'.
struct keyword_parser : x3::parser<keyword_parser> {
  using attribute_type = x3::unused_type;
  static bool const has_attribute = false;
  std::string_view word;

  constexpr explicit keyword_parser(std::string_view w) : word(w) {}

  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx&, Attr&) const {
    x3::skip_over(first, last, ctx);
    auto avail = static_cast<std::size_t>(last - first);
    if (avail < word.size() || std::string_view(&*first, word.size()) != word) return false;
    if (avail > word.size()) {
      auto c = static_cast<unsigned char>(first[static_cast<std::ptrdiff_t>(word.size())]);
      if (name_char(c) || c == '?') return false;
    }
    first += static_cast<std::ptrdiff_t>(word.size());
    return true;
  }
};

inline keyword_parser kw(std::string_view w) { return keyword_parser(w); }

/// A keyword whose attribute is its own text (for block kinds).
struct keyword_text_parser : x3::parser<keyword_text_parser> {
  using attribute_type = std::string;
  static bool const has_attribute = true;
  std::string_view word;

  constexpr explicit keyword_text_parser(std::string_view w) : word(w) {}

  template <typename It, typename Ctx, typename RCtx, typename Attr>
  bool parse(It& first, It const& last, Ctx const& ctx, RCtx& rctx, Attr& attr) const {
    x3::unused_type u;
    if (!keyword_parser(word).parse(first, last, ctx, rctx, u)) return false;
    x3::traits::move_to(std::string(word), attr);
    return true;
  }
};

inline keyword_text_parser kw_text(std::string_view w) { return keyword_text_parser(w); }

}  // namespace aip::grammar::tokens

namespace boost::spirit::x3 {
template <typename Scan>
struct get_info<aip::grammar::tokens::token_parser<Scan>> {
  using result_type = std::string;
  std::string operator()(aip::grammar::tokens::token_parser<Scan> const&) const { return "a token"; }
};
template <>
struct get_info<aip::grammar::tokens::keyword_parser> {
  using result_type = std::string;
  std::string operator()(aip::grammar::tokens::keyword_parser const& p) const {
    return "'" + std::string(p.word) + "'";
  }
};
}  // namespace boost::spirit::x3
