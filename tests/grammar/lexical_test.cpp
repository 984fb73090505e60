// The lexical level of .aip (docs/language.md, "Lexical structure"): strings and escapes, numbers
// and units, keywords, names, variables, comments, layout and UTF-8.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "aip/grammar/dump.hpp"
#include "aip/grammar/parse.hpp"
#include "grammar/parse_support.hpp"

namespace aip::grammar {
namespace {

using testing::as;
using testing::fig2;
using testing::names_of;
using testing::only;
using testing::params_of;
using testing::Parsed;
using testing::replace_task;
using testing::texts_of;

/// The value of a string literal, parsed as the path of an import.
std::string string_value(const Parsed& p) {
  if (p.file.decls.size() != 1 || !as<ast::Import>(p.file.decls[0])) return "<no import>";
  return as<ast::Import>(p.file.decls[0])->path.value;
}

Parsed import_of(const std::string& literal) { return Parsed("import " + literal + "\n"); }

TEST(Lexical, StringEscapes) {
  struct Case {
    const char* literal;
    const char* value;
  };
  for (const Case& c : std::vector<Case>{
           {R"("a\"b\\c\nd\te\u{00e9}f")", "a\"b\\c\nd\te\xC3\xA9" "f"},
           {R"("\u{41}\u{7FF}\u{20AC}\u{1F600}\u{10FFFF}")", "A\xDF\xBF\xE2\x82\xAC\xF0\x9F\x98\x80\xF4\x8F\xBF\xBF"},
           {R"("\u{e9}\u{0000E9}")", "\xC3\xA9\xC3\xA9"},
           {R"("")", ""},
           {R"("# not a comment")", "# not a comment"},
           {"\"Grüße — ✓ 日本\"", "Grüße — ✓ 日本"},  // UTF-8 kept byte for byte
       }) {
    Parsed p = import_of(c.literal);
    EXPECT_EQ(p.messages(), "") << c.literal;
    EXPECT_EQ(string_value(p), c.value) << c.literal;
  }
}

TEST(Lexical, BadEscapesAreDiagnosedAndTheDeclarationKept) {
  struct Case {
    const char* literal;
    const char* escape;
  };
  for (const Case& c : std::vector<Case>{{R"("a\qb")", R"(\q)"},
                                         {R"("\u{D800}")", R"(\u{D800})"},
                                         {R"("\u{110000}")", R"(\u{110000})"},
                                         {R"("\u{}")", R"(\u{})"},
                                         {R"("\u{12g4}")", R"(\u{12g4})"},
                                         {R"("\u{1234567}")", R"(\u{1234567})"}}) {
    Parsed p = import_of(c.literal);
    ASSERT_EQ(p.diags.diagnostics().size(), 1U) << c.literal << "\n" << p.messages();
    const diag::Diagnostic& d = p.diags.diagnostics()[0];
    EXPECT_EQ(d.id, diag::DiagId::parse_bad_escape) << c.literal;
    EXPECT_EQ(p.text().substr(d.range.begin, d.range.end - d.range.begin), c.escape) << c.literal;
    EXPECT_EQ(d.message, std::string("invalid escape '") + c.escape +
                             "' in a string; the escapes are \\\" \\\\ \\n \\t \\u{XXXX}");
    EXPECT_EQ(p.file.decls.size(), 1U) << c.literal;
  }
}

TEST(Lexical, UnterminatedStringsAreErrors) {
  for (const char* text : {"import \"abc\n", "import \"abc", "import \"abc\\\"\n"}) {
    Parsed p(text);
    EXPECT_EQ(p.messages(), "1:8: this string is not closed: a string ends with '\"' on the line where it starts\n")
        << text;
    EXPECT_TRUE(p.file.decls.empty()) << text;
  }
}

TEST(Lexical, AUnitIsOnItsNumbersLine) {
  Parsed p("object o : c { a = 2.5\tkg  b = 3   m  c = (1 m, 2\tm, 3 mm) }");
  const auto& o = only<ast::Instance>(p);
  std::vector<std::string> values;
  for (const ast::Member& m : o.members) values.push_back(to_source(as<ast::Assignment>(m)->value));
  EXPECT_EQ(values, (std::vector<std::string>{"2.5 kg", "3 m", "(1 m, 2 m, 3 mm)"}));
  // After a line break or a comment, a unit's name is a name: here it starts the next member.
  for (const char* text : {"object o : c { a = 3\n  m = 4 }", "object o : c { a = 3 # three\n  m = 4 }",
                           "object o : c { a = 3\r\n  kg = 4 }", "object o : c { a = 3\f  kg = 4 }"}) {
    Parsed q(text);
    const auto& i = only<ast::Instance>(q);
    ASSERT_EQ(i.members.size(), 2U) << text;
    EXPECT_EQ(to_source(as<ast::Assignment>(i.members[0])->value), "3") << text;
  }
  // A unit on the next line is not taken for one: the author sees where the value ended.
  Parsed split("object o : c { mass = 0.4\n  kg }");
  EXPECT_EQ(split.messages(), "2:6: expected '=' and a value, or ':' and a type, after the property name, found '}'\n");
}

// A name on a number's line that is no unit and cannot start what follows is the unit the author
// meant: the parser keeps it in the quantity for the analyser to report, and the declaration stays
// whole. A name that can start what follows (`x.y`, `depth =`, a comparison) is not a unit.
TEST(Lexical, AnUnknownUnitIsKeptInItsQuantity) {
  Parsed p("object o : c { mass = 0.4 lb  depth = 3 cm  at = (1 m, 2 inch, 3 m) }");
  EXPECT_EQ(p.messages(), "");
  const auto& o = only<ast::Instance>(p);
  ASSERT_EQ(o.members.size(), 3U);
  const auto* mass = as<ast::Quantity>(as<ast::Assignment>(o.members[0])->value);
  ASSERT_TRUE(mass);
  EXPECT_EQ(mass->number, "0.4");
  EXPECT_EQ(mass->unit, "lb");
  EXPECT_EQ(p.span(*mass), "0.4 lb");
  EXPECT_EQ(to_source(as<ast::Assignment>(o.members[2])->value), "(1 m, 2 inch, 3 m)");
  struct Case {
    const char* text;
    const char* quantity;
  };
  for (const Case& c : std::vector<Case>{{"on c p() { subgoals { self.mass < 3 lb } }", "3 lb"},
                                         {"on c p() { subgoals { self.mass < 3 lb # x\n } }", "3 lb"},
                                         {"task t(O?) { a : push(O?, 3 ft) }", "3 ft"},
                                         {"problem q { init { o.mass = 2 lbs } }", "2 lbs"}}) {
    Parsed q(c.text);
    EXPECT_EQ(q.messages(), "") << c.text;
    EXPECT_NE(q.dump().find(c.quantity), std::string::npos) << q.dump();
  }
  Parsed next("on c p() { subgoals { self.mass < 3 x.y = 4  self.n = 3 y != 4  self.n = 3 # n\n  z = 5 } }");
  EXPECT_EQ(next.messages(), "");
  EXPECT_EQ(only<ast::Constraint>(next).blocks[0].conditions.size(), 6U) << next.dump();
}

TEST(Lexical, RelationNamesEndAtLayoutAndSplitFromLabels) {
  Parsed p("task t() { a<b  c [<,m,\tmi\v, mj] d  e(< =)f  g [<\r\n, >] h }");
  const auto& t = only<ast::Task>(p);
  std::vector<std::string> links;
  for (const ast::TaskMember& m : t.members) {
    const auto* l = as<ast::Link>(m);
    ASSERT_TRUE(l);
    std::string text = l->from.name;
    for (const ast::Identifier& r : l->relation.bases) text += " " + r.name;
    links.push_back(text + " " + l->to.name);
  }
  // A misspelt name in a set (`mj`) is the analyser's to report.
  EXPECT_EQ(links, (std::vector<std::string>{"a < b", "c < m mi mj d", "e < = f", "g < > h"}));
}

TEST(Lexical, QuantitiesWithEveryUnit) {
  const std::vector<std::string> units = {"kg", "g", "m", "cm", "mm", "km", "N", "kN",
                                          "rad", "deg", "s", "ms", "min", "h", "Nm"};
  std::string text = "object o : c {";
  for (std::size_t k = 0; k < units.size(); ++k) text += " q" + std::to_string(k) + " = 2.5 " + units[k];
  text += " }";
  Parsed p(text);
  const auto& o = only<ast::Instance>(p);
  ASSERT_EQ(o.members.size(), units.size());
  for (std::size_t k = 0; k < units.size(); ++k) {
    const auto* q = as<ast::Quantity>(as<ast::Assignment>(o.members[k])->value);
    ASSERT_TRUE(q) << units[k];
    EXPECT_EQ(q->number, "2.5");
    EXPECT_EQ(q->unit, units[k]);
    EXPECT_EQ(p.span(*q), "2.5 " + units[k]);
  }
}

TEST(Lexical, Numbers) {
  Parsed p("object o : c { a = 2.5  b = -3  c = 1e-3  d = 2.5E+2  e = 0  f = -0.5 deg  g = 7kN_ }");
  // `7kN_` is not a number: the last value is an error, the others are numbers as written.
  ASSERT_TRUE(p.diags.has_errors());
  Parsed good("object o : c { a = 2.5  b = -3  c = 1e-3  d = 2.5E+2  e = 0  f = -0.5 deg }");
  const auto& o = only<ast::Instance>(good);
  std::vector<std::string> values;
  for (const ast::Member& m : o.members) values.push_back(to_source(as<ast::Assignment>(m)->value));
  EXPECT_EQ(values, (std::vector<std::string>{"2.5", "-3", "1e-3", "2.5E+2", "0", "-0.5 deg"}));
  for (const ast::Member& m : o.members) EXPECT_TRUE(as<ast::Quantity>(as<ast::Assignment>(m)->value));
}

TEST(Lexical, KeywordsAsValuesAndTypesButNotAsNames) {
  Parsed p(
      "characteristic c {\n"
      "  attached-to : object = nil\n"
      "  kind : symbol = agent\n"
      "  mode : symbol = on\n"
      "}\n"
      "object o : c { power-status = on  mode = off  kind = task }\n");
  ASSERT_EQ(p.messages(), "");
  const auto* c = as<ast::Characteristic>(p.file.decls[0]);
  EXPECT_EQ(as<ast::Property>(c->members[0])->type.name.name, "object");
  EXPECT_EQ(to_source(*as<ast::Property>(c->members[1])->default_value), "agent");
  EXPECT_EQ(to_source(*as<ast::Property>(c->members[2])->default_value), "on");
  const auto* o = as<ast::Instance>(p.file.decls[1]);
  EXPECT_EQ(as<ast::Identifier>(as<ast::Assignment>(o->members[0])->value)->name, "on");
  EXPECT_EQ(as<ast::Identifier>(as<ast::Assignment>(o->members[2])->value)->name, "task");

  for (const char* text : {"object on : c", "primitive task()", "characteristic self", "object o : goal",
                           "object o : c { on = 3 }"}) {
    Parsed bad(text);
    EXPECT_TRUE(bad.diags.has_errors()) << text;
  }
  Parsed named("object on : c");
  EXPECT_EQ(named.messages(), "1:8: expected a name, found 'on'\n");
}

TEST(Lexical, NamesWithHyphensDigitsAndUnderscores) {
  Parsed p("object board-7 : a-b-c, _private, rotate-ccw, x1-2-y, Pcb { power-status = a--b }");
  const auto& o = only<ast::Instance>(p);
  EXPECT_EQ(o.name.name, "board-7");
  EXPECT_EQ(names_of(o.characteristics), (std::vector<std::string>{"a-b-c", "_private", "rotate-ccw", "x1-2-y", "Pcb"}));
  EXPECT_EQ(to_source(as<ast::Assignment>(o.members[0])->value), "a--b");
  // A trailing hyphen is not part of a name, and a name cannot start with a digit or a hyphen.
  for (const char* text : {"object a- : c", "object 7up : c", "object -a : c"}) {
    Parsed bad(text);
    EXPECT_TRUE(bad.diags.has_errors()) << text;
  }
}

TEST(Lexical, Variables) {
  Parsed p("primitive p(Slot? : slot, P-Obj?, x?, _v2?)");
  const auto& prim = only<ast::Primitive>(p);
  EXPECT_EQ(params_of(prim.params), (std::vector<std::string>{"Slot : slot", "P-Obj", "x", "_v2"}));
  EXPECT_EQ(p.span(prim.params[1].var), "P-Obj?");
  Parsed spaced("primitive p(Slot ?)");  // the '?' belongs to the name: no space between
  EXPECT_TRUE(spaced.diags.has_errors());
}

TEST(Lexical, CommentsAnywhereAndUtf8) {
  // Fig. 2 with a comment (with UTF-8 in it) after every token: the same tree.
  std::string spaced = fig2;
  spaced.erase(spaced.find('#'), spaced.find('\n') - spaced.find('#'));  // its own comment has spaces
  std::string commented;
  for (char ch : spaced) {
    if (ch == ' ') {
      commented += " # commentaire été ✓\n ";
    } else {
      commented += ch;
    }
  }
  Parsed a(fig2);
  Parsed b(commented);
  ASSERT_EQ(b.messages(), "");
  EXPECT_EQ(testing::without_positions(a.dump()), testing::without_positions(b.dump()));

  Parsed only_comments("# nothing but comments — ünïcödé\n   # and more\n\n#last line without newline");
  EXPECT_EQ(only_comments.messages(), "");
  EXPECT_TRUE(only_comments.file.decls.empty());
  Parsed empty("");
  EXPECT_EQ(empty.messages(), "");
  EXPECT_TRUE(empty.file.decls.empty());
  Parsed trailing("primitive p() # no newline at the end");
  EXPECT_EQ(trailing.messages(), "");
  EXPECT_EQ(trailing.file.decls.size(), 1U);
}

TEST(Lexical, TextThatIsNotUtf8IsRefusedWhole) {
  for (const char* text : {"primitive p()\n# caf\xE9 in Latin-1\nprimitive q()\n", "import \"\xC0\xAF\"",
                           "primitive p\xED\xA0\x80()", "primitive p()\xF0\x9F\x98"}) {
    Parsed p(text);
    ASSERT_EQ(p.diags.diagnostics().size(), 1U) << text;
    EXPECT_EQ(p.diags.diagnostics()[0].id, diag::DiagId::not_utf8) << text;
    EXPECT_TRUE(p.file.decls.empty()) << text;
  }
  Parsed p("primitive p()\n# caf\xE9\n");
  EXPECT_EQ(p.messages(), "2:6: invalid UTF-8 (byte 0xe9): .aip source must be UTF-8\n");
}

TEST(Lexical, LayoutIsFree) {
  Parsed a(replace_task);
  std::string flat = replace_task;
  for (std::size_t i = flat.find('#'); i != std::string::npos; i = flat.find('#', i)) {
    flat.erase(i, flat.find('\n', i) - i);  // drop the comments, then all the line breaks
  }
  for (char& ch : flat)
    if (ch == '\n') ch = ' ';
  Parsed b(flat);
  ASSERT_EQ(b.messages(), "");
  EXPECT_EQ(testing::without_positions(a.dump()), testing::without_positions(b.dump()));
  Parsed tabs("primitive\tp\r\n(\fA?\v:\tt\r\n)\r\n");
  EXPECT_EQ(tabs.messages(), "");
}

}  // namespace
}  // namespace aip::grammar
