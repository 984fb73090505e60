// Inheritance of characteristics: C3 linearisation on the classic examples and, as a property, on
// random DAGs checked against brute force; inheritance cycles; properties inherited, redefaulted,
// in conflict and retyped.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/model/sema.hpp"
#include "model/analysed.hpp"

namespace aip::model {
namespace {

using diag::DiagId;
using Names = std::vector<std::string>;

using testing::Analysed;

// --- C3 on the classic examples ------------------------------------------------------------------------

TEST(InheritanceC3, PythonMroExampleOne) {
  // "The Python 2.3 Method Resolution Order", first example.
  Analysed a(
      "characteristic O\n"
      "characteristic F : O\ncharacteristic E : O\ncharacteristic D : O\n"
      "characteristic C : D, F\ncharacteristic B : D, E\ncharacteristic A : B, C\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.linearization("A"), (Names{"A", "B", "C", "D", "E", "F", "O", "entity"}));
  EXPECT_EQ(a.linearization("B"), (Names{"B", "D", "E", "O", "entity"}));
  EXPECT_EQ(a.linearization("C"), (Names{"C", "D", "F", "O", "entity"}));
}

TEST(InheritanceC3, PythonMroExampleTwo) {
  // The same, with B's bases swapped: the local precedence order changes the result.
  Analysed a(
      "characteristic O\n"
      "characteristic F : O\ncharacteristic E : O\ncharacteristic D : O\n"
      "characteristic C : D, F\ncharacteristic B : E, D\ncharacteristic A : B, C\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.linearization("A"), (Names{"A", "B", "E", "C", "D", "F", "O", "entity"}));
}

TEST(InheritanceC3, DylanExampleInAnyDeclarationOrder) {
  // The K1, K2, K3, Z example of Barrett et al. (1996), declared most derived first.
  Analysed a(
      "characteristic Z : K1, K2, K3\n"
      "characteristic K3 : D, A\ncharacteristic K2 : D, B, E\ncharacteristic K1 : A, B, C\n"
      "characteristic E : O\ncharacteristic D : O\ncharacteristic C : O\ncharacteristic B : O\n"
      "characteristic A : O\ncharacteristic O\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.linearization("Z"), (Names{"Z", "K1", "K2", "K3", "D", "A", "B", "C", "E", "O", "entity"}));
  EXPECT_EQ(a.linearization("K1"), (Names{"K1", "A", "B", "C", "O", "entity"}));
  EXPECT_EQ(a.linearization("K2"), (Names{"K2", "D", "B", "E", "O", "entity"}));
  EXPECT_EQ(a.linearization("K3"), (Names{"K3", "D", "A", "O", "entity"}));
}

TEST(InheritanceC3, WithoutBasesEverythingIsAnEntity) {
  Analysed a("characteristic lone\nobject o : lone\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.linearization("lone"), (Names{"lone", "entity"}));
  ASSERT_EQ(a.characteristic("lone").bases.size(), 1U);
  EXPECT_EQ(a.characteristic("lone").bases[0]->name, "entity");
  EXPECT_EQ(a.instance_linearization("o"), (Names{"lone", "entity"}));
}

TEST(InheritanceC3, InstancesAreLinearisedLikeCharacteristics) {
  Analysed a(
      "characteristic O\ncharacteristic A : O\ncharacteristic B : O\ncharacteristic C : O\n"
      "characteristic D : O\ncharacteristic E : O\n"
      "characteristic K1 : A, B, C\ncharacteristic K2 : D, B, E\ncharacteristic K3 : D, A\n"
      "object z : K1, K2, K3\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.instance_linearization("z"), (Names{"K1", "K2", "K3", "D", "A", "B", "C", "E", "O", "entity"}));
}

TEST(InheritanceC3, InconsistentOrder) {
  Analysed a(
      "characteristic A\ncharacteristic B\n"
      "characteristic X : A, B\ncharacteristic Y : B, A\n"
      "characteristic Z : X, Y\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_inheritance_order);
  EXPECT_EQ(d.message.substr(0, d.message.find(':')),
            "the characteristics of 'Z' cannot be ordered consistently (C3 linearisation)");
  EXPECT_NE(d.message.find("A, B"), std::string::npos) << d.message;  // the heads that block each other
  EXPECT_EQ(a.where(d.range), "5:1");
  // What analysis can go on with: the characteristic itself and the root.
  EXPECT_EQ(a.linearization("Z"), (Names{"Z", "entity"}));
}

TEST(InheritanceC3, BaseListedBeforeItsOwnHeir) {
  // Python's `class B(object, A)` with A(object): O cannot come both before and after A.
  Analysed a("characteristic O\ncharacteristic A : O\ncharacteristic B : O, A\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_inheritance_order);
  EXPECT_EQ(d.message.find("the characteristics of 'B'"), 0U) << d.message;
}

TEST(InheritanceC3, InconsistentOrderOfAnInstance) {
  Analysed a("characteristic A\ncharacteristic B\ncharacteristic X : A, B\ncharacteristic Y : B, A\nobject o : X, Y\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_inheritance_order);
  EXPECT_EQ(d.message.find("the characteristics of 'o'"), 0U) << d.message;
  EXPECT_EQ(a.text(d.range), "o");
}

TEST(InheritanceC3, DuplicateBase) {
  Analysed a("characteristic A\ncharacteristic B : A, A\nobject o : B, B\n");
  EXPECT_EQ(a.ids(), (Names{"sema_duplicate_base", "sema_duplicate_base"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message, "'A' is listed twice");
  EXPECT_EQ(a.where(a.diags.diagnostics()[0].range), "2:23");
  EXPECT_EQ(a.linearization("B"), (Names{"B", "A", "entity"}));
}

// --- cycles ---------------------------------------------------------------------------------------------

TEST(InheritanceCycle, TwoCharacteristics) {
  Analysed a("characteristic A : B\ncharacteristic B : A\nobject o : A\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_inheritance_cycle);
  EXPECT_EQ(d.message, "characteristic 'A' inherits from itself: A -> B -> A");
  EXPECT_EQ(a.where(d.range), "1:1");
  // Analysis goes on, with the cycle cut: every linearisation is finite and ends at the root.
  EXPECT_EQ(a.linearization("A").back(), "entity");
  EXPECT_EQ(a.linearization("B").back(), "entity");
}

TEST(InheritanceCycle, ItselfAndALongerChain) {
  Analysed a(
      "characteristic S : S\n"
      "characteristic P : Q\ncharacteristic Q : R\ncharacteristic R : P\n"
      "characteristic heir : Q\n");
  EXPECT_EQ(a.ids(), (Names{"sema_inheritance_cycle", "sema_inheritance_cycle"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message, "characteristic 'S' inherits from itself: S -> S");
  EXPECT_EQ(a.diags.diagnostics()[1].message, "characteristic 'P' inherits from itself: P -> Q -> R -> P");
  EXPECT_EQ(a.linearization("S"), (Names{"S", "entity"}));
  EXPECT_EQ(a.linearization("heir").front(), "heir");
}

// --- properties -----------------------------------------------------------------------------------------

TEST(InheritanceProperties, DefaultsComeFromTheMostDerivedDeclaration) {
  Analysed a(
      "characteristic base { p : number = 1  q : string = \"base\" }\n"
      "characteristic mid : base { p = 2 }\n"
      "characteristic leaf : mid { p : number = 3 }\n"
      "object o-base : base\nobject o-mid : mid\nobject o-leaf : leaf\nobject o-given : leaf { p = 4 }\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.value("o-base", "p").quantity.si, 1);
  EXPECT_EQ(a.value("o-mid", "p").quantity.si, 2);
  EXPECT_EQ(a.value("o-leaf", "p").quantity.si, 3);
  EXPECT_EQ(a.value("o-given", "p").quantity.si, 4);
  EXPECT_EQ(a.value("o-leaf", "q").text, "base");
  EXPECT_EQ(a.characteristic("mid").find_property("p")->declared_in->name, "mid");
  EXPECT_EQ(a.characteristic("leaf").find_property("p")->declared_in->name, "leaf");
  EXPECT_EQ(a.characteristic("leaf").find_property("q")->declared_in->name, "base");
  // Each name once, however many declarations it has.
  std::vector<std::string> names;
  for (const Property* p : a.characteristic("leaf").properties) names.push_back(p->name);
  std::sort(names.begin(), names.end());
  EXPECT_EQ(names, (Names{"p", "parent", "parts", "q"}));
}

TEST(InheritanceProperties, RedefaultInADiamond) {
  // bottom, left, right, top: right is the first to declare p.
  Analysed a(
      "characteristic top { p : number = 1 }\n"
      "characteristic left : top\n"
      "characteristic right : top { p = 2 }\n"
      "characteristic bottom : left, right\n"
      "object o : bottom\nobject o-left : left\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.linearization("bottom"), (Names{"bottom", "left", "right", "top", "entity"}));
  EXPECT_EQ(a.value("o", "p").quantity.si, 2);
  EXPECT_EQ(a.value("o-left", "p").quantity.si, 1);
}

TEST(InheritanceProperties, SameTypeFromUnrelatedBases) {
  // Not a conflict; the first in the linearisation gives the default.
  Analysed a(
      "characteristic a { p : number = 1 }\ncharacteristic b { p : number = 2 }\n"
      "characteristic ab : a, b\ncharacteristic ba : b, a\n"
      "object o-ab : ab\nobject o-ba : ba\nobject o-ab2 : a, b\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.value("o-ab", "p").quantity.si, 1);
  EXPECT_EQ(a.value("o-ba", "p").quantity.si, 2);
  EXPECT_EQ(a.value("o-ab2", "p").quantity.si, 1);
}

TEST(InheritanceProperties, RedefaultErrors) {
  Analysed a(
      "characteristic base { p : number = 1 }\n"
      "characteristic wrong-type : base { p = \"x\" }\n"
      "characteristic misspelt : base { pp = 1 }\n"
      "characteristic twice : base { p = 2  p = 3 }\n");
  EXPECT_EQ(a.ids(), (Names{"sema_type_mismatch", "sema_unknown_property_suggest", "sema_duplicate_value"}))
      << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message, "expected a number, found a string");
  EXPECT_EQ(a.diags.diagnostics()[1].message, "'misspelt' has no property 'pp'; did you mean 'p'?");
  EXPECT_EQ(a.where(a.diags.diagnostics()[2].range), "4:38");
  EXPECT_EQ(a.characteristic("twice").find_property("p")->default_value->quantity.si, 2);
}

TEST(InheritanceProperties, ConflictingTypesFromUnrelatedBases) {
  Analysed a(
      "characteristic a { p : number }\n"
      "characteristic b {\n  p : string\n}\n"
      "characteristic ab : a, b\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_property_conflict);
  EXPECT_EQ(d.message, "'ab' inherits property 'p' with two types: number from 'a' and string from 'b'");
  EXPECT_EQ(a.where(d.range), "5:1");
  ASSERT_EQ(d.notes.size(), 2U);
  EXPECT_EQ(d.notes[0].id, DiagId::note_declared_in);
  EXPECT_EQ(d.notes[0].message, "declared in 'a' here");
  EXPECT_EQ(a.text(d.notes[0].range), "p : number");
  EXPECT_EQ(d.notes[1].message, "declared in 'b' here");
  EXPECT_EQ(a.where(d.notes[1].range), "3:3");
  EXPECT_EQ(a.text(d.notes[1].range), "p : string");
}

TEST(InheritanceProperties, ConflictOnlyWhereBasesMeet) {
  // Reported once, at the characteristic that joins the two; its heirs do not repeat it.
  Analysed a(
      "characteristic a { p : number }\ncharacteristic b { p : length }\n"
      "characteristic ab : a, b\ncharacteristic heir : ab\n");
  EXPECT_EQ(a.ids(), Names{"sema_property_conflict"}) << a.messages();
}

TEST(InheritanceProperties, ConflictInAnInstance) {
  // An object that joins the two bases itself meets the same conflict.
  Analysed a("characteristic a { p : number }\ncharacteristic b { p : string }\nobject o : a, b\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_property_conflict);
  EXPECT_EQ(d.notes.size(), 2U);
}

TEST(InheritanceProperties, Retyping) {
  Analysed a(
      "characteristic base { p : number = 1 }\n"
      "characteristic derived : base {\n  p : string = \"one\"\n}\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_property_retyped);
  EXPECT_EQ(d.message, "property 'p' is redeclared as string, but 'base' declares it as number");
  EXPECT_EQ(a.where(d.range), "3:3");
  ASSERT_EQ(d.notes.size(), 1U);
  EXPECT_EQ(d.notes[0].message, "declared in 'base' here");
  EXPECT_EQ(a.where(d.notes[0].range), "1:23");
}

TEST(InheritanceProperties, RestrictionsMustMatchToo) {
  Analysed a(
      "characteristic rack\ncharacteristic slot\n"
      "characteristic base { mount : rack = nil  sizes : set of length }\n"
      "characteristic derived : base { mount : slot = nil  sizes : length }\n");
  EXPECT_EQ(a.ids(), (Names{"sema_property_retyped", "sema_property_retyped"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message, "property 'mount' is redeclared as slot, but 'base' declares it as rack");
  EXPECT_EQ(a.diags.diagnostics()[1].message,
            "property 'sizes' is redeclared as length, but 'base' declares it as set of length");
}

TEST(InheritanceProperties, DuplicateDeclaration) {
  Analysed a("characteristic c { p : number  p : number }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_duplicate_property);
  EXPECT_EQ(d.message, "property 'p' is declared twice in 'c'");
  EXPECT_EQ(a.where(d.range), "1:32");
}

// --- property: C3 on random DAGs -----------------------------------------------------------------------

/// A random inheritance DAG: node i's bases are earlier nodes, in a random order. The last
/// "node" is an object with up to three characteristics.
struct Dag {
  std::vector<std::vector<int>> bases;  ///< of each characteristic, in listed order
  std::vector<int> object;              ///< the object's characteristics
};

Dag random_dag(std::mt19937& rng) {
  Dag g;
  int n = std::uniform_int_distribution<int>(1, 10)(rng);
  for (int i = 0; i < n; ++i) {
    std::vector<int> earlier(static_cast<std::size_t>(i));
    for (int j = 0; j < i; ++j) earlier[static_cast<std::size_t>(j)] = j;
    std::shuffle(earlier.begin(), earlier.end(), rng);
    int k = std::uniform_int_distribution<int>(0, std::min(3, i))(rng);
    g.bases.emplace_back(earlier.begin(), earlier.begin() + k);
  }
  std::vector<int> all(static_cast<std::size_t>(n));
  for (int j = 0; j < n; ++j) all[static_cast<std::size_t>(j)] = j;
  std::shuffle(all.begin(), all.end(), rng);
  int k = std::uniform_int_distribution<int>(1, std::min(3, n))(rng);
  g.object.assign(all.begin(), all.begin() + k);
  return g;
}

std::string name_of(int i) { return "c" + std::to_string(i); }

std::string text_of(const Dag& g, std::mt19937& rng) {
  std::vector<std::size_t> order(g.bases.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);  // declarations in any order
  std::string text;
  auto list = [](const std::vector<int>& cs) {
    std::string out;
    for (std::size_t j = 0; j < cs.size(); ++j) out += (j ? ", " : "") + name_of(cs[j]);
    return out;
  };
  for (std::size_t i : order) {
    text += "characteristic " + name_of(static_cast<int>(i));
    if (!g.bases[i].empty()) text += " : " + list(g.bases[i]);
    text += "\n";
  }
  return text + "object obj : " + list(g.object) + "\n";
}

/// What C3 promises of one linearisation, computed without C3. `self` is -1 for the object.
class C3Oracle {
 public:
  C3Oracle(const Dag& g, const std::map<std::string, Names>& linearizations)
      : g_(g), lin_(linearizations) {}

  /// The written bases of a characteristic (`entity` when there are none), or the object's list.
  [[nodiscard]] Names bases(const std::string& c) const {
    if (c == "entity") return {};
    const std::vector<int>& bs = c == "obj" ? g_.object : g_.bases.at(index(c));
    if (bs.empty()) return {"entity"};
    Names out;
    for (int b : bs) out.push_back(name_of(b));
    return out;
  }

  /// Every characteristic reachable through bases, by brute force, without `c` itself.
  [[nodiscard]] std::set<std::string> ancestors(const std::string& c) const {
    std::set<std::string> out;
    std::vector<std::string> todo{c};
    while (!todo.empty()) {
      std::string x = todo.back();
      todo.pop_back();
      if (x == "entity") continue;
      for (const std::string& b : bases(x))
        if (out.insert(b).second) todo.push_back(b);
    }
    return out;
  }

  /// (a)–(e) for `lin` as the linearisation of `c` ("obj" has itself left out). Returns the first
  /// property violated, or "".
  [[nodiscard]] std::string violation(const std::string& c, const Names& lin) const {
    bool object = c == "obj";
    if (!object && (lin.empty() || lin.front() != c)) return "(a) does not start with itself";
    std::set<std::string> expected = ancestors(c);
    if (!object) expected.insert(c);
    if (std::set<std::string>(lin.begin(), lin.end()) != expected || lin.size() != expected.size())
      return "(b) is not its ancestors, each once";
    if (lin.back() != "entity") return "(b) does not end with entity";
    std::map<std::string, std::size_t> at;
    for (std::size_t i = 0; i < lin.size(); ++i) at[lin[i]] = i;
    for (const std::string& x : lin) {
      if (x == "entity" || (object && x == c)) continue;
      Names bs = bases(x);
      for (const std::string& b : bs)
        if (at.at(b) < at.at(x)) return "(c) " + b + " before its heir " + x;
      for (std::size_t j = 1; j < bs.size(); ++j)
        if (at.at(bs[j - 1]) > at.at(bs[j])) return "(d) the bases of " + x + " out of their listed order";
    }
    if (object) {  // the object's own list keeps its order too
      Names bs = bases(c);
      for (std::size_t j = 1; j < bs.size(); ++j)
        if (at.at(bs[j - 1]) > at.at(bs[j])) return "(d) the object's characteristics out of their listed order";
    }
    for (const std::string& x : expected) {
      if (x == c || x == "entity") continue;
      const Names& sub = lin_.at(x);
      std::size_t pos = 0;
      for (const std::string& y : sub) {
        while (pos < lin.size() && lin[pos] != y) ++pos;
        if (pos == lin.size()) return "(e) the linearisation of " + x + " is not a subsequence";
      }
    }
    return "";
  }

  /// True if some order of `c`'s ancestors satisfies (a)–(e). Only for a few ancestors.
  [[nodiscard]] bool some_order_exists(const std::string& c) const {
    std::set<std::string> anc = ancestors(c);
    anc.erase("entity");
    Names middle(anc.begin(), anc.end());  // sorted: the first permutation
    do {
      Names lin;
      if (c != "obj") lin.push_back(c);
      lin.insert(lin.end(), middle.begin(), middle.end());
      lin.emplace_back("entity");
      if (violation(c, lin).empty()) return true;
    } while (std::next_permutation(middle.begin(), middle.end()));
    return false;
  }

 private:
  [[nodiscard]] std::size_t index(const std::string& c) const { return std::stoul(c.substr(1)); }

  const Dag& g_;
  const std::map<std::string, Names>& lin_;
};

TEST(InheritanceProperty, C3OnRandomDags) {
  std::mt19937 rng(20240611);
  int consistent = 0;
  int inconsistent_checked = 0;
  for (int round = 0; round < 300; ++round) {
    Dag g = random_dag(rng);
    std::string text = text_of(g, rng);
    SCOPED_TRACE(text);
    Analysed a(text);

    std::set<std::string> failed;
    for (const diag::Diagnostic& d : a.diags.diagnostics()) {
      ASSERT_EQ(d.id, DiagId::sema_inheritance_order) << a.messages();
      std::size_t open = d.message.find('\'');
      failed.insert(d.message.substr(open + 1, d.message.find('\'', open + 1) - open - 1));
    }
    std::map<std::string, Names> lin;
    for (std::size_t i = 0; i < g.bases.size(); ++i) lin[name_of(static_cast<int>(i))] = a.linearization(name_of(static_cast<int>(i)));
    lin["obj"] = a.instance_linearization("obj");
    lin["entity"] = {"entity"};
    C3Oracle oracle(g, lin);

    Names all;
    for (std::size_t i = 0; i < g.bases.size(); ++i) all.push_back(name_of(static_cast<int>(i)));
    all.emplace_back("obj");
    for (const std::string& c : all) {
      SCOPED_TRACE(c);
      std::set<std::string> anc = oracle.ancestors(c);
      bool tainted = std::any_of(anc.begin(), anc.end(), [&](const std::string& x) { return failed.count(x) > 0; });
      if (tainted) continue;  // built on a linearisation that is only a stand-in
      if (!failed.count(c)) {
        EXPECT_EQ(oracle.violation(c, lin.at(c)), "");
        ++consistent;
      } else if (anc.size() <= 8) {  // at most 7 besides entity
        EXPECT_FALSE(oracle.some_order_exists(c)) << "C3 refused an order that exists";
        ++inconsistent_checked;
      }
    }
  }
  // The generator exercises both outcomes.
  EXPECT_GT(consistent, 500);
  EXPECT_GT(inconsistent_checked, 50);
}

}  // namespace
}  // namespace aip::model
