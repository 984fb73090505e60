// Properties of the parser on generated input (fixed seeds: a failure names its seed and case):
// well-formed declarations in any layout parse cleanly to the same tree, printing a tree and parsing
// it again is a fixed point, and random or mutated bytes never crash the parser nor slip through.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "grammar/parse_support.hpp"
#include "grammar/print_source.hpp"

namespace aip::grammar {
namespace {

using testing::Parsed;
using testing::without_positions;

/// Random well-formed declarations, as tokens; the layout between tokens is chosen separately.
/// Names never collide with unit names, so a number may be followed by any name.
class DeclGenerator {
 public:
  explicit DeclGenerator(std::uint32_t seed) : rng_(seed) {}

  std::vector<std::string> decl() {
    tokens_.clear();
    switch (pick(7)) {
      case 0: emit("import", string()); break;
      case 1: emit("primitive", name()), params(); break;
      case 2: characteristic(); break;
      case 3: emit("on", name(), name()), params(), blocks(); break;
      case 4: instance(); break;
      case 5: task(); break;
      default: problem(); break;
    }
    return tokens_;
  }

  std::mt19937& rng() { return rng_; }

 private:
  int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
  bool chance(int percent) { return pick(100) < percent; }
  template <typename T>
  const T& one_of(const std::vector<T>& v) { return v[static_cast<std::size_t>(pick(static_cast<int>(v.size())))]; }

  template <typename... Ts>
  void emit(const Ts&... ts) { (tokens_.push_back(ts), ...); }
  /// `n` items (from `min`) made by `item`, separated by `sep` if it is not empty.
  template <typename F>
  void repeat(int min, int max, const char* sep, F item) {
    int n = min + pick(max - min + 1);
    for (int k = 0; k < n; ++k) {
      if (k && *sep) emit(sep);
      item();
    }
  }

  std::string name() {
    static const std::vector<std::string> names = {"attached-p", "power-status", "board-7", "slot_3", "rack", "pcb",
                                                   "x", "removable-object", "größe", "a-b-c", "_hidden", "P2"};
    return one_of(names);
  }
  std::string variable() {
    static const std::vector<std::string> vars = {"Slot?", "P-Obj?", "Distance?", "O?", "x?"};
    return one_of(vars);
  }
  std::string string() {
    static const std::vector<std::string> strings = {"\"plain\"", R"("esc \" \\ \n \t \u{e9} \u{1F600}")",
                                                     "\"ünï ✓ # not a comment\"", "\"\"", "\"APPRO {P?}, 50.0\""};
    return one_of(strings);
  }
  std::string number() {
    static const std::vector<std::string> numbers = {"3", "-2.5", "1e-3", "+4", "0.40", "2.5E+2"};
    return one_of(numbers);
  }
  std::string unit() {
    static const std::vector<std::string> units = {"kg", "g", "m",  "cm", "mm", "km", "N", "kN",
                                                   "rad", "deg", "s", "ms", "min", "h", "Nm"};
    return one_of(units);
  }

  void type() {
    static const std::vector<std::string> types = {"bool", "number", "length", "object", "pcb", "symbol"};
    if (chance(20)) emit("set", "of");
    emit(one_of(types));
  }
  void quantity() {
    emit(number());
    if (chance(60)) emit(unit());
  }
  void scalar() {
    switch (pick(7)) {
      case 0: emit(one_of(std::vector<std::string>{"yes", "no", "true", "false"})); break;
      case 1: emit("nil"); break;
      case 2: quantity(); break;
      case 3: emit(string()); break;
      case 4: emit(variable()); break;
      case 5: emit(one_of(std::vector<std::string>{"on", "off", "object", "agent", "task"})); break;  // keywords as symbols
      default: emit(name()); break;
    }
  }
  void path() {
    switch (pick(3)) {
      case 0: emit(name()); break;
      case 1: emit(variable()); break;
      default: emit("self"); break;
    }
    repeat(1, 3, "", [&] { emit(".", name()); });
  }
  void value() {
    switch (pick(5)) {
      case 0: emit("("), quantity(), emit(","), quantity(), emit(","), quantity(), emit(")"); break;
      case 1: emit("{"), repeat(0, 3, ",", [&] { scalar(); }), emit("}"); break;
      case 2: path(); break;
      default: scalar(); break;
    }
  }
  void condition() {
    if (chance(80)) {
      path();
    } else {
      emit(variable());
    }
    emit(one_of(std::vector<std::string>{"=", "!=", "<", "<=", ">", ">="}));
    value();
    if (chance(20)) emit(one_of(std::vector<std::string>{",", ";"}));
  }
  void conditions() { emit("{"), repeat(0, 3, "", [&] { condition(); }), emit("}"); }
  void blocks() {
    emit("{");
    repeat(0, 3, "", [&] {
      emit(one_of(std::vector<std::string>{"subgoals", "preconditions", "main-effects", "side-effects"}));
      conditions();
    });
    emit("}");
  }
  void params() {
    emit("(");
    repeat(0, 3, ",", [&] {
      emit(variable());
      if (chance(50)) emit(":"), type();
    });
    emit(")");
  }
  void call() {
    emit(name(), "(");
    repeat(0, 3, ",", [&] {
      if (chance(30)) {
        emit(variable(), ":"), type();
      } else {
        value();
      }
    });
    emit(")");
  }
  void can() { emit("can", "{"), repeat(1, 3, ",", [&] { emit(name()); }), emit("}"); }
  void emit_member() {
    emit("emit", name(), name()), params();
    if (chance(50)) {
      emit(string());
    } else {
      emit("{"), repeat(0, 3, "", [&] { emit(string()); }), emit("}");
    }
  }
  void characteristic() {
    emit("characteristic", name());
    if (chance(70)) emit(":"), repeat(1, 3, ",", [&] { emit(name()); });
    if (chance(30)) return;
    emit("{");
    repeat(0, 4, "", [&] {
      switch (pick(4)) {
        case 0: emit("on", name()), params(), blocks(); break;
        case 1: can(); break;
        case 2: emit_member(); break;
        default:
          emit(name(), ":"), type();
          if (chance(50)) emit("="), value();
      }
    });
    emit("}");
  }
  void instance() {
    emit(chance(50) ? "object" : "agent", name(), ":");
    repeat(1, 3, ",", [&] { emit(name()); });
    if (chance(30)) return;
    emit("{");
    repeat(0, 4, "", [&] {
      switch (pick(4)) {
        case 0: can(); break;
        case 1: emit_member(); break;
        default: emit(name(), "="), value();
      }
    });
    emit("}");
  }
  void relation() {
    static const std::vector<std::string> rels = {"<", ">", "=", "m", "mi", "o", "oi", "d", "di", "s", "si", "f", "fi"};
    switch (pick(3)) {
      case 0: emit("["), repeat(0, 3, ",", [&] { emit(one_of(rels)); }), emit("]"); break;
      case 1: emit("("), repeat(0, 3, "", [&] { emit(one_of(rels)); }), emit(")"); break;
      default: emit(one_of(rels)); break;
    }
  }
  void task() {
    emit("task", name()), params(), emit("{");
    repeat(0, 5, "", [&] {
      switch (pick(3)) {
        case 0:
          emit(one_of(std::vector<std::string>{"subgoals", "preconditions", "main-effects", "side-effects"}));
          conditions();
          break;
        case 1: emit(name(), ":"), call(); break;
        default: emit(name()), relation(), emit(name()); break;
      }
    });
    emit("}");
  }
  void problem() {
    emit("problem", name(), "{");
    repeat(0, 4, "", [&] {
      switch (pick(4)) {
        case 0: emit(chance(50) ? "init" : "goal"), conditions(); break;
        case 1: emit("perform"), call(); break;
        case 2: emit("agents", "{"), repeat(0, 2, ",", [&] { emit(name()); }), emit("}"); break;
        default: instance(); break;
      }
    });
    emit("}");
  }

  std::mt19937 rng_;
  std::vector<std::string> tokens_;
};

bool is_unit(const std::string& token) {
  static const std::vector<std::string> units = {"kg", "g", "m",  "cm", "mm", "km", "N", "kN",
                                                 "rad", "deg", "s", "ms", "min", "h", "Nm"};
  return std::find(units.begin(), units.end(), token) != units.end();
}

/// Tokens joined by random layout: spaces, tabs, line breaks, CRLF, comments (with UTF-8); only
/// spaces and tabs before a unit, which stays on its number's line. (Names are never unit names,
/// so a token that is one is a unit.)
std::string lay_out(const std::vector<std::string>& tokens, std::mt19937& rng) {
  static const std::vector<std::string> separators = {" ", "  ", "\t", "\n", "\n    ", "\r\n", " # note ✓ été\n",
                                                      "\n# a whole line\n  "};
  std::uniform_int_distribution<std::size_t> any(0, separators.size() - 1);
  std::uniform_int_distribution<std::size_t> same_line(0, 2);
  std::string out;
  for (std::size_t k = 0; k < tokens.size(); ++k) {
    bool unit_next = k + 1 < tokens.size() && is_unit(tokens[k + 1]);
    out += tokens[k] + separators[unit_next ? same_line(rng) : any(rng)];
  }
  return out;
}

std::string join(const std::vector<std::string>& tokens) {
  std::string out;
  for (const std::string& t : tokens) out += t + " ";
  return out + "\n";
}

TEST(ParseProperty, GeneratedDeclarationsParseTheSameInAnyLayoutAndPrintBack) {
  constexpr std::uint32_t seed = 20240611;
  DeclGenerator gen(seed);
  for (int k = 0; k < 400; ++k) {
    std::string canonical;
    std::string spread;
    int count = 1 + k % 6;
    for (int d = 0; d < count; ++d) {
      std::vector<std::string> tokens = gen.decl();
      canonical += join(tokens);
      spread += lay_out(tokens, gen.rng()) + "\n";
    }
    const std::string label = "seed " + std::to_string(seed) + " case " + std::to_string(k) + ":\n" + canonical;
    Parsed a(canonical);
    ASSERT_EQ(a.messages(), "") << label;
    ASSERT_EQ(a.file.decls.size(), static_cast<std::size_t>(count)) << label;
    ASSERT_EQ(testing::check_invariants(a), "") << label;

    Parsed b(spread);
    ASSERT_EQ(b.messages(), "") << label << "laid out as:\n" << spread;
    ASSERT_EQ(without_positions(a.dump()), without_positions(b.dump())) << label << "laid out as:\n" << spread;

    const std::string printed = testing::print_source(a.file);
    Parsed c(printed);
    ASSERT_EQ(c.messages(), "") << label << "printed as:\n" << printed;
    ASSERT_EQ(without_positions(a.dump()), without_positions(c.dump())) << label << "printed as:\n" << printed;
    ASSERT_EQ(testing::print_source(c.file), printed) << label;
  }
}

// --- robustness: bytes that are not .aip ------------------------------------------------------------

/// Valid texts to mutate: the reference's examples.
const std::vector<std::string>& reference_texts() {
  static const std::vector<std::string> texts = {
      "import \"stdlib/primitives.aip\"\nprimitive push(O? : physical-object, Distance? : length)\n",
      "characteristic removable-object : physical-object {\n  attached-p : bool = yes\n  attached-to : object = nil\n"
      "  depth : length = 0 m\n}\ncharacteristic pcb : replaceable-object, fragile-object\n",
      "object rack-1 : rack { power-status = on  parts = {slot-1, slot-2, slot-3} }\n"
      "object slot-3 : slot { parent-object = rack-1  occupied = yes  coordinates = (0.40 m, 0.10 m, 1.20 m) }\n",
      "on pcb push(Distance?) {\n  subgoals {\n    pcb.attached-p = no   Slot?.occupied = no   "
      "Slot?.parent-object = P-Obj?\n    P-Obj?.power-status = off   pcb.coordinates = Slot?.observation-pt   "
      "pcb.depth = Distance?\n  }\n  main-effects { pcb.attached-to = Slot? }\n  side-effects { pcb.attached-p = yes"
      "   pcb.coordinates = Slot?.coordinates }\n}\n",
      "agent puma-560 : one-arm-robot, vision, force-torque {\n  payload = 2.5 kg   reach = 0.86 m\n"
      "  can { grasp, release, move-to }\n  emit val2 grasp(O?) \"CLOSEI\"\n"
      "  emit val2 move-to(P?) { \"APPRO {P?}, 50.0\" \"MOVES {P?}\" }\n}\n",
      "task replace(Old? : replaceable-object) {\n  preconditions { Old?.attached-to = Slot? }\n"
      "  isolate : isolate(Old?)\n  remove  : remove(Old?)\n  get-new : fetch-new(New? : replaceable-object)\n"
      "  install : install(New?, Slot?)\n  isolate [<, m] remove\n  remove ( < m ) install\n  get-new < install\n}\n",
      "problem replace-board-7 {\n  init { rack-1.power-status = on }\n  goal { board-9.attached-to = slot-3 }\n"
      "  agents { puma-560, crew-novice }\n}\nproblem swap-pump {\n  perform replace(pump-27)\n}\n",
      "import \"esc \\\" \\\\ \\n \\t \\u{00e9}\" # ünï\n"};
  return texts;
}

/// Files to mutate: the reference's examples and every .aip file of the tree (some of them are
/// negative tests: mutations of those are near-misses too).
std::vector<std::string> seed_texts() {
  std::vector<std::string> texts = reference_texts();
  namespace fs = std::filesystem;
  for (const char* dir : {"stdlib", "examples", "tests/cli/aipc"}) {
    fs::path folder = fs::path(AIP_SOURCE_DIR) / dir;
    std::error_code ec;
    if (!fs::is_directory(folder, ec)) continue;
    std::vector<fs::path> files;
    for (const fs::directory_entry& e : fs::directory_iterator(folder, ec))
      if (e.path().extension() == ".aip") files.push_back(e.path());
    std::sort(files.begin(), files.end());  // the same order, hence the same cases, on every machine
    for (const fs::path& f : files) {
      std::ifstream in(f, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      texts.push_back(text.str());
    }
  }
  return texts;
}

/// A random code point other than NUL, as UTF-8.
std::string random_character(std::mt19937& rng) {
  std::uint32_t cp = 0;
  do {
    cp = std::uniform_int_distribution<std::uint32_t>(1, 0x10FFFF)(rng);
    if (std::uniform_int_distribution<int>(0, 3)(rng) != 0) cp &= 0x7FF;  // mostly one or two bytes
  } while (cp == 0 || (cp >= 0xD800 && cp <= 0xDFFF));
  std::string out;
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
  return out;
}

/// Mostly bytes that matter to the grammar, so that mutations make near-misses rather than noise;
/// sometimes any character, rarely a byte that breaks UTF-8 (such text is refused whole).
std::string interesting_piece(std::mt19937& rng) {
  static const std::string alphabet = "{}()[],:;.=<>!?#\"\\ \n\tu-+e0123456789amsgkNo";
  int k = std::uniform_int_distribution<int>(0, 19)(rng);
  if (k == 0) return std::string(1, static_cast<char>(std::uniform_int_distribution<int>(0x80, 0xFF)(rng)));
  if (k < 4) return random_character(rng);
  return std::string(1, alphabet[std::uniform_int_distribution<std::size_t>(0, alphabet.size() - 1)(rng)]);
}

std::string mutate(std::string s, std::mt19937& rng) {
  auto at = [&](std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n)(rng); };
  int edits = 1 + std::uniform_int_distribution<int>(0, 3)(rng);
  for (int e = 0; e < edits; ++e) {
    switch (std::uniform_int_distribution<int>(0, 4)(rng)) {
      case 0:  // delete a few bytes
        if (!s.empty()) {
          std::size_t i = at(s.size() - 1);
          s.erase(i, 1 + at(std::min<std::size_t>(8, s.size() - i - 1)));
        }
        break;
      case 1: s.insert(at(s.size()), interesting_piece(rng)); break;
      case 2:  // swap two bytes
        if (s.size() > 1) std::swap(s[at(s.size() - 1)], s[at(s.size() - 1)]);
        break;
      case 3:  // overwrite a byte
        if (!s.empty()) s.replace(at(s.size() - 1), 1, interesting_piece(rng));
        break;
      default:  // duplicate a chunk elsewhere
        if (!s.empty()) {
          std::size_t i = at(s.size() - 1);
          std::string chunk = s.substr(i, 1 + at(16));
          s.insert(at(s.size()), chunk);
        }
    }
  }
  return s;
}

/// Printable rendering of arbitrary bytes for a failure message.
std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    auto u = static_cast<unsigned char>(c);
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n' || (u >= 0x20 && u < 0x7F)) {
      out += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", u);
      out += buf;
    }
  }
  return out;
}

/// Parses `text` and checks the invariants; if it parsed cleanly, printing it back must too.
void check_any_input(const std::string& text, const std::string& label) {
  Parsed p(text);
  ASSERT_EQ(testing::check_invariants(p), "") << label << escaped(text) << "\n" << p.messages();
  if (p.diags.has_errors()) return;
  const std::string printed = testing::print_source(p.file);
  Parsed again(printed);
  ASSERT_EQ(again.messages(), "") << label << escaped(text) << "\nprinted as:\n" << escaped(printed);
  ASSERT_EQ(without_positions(p.dump()), without_positions(again.dump())) << label << escaped(text);
}

TEST(ParseRobustness, ReferenceTextsParse) {
  for (const std::string& s : reference_texts()) {
    Parsed p(s);
    EXPECT_EQ(p.messages(), "") << s;
  }
}

TEST(ParseRobustness, FilesOfTheTreeKeepTheInvariantsAndPrintBack) {
  for (const std::string& s : seed_texts()) {
    check_any_input(s, "a file of the tree:\n");
    if (HasFatalFailure()) return;
  }
}

TEST(ParseRobustness, MutatedFilesNeverCrashAndNeverSlipThrough) {
  constexpr std::uint32_t seed = 77;
  std::mt19937 rng(seed);
  const std::vector<std::string> seeds = seed_texts();
  int clean = 0;
  for (int k = 0; k < 3000; ++k) {
    std::string text = mutate(seeds[static_cast<std::size_t>(k) % seeds.size()], rng);
    check_any_input(text, "seed " + std::to_string(seed) + " case " + std::to_string(k) + ":\n");
    if (HasFatalFailure()) return;
    clean += Parsed(text).diags.has_errors() ? 0 : 1;
  }
  // The mutations are near-misses: some still parse, most do not.
  EXPECT_GT(clean, 30);
  EXPECT_LT(clean, 2700);
}

TEST(ParseRobustness, RandomTextNeverCrashes) {
  constexpr std::uint32_t seed = 4242;
  std::mt19937 rng(seed);
  for (int k = 0; k < 3000; ++k) {
    std::size_t n = std::uniform_int_distribution<std::size_t>(0, 300)(rng);
    std::string text;
    for (std::size_t i = 0; i < n; ++i) {
      switch (k % 3) {
        case 0: text += static_cast<char>(std::uniform_int_distribution<int>(0, 255)(rng)); break;  // any bytes
        case 1: text += random_character(rng); break;  // any UTF-8
        default: text += interesting_piece(rng); break;
      }
    }
    check_any_input(text, "seed " + std::to_string(seed) + " case " + std::to_string(k) + ":\n");
    if (HasFatalFailure()) return;
  }
}

}  // namespace
}  // namespace aip::grammar
