// Reading s-expressions: a hand-written scanner over the text, a stack of open lists.
#include "aip/pddl/sexpr.hpp"

#include <cctype>

namespace aip::pddl {

namespace {

bool is_delimiter(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0 || c == '(' || c == ')' || c == ';'; }

}  // namespace

std::vector<Sexpr> read_sexprs(const diag::SourceManager& sources, diag::FileId file, diag::DiagnosticEngine& diags) {
  const std::string& text = sources.file(file).text();
  std::vector<Sexpr> stack(1);  // stack[0] collects the top level
  stack[0].kind = Sexpr::Kind::list;
  const auto n = static_cast<std::uint32_t>(text.size());
  std::uint32_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (std::isspace(static_cast<unsigned char>(c)) != 0) {
      ++i;
    } else if (c == ';') {
      while (i < n && text[i] != '\n') ++i;
    } else if (c == '(') {
      Sexpr list;
      list.kind = Sexpr::Kind::list;
      list.where = {file, i, i + 1};
      stack.push_back(std::move(list));
      ++i;
    } else if (c == ')') {
      if (stack.size() == 1) {
        diags.report(diag::DiagId::pddl_unexpected_close, {file, i, i + 1});
        return {};
      }
      Sexpr done = std::move(stack.back());
      stack.pop_back();
      done.where.end = i + 1;
      stack.back().items.push_back(std::move(done));
      ++i;
    } else {
      const std::uint32_t start = i;
      while (i < n && !is_delimiter(text[i])) ++i;
      Sexpr atom;
      atom.where = {file, start, i};
      atom.text.reserve(i - start);
      for (std::uint32_t k = start; k < i; ++k) {
        atom.text.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(text[k]))));
      }
      stack.back().items.push_back(std::move(atom));
    }
  }
  if (stack.size() > 1) {
    // The innermost open list is where a ')' is most likely missing.
    const diag::SourceRange open = stack.back().where;
    diags.report(diag::DiagId::pddl_unclosed, {file, open.begin, open.begin + 1});
    return {};
  }
  return std::move(stack[0].items);
}

std::string describe(const Sexpr& e) {
  if (e.is_atom()) return "'" + e.text + "'";
  if (e.items.empty()) return "'()'";
  if (e.items.front().is_atom()) return "'(" + e.items.front().text + " …)'";
  return "a list";
}

}  // namespace aip::pddl
