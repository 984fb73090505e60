// What the grammar tests and the parser fuzzer share: a text parsed in memory with its sources
// and diagnostics, typed access into AST variants, and the invariants every parse must keep.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <boost/variant/get.hpp>

#include "aip/diag/diagnostic.hpp"
#include "aip/grammar/dump.hpp"
#include "aip/grammar/parse.hpp"

namespace aip::grammar::testing {

/// One text parsed: its sources, its diagnostics and its AST, kept together so that spans and
/// diagnostics can be read back against the text.
struct Parsed {
  diag::SourceManager sources;
  diag::DiagnosticEngine diags;
  diag::FileId id;
  ast::File file;

  explicit Parsed(std::string text, std::string path = "test.aip")
      : id(sources.add(std::move(path), std::move(text))), file(parse_file(sources, id, diags)) {}

  [[nodiscard]] const std::string& text() const { return sources.file(id).text(); }
  /// The text a node was parsed from.
  [[nodiscard]] std::string_view span(const ast::Located& n) const {
    return std::string_view(text()).substr(n.begin, n.end - n.begin);
  }
  /// `line:col: message` (`-:` without a position), one diagnostic a line: what a failing
  /// expectation prints.
  [[nodiscard]] std::string messages() const {
    std::string out;
    for (const diag::Diagnostic& d : diags.diagnostics()) {
      if (!d.range.valid()) {
        out += "-: " + d.message + "\n";
        continue;
      }
      diag::LineCol p = sources.position(d.range);
      out += std::to_string(p.line) + ":" + std::to_string(p.column) + ": " + d.message + "\n";
    }
    return out;
  }
  [[nodiscard]] std::string dump() const { return dump_ast(file, sources.file(id)); }
};

/// The alternative T of an AST variant, or null if the variant holds another kind of node.
template <typename T, typename Variant>
const T* as(const Variant& v) {
  return boost::get<T>(&v.get());
}

/// The span of whatever node a variant holds.
template <typename Variant>
ast::Located located(const Variant& v) {
  return boost::apply_visitor([](const auto& node) { return static_cast<const ast::Located&>(node); }, v.get());
}

/// The paper's Fig. 2, exactly as docs/language.md writes it.
inline constexpr const char* fig2 =
    "on pcb push(Distance?) {                         # the paper's Fig. 2\n"
    "  subgoals {\n"
    "    pcb.attached-p = no   Slot?.occupied = no   Slot?.parent-object = P-Obj?\n"
    "    P-Obj?.power-status = off   pcb.coordinates = Slot?.observation-pt   pcb.depth = Distance?\n"
    "  }\n"
    "  main-effects { pcb.attached-to = Slot? }\n"
    "  side-effects { pcb.attached-p = yes   pcb.coordinates = Slot?.coordinates }\n"
    "}\n";

/// The task `replace` of docs/language.md, section `task`.
inline constexpr const char* replace_task =
    "task replace(Old? : replaceable-object) {\n"
    "  preconditions { Old?.attached-to = Slot? }     # binds Slot? when the task is instantiated\n"
    "  isolate : isolate(Old?)\n"
    "  remove  : remove(Old?)\n"
    "  discard : discard(Old?)\n"
    "  get-new : fetch-new(New? : replaceable-object)\n"
    "  install : install(New?, Slot?)\n"
    "  isolate [<, m] remove\n"
    "  remove [<, m] discard\n"
    "  remove [<, m] install\n"
    "  get-new [<, m] install                         # unrelated to remove: it may run in parallel\n"
    "}\n";

/// A condition as written: `lhs op rhs`.
inline std::string text_of(const ast::Condition& c) { return to_source(c.lhs) + " " + c.op + " " + to_source(c.rhs); }

inline std::vector<std::string> texts_of(const std::vector<ast::Condition>& cs) {
  std::vector<std::string> out;
  for (const ast::Condition& c : cs) out.push_back(text_of(c));
  return out;
}

inline std::vector<std::string> names_of(const std::vector<ast::Identifier>& is) {
  std::vector<std::string> out;
  for (const ast::Identifier& i : is) out.push_back(i.name);
  return out;
}

/// Parameters as `NAME` or `NAME : TYPE` (the variable's name is stored without its '?').
inline std::vector<std::string> params_of(const std::vector<ast::Param>& ps) {
  std::vector<std::string> out;
  for (const ast::Param& p : ps) out.push_back(p.var.name + (p.type ? " : " + to_source(*p.type) : ""));
  return out;
}

/// The one declaration of a text that must parse cleanly, as node kind T; throws (which fails
/// the test that asked) with the diagnostics or the dump if it is not that.
template <typename T>
const T& only(const Parsed& p) {
  if (p.diags.has_errors()) throw std::logic_error("unexpected diagnostics:\n" + p.messages());
  const T* node = p.file.decls.size() == 1 ? as<T>(p.file.decls[0]) : nullptr;
  if (node == nullptr) throw std::logic_error("not one declaration of the expected kind:\n" + p.dump());
  return *node;
}

/// A dump without its `@line:col` suffixes: equal for the same tree written with another layout.
inline std::string without_positions(std::string_view dump) {
  std::string out;
  while (!dump.empty()) {
    std::size_t eol = dump.find('\n');
    std::string_view line = dump.substr(0, eol);
    std::size_t at = line.rfind(" @");
    out.append(line.substr(0, at)) += '\n';
    dump.remove_prefix(eol == std::string_view::npos ? dump.size() : eol + 1);
  }
  return out;
}

/// True if `s` holds only whitespace and `#` comments.
inline bool is_layout(std::string_view s) {
  for (std::size_t i = 0; i < s.size(); ++i) {
    char c = s[i];
    if (c == '#') {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c != ' ' && c != '\t' && c != '\r' && c != '\n' && c != '\f' && c != '\v') {
      return false;
    }
  }
  return true;
}

/// Checks what must hold after any parse of `text` (file `id`), of any bytes: diagnostics are
/// syntax errors with ranges inside the file (text that is not UTF-8 gets one and nothing else); declarations are in order, inside the file, without
/// overlap; a parse without errors accounted for every byte that is not layout; and an "expected"
/// message names what was expected in words, not by a parser's type. Returns what is violated, or "".
inline std::string check_invariants(std::string_view text, diag::FileId id, const diag::DiagnosticEngine& diags,
                                    const ast::File& file) {
  const auto size = static_cast<std::uint32_t>(text.size());
  for (const diag::Diagnostic& d : diags.diagnostics()) {
    if (d.severity != diag::Severity::error) return "a diagnostic that is not an error: " + d.message;
    if (d.id != diag::DiagId::parse_expected && d.id != diag::DiagId::parse_expected_declaration &&
        d.id != diag::DiagId::parse_bad_escape && d.id != diag::DiagId::parse_unterminated_string &&
        d.id != diag::DiagId::parse_keyword_label && d.id != diag::DiagId::too_many_errors &&
        d.id != diag::DiagId::not_utf8)
      return "a diagnostic that is not a syntax error: " + d.message;
    if (d.id == diag::DiagId::not_utf8 && (diags.diagnostics().size() != 1 || !file.decls.empty()))
      return "a file that is not UTF-8 is refused whole, with one error";
    if (d.id == diag::DiagId::too_many_errors) continue;
    if (d.id == diag::DiagId::parse_expected) {  // what was expected is said in words, never by X3's names
      std::string expected = d.message.substr(0, d.message.rfind(", found "));
      for (const char* internal : {"a token", "boost", "spirit", "unused"})
        if (expected.find(internal) != std::string::npos) return "an expectation named by the grammar: " + d.message;
    }
    // "found the end of the file" points at the one byte past the end.
    bool at_end = d.range.begin == size && d.range.end == size + 1;
    if (d.range.file != id || d.range.begin > d.range.end || (d.range.end > size && !at_end))
      return "a diagnostic range outside the file: " + d.message;
  }
  std::uint32_t covered = 0;
  bool skipped = false;
  for (const ast::Decl& d : file.decls) {
    ast::Located at = located(d);
    if (at.begin > at.end || at.end > size) return "a declaration span outside the file";
    if (at.begin < covered) return "declarations overlap or are out of order";
    skipped = skipped || !is_layout(text.substr(covered, at.begin - covered));
    covered = at.end;
  }
  skipped = skipped || !is_layout(text.substr(covered));
  if (skipped && !diags.has_errors()) return "text was skipped without an error";
  return "";
}

inline std::string check_invariants(const Parsed& p) { return check_invariants(p.text(), p.id, p.diags, p.file); }

}  // namespace aip::grammar::testing
