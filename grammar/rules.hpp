// Declares the grammar's entry rule (one top-level declaration) and the parse context.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <type_traits>

#include <boost/spirit/home/x3.hpp>

#include "aip/grammar/ast.hpp"

namespace aip::grammar {

namespace x3 = boost::spirit::x3;

/// What the rules need from their caller: where the text starts (to turn iterators into
/// offsets) and where to report an expectation failure.
struct ParseState {
  const char* start = nullptr;
  /// An expectation failed at `offset`; `expected` names, in words, what should have been there.
  std::function<void(std::uint32_t offset, const std::string& expected)> expected;
  /// A string literal's escape at [begin, end) is invalid.
  std::function<void(std::uint32_t begin, std::uint32_t end)> bad_escape;
  /// A keyword at [begin, end) labels a subtask. The subtask is kept: only its label is wrong.
  std::function<void(std::uint32_t begin, std::uint32_t end, const std::string& keyword)> keyword_label;
};

struct parse_state_tag;

namespace rules {
struct decl_class;
using decl_type = x3::rule<decl_class, ast::Decl>;
BOOST_SPIRIT_DECLARE(decl_type)
}  // namespace rules

using iterator_type = const char*;

/// Layout between tokens: whitespace (tokens::layout) and `#` comments. The parse driver and the
/// rules' instantiation must agree on this type, so it is declared once, here.
inline auto const skipper = x3::char_(" \t\r\n\f\v") | x3::lexeme['#' >> *(x3::char_ - '\n')];
using skipper_type = std::remove_cv_t<decltype(skipper)>;
using phrase_context_type = x3::phrase_parse_context<skipper_type>::type;
using context_type = x3::context<parse_state_tag, std::reference_wrapper<ParseState>, phrase_context_type>;

/// One top-level declaration.
rules::decl_type const& decl();

}  // namespace aip::grammar
