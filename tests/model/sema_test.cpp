// Semantic analysis against docs/language.md: names, values and units, functional constraints,
// tasks and their closed networks, problems and modules, each on small texts held in memory
// (modules on files written to a fresh temporary folder).
#include <gtest/gtest.h>
#include <pthread.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/model/sema.hpp"
#include "aip/temporal/relation.hpp"
#include "model/analysed.hpp"

namespace aip::model {
namespace {

namespace fs = std::filesystem;
using diag::DiagId;

using testing::Analysed;

using Ids = std::vector<std::string>;

// --- names -------------------------------------------------------------------------------------------

TEST(SemaNames, UseBeforeDeclaration) {
  Analysed a(
      "object board-7 : pcb { attached-to = slot-3 }\n"
      "characteristic pcb : physical-object { attached-to : slot = nil }\n"
      "object slot-3 : slot\n"
      "characteristic slot : physical-object\n"
      "characteristic physical-object { mass : mass = 1 kg }\n");
  EXPECT_EQ(a.messages(), "");
  const Instance& board = a.instance("board-7");
  EXPECT_EQ(board.values.at("attached-to").object, a.model.instance("slot-3"));
  EXPECT_EQ(board.values.at("mass").quantity.si, 1.0);
  EXPECT_TRUE(board.has(a.model.characteristic("physical-object")));
}

TEST(SemaNames, TaskUsedBeforeItsDeclaration) {
  // A name may be used before it is declared: also a task called by an earlier task.
  Analysed a(
      "primitive grasp(O? : thing)\n"
      "characteristic thing\n"
      "task outer(A? : thing) { s : inner(A?) }\n"
      "task inner(B? : thing) { g : grasp(B?) }\n");
  EXPECT_EQ(a.messages(), "");
  ASSERT_EQ(a.task("outer").subtasks.size(), 1U);
  EXPECT_EQ(a.task("outer").subtasks[0].task, a.model.task("inner"));
}

TEST(SemaNames, RedefinitionPointsAtTheFirstDefinition) {
  Analysed a(
      "characteristic widget\n"
      "object box : widget\n"
      "characteristic widget { size : length }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_redefinition);
  EXPECT_EQ(d.message, "redefinition of 'widget'");
  EXPECT_EQ(a.where(d.range), "3:16");
  EXPECT_EQ(a.text(d.range), "widget");
  ASSERT_EQ(d.notes.size(), 1U);
  EXPECT_EQ(d.notes[0].id, DiagId::note_previous_definition);
  EXPECT_EQ(a.where(d.notes[0].range), "1:16");
  EXPECT_EQ(a.text(d.notes[0].range), "widget");
  // The first definition stands.
  EXPECT_TRUE(a.model.characteristic("widget")->own_properties.empty());
}

TEST(SemaNames, OneNamespaceForEveryKindOfDeclaration) {
  Analysed a(
      "primitive grasp(O?)\n"
      "characteristic c\n"
      "task grasp() { }\n"
      "object c : c\n"
      "problem p { object p : c  goal { } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_redefinition", "sema_redefinition", "sema_redefinition"})) << a.messages();
  for (const diag::Diagnostic& d : a.diags.diagnostics()) {
    ASSERT_EQ(d.notes.size(), 1U);
    EXPECT_EQ(a.text(d.range), a.text(d.notes[0].range));
  }
}

TEST(SemaNames, RedefiningTheBuiltInRoot) {
  // `entity` is built in: there is no earlier text for a note to show.
  Analysed a("characteristic entity { p : number }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_redefinition);
  for (const diag::Note& n : d.notes) EXPECT_TRUE(n.range.valid()) << n.message;
}

TEST(SemaNames, RetypingABuiltInPropertyHasNoBogusNote) {
  Analysed a("characteristic c { parent : number }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_property_retyped);
  EXPECT_EQ(d.message, "property 'parent' is redeclared as number, but 'entity' declares it as object");
  for (const diag::Note& n : d.notes) EXPECT_TRUE(n.range.valid()) << n.message;
}

TEST(SemaNames, UnknownCharacteristicIsSuggested) {
  Analysed a("characteristic physical-object\nobject o : physical-objet\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_unknown_characteristic_suggest);
  EXPECT_EQ(d.message, "unknown characteristic 'physical-objet'; did you mean 'physical-object'?");
  EXPECT_EQ(a.text(d.range), "physical-objet");
}

TEST(SemaNames, ObjectIsNotACharacteristic) {
  Analysed a("characteristic c\nobject o : c\nobject p : o\ncharacteristic d : o\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_not_a_characteristic", "sema_not_a_characteristic"})) << a.messages();
  ASSERT_EQ(a.diags.diagnostics().size(), 2U);
  EXPECT_EQ(a.diags.diagnostics()[0].message, "'o' is an object, not a characteristic");
  // The same mistake in a characteristic's bases reads the same.
  EXPECT_EQ(a.diags.diagnostics()[1].message, "'o' is an object, not a characteristic");
}

TEST(SemaNames, DuplicateParameter) {
  Analysed a("primitive push(O?, O?)\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_duplicate_param);
  EXPECT_EQ(d.message, "parameter 'O?' is listed twice");
  EXPECT_EQ(a.where(d.range), "1:20");
}

TEST(SemaNames, PatientIsTheFirstParameterTypedByACharacteristic) {
  Analysed a(
      "characteristic location\ncharacteristic physical-object\n"
      "primitive carry-to(O? : physical-object, Place? : location)\n"
      "primitive wait(T? : time, O? : object, P? : physical-object)\n"
      "primitive nothing(X?, N? : number)\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.model.primitive("carry-to")->patient, 0);
  EXPECT_EQ(a.model.primitive("wait")->patient, 2);  // `object` restricts to no characteristic
  EXPECT_EQ(a.model.primitive("nothing")->patient, -1);
}

TEST(SemaNames, UnknownTypeIsSuggested) {
  Analysed a("characteristic c { m : mas  n : frobnicate }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_unknown_type_suggest", "sema_unknown_type"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message, "unknown type 'mas'; did you mean 'mass'?");
}

TEST(SemaNames, TypeNamesAreSingular) {
  // docs/language.md: "a set of objects" is prose; the type is `set of object`.
  Analysed a("characteristic c { xs : set of objects  ys : set of lengths  zs : set of object }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_unknown_type_suggest", "sema_unknown_type_suggest"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message, "unknown type 'objects'; did you mean 'object'?");
  EXPECT_EQ(a.diags.diagnostics()[1].message, "unknown type 'lengths'; did you mean 'length'?");
}

// --- values and units --------------------------------------------------------------------------------

constexpr const char* thing =
    "characteristic rack\n"
    "characteristic thing {\n"
    "  flag : bool = yes\n"
    "  count : number = 3\n"
    "  mass : mass = 2 kg\n"
    "  depth : length\n"
    "  force : force\n"
    "  angle : angle\n"
    "  time : time\n"
    "  torque : torque\n"
    "  label : string = \"none\"\n"
    "  status : symbol = off\n"
    "  where : position\n"
    "  other : object = nil\n"
    "  mount : rack = nil\n"
    "  tags : set of symbol = {}\n"
    "  sizes : set of length\n"
    "}\n"
    "object rack-1 : rack\n";

TEST(SemaValues, DefaultsAndOverrides) {
  Analysed a(std::string(thing) +
             "object plain : thing\n"
             "object given : thing { count = 4  status = on  mount = rack-1  tags = {a, b}  depth = 16 cm }\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_TRUE(a.value("plain", "flag").boolean);
  EXPECT_EQ(a.value("plain", "count").quantity, (Quantity{3, Dimension::none}));
  EXPECT_EQ(a.value("plain", "mass").quantity, (Quantity{2, Dimension::mass}));
  EXPECT_EQ(a.value("plain", "label").text, "none");
  EXPECT_EQ(a.value("plain", "status").kind, Value::Kind::symbol);
  EXPECT_EQ(a.value("plain", "status").text, "off");
  EXPECT_EQ(a.value("plain", "mount").kind, Value::Kind::nil);
  EXPECT_EQ(a.value("plain", "tags").kind, Value::Kind::set);
  EXPECT_EQ(a.value("plain", "depth").kind, Value::Kind::unknown);  // no default, no value
  EXPECT_EQ(a.value("plain", "parts").kind, Value::Kind::set);      // every object has parts and parent
  EXPECT_EQ(a.value("plain", "parent").kind, Value::Kind::nil);

  EXPECT_EQ(a.value("given", "count").quantity.si, 4);
  EXPECT_EQ(a.value("given", "status").text, "on");
  EXPECT_EQ(a.value("given", "mount").object, a.model.instance("rack-1"));
  ASSERT_EQ(a.value("given", "tags").items.size(), 2U);
  EXPECT_EQ(a.value("given", "tags").items[1].text, "b");
  EXPECT_DOUBLE_EQ(a.value("given", "depth").quantity.si, 0.16);
  EXPECT_TRUE(a.value("given", "flag").boolean);  // what is not given keeps its default
}

TEST(SemaValues, UnitsAreConvertedToSi) {
  Analysed a(std::string(thing) +
             "object o : thing { mass = 2.5 kg  depth = 5 cm  angle = 90 deg  time = 1 min  force = 2 kN\n"
             "  torque = 3 Nm  where = (40 cm, 1 m, 1200 mm)  sizes = {1 km, 250 mm} }\n"
             "object p : thing { mass = 400 g  angle = -2 rad  time = 20 ms  depth = 3e-1 m  where = (-3e-1 m, 0 m, 0 m) }\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.value("o", "mass").quantity, (Quantity{2.5, Dimension::mass}));
  EXPECT_DOUBLE_EQ(a.value("o", "depth").quantity.si, 0.05);
  EXPECT_EQ(a.value("o", "depth").quantity.dimension, Dimension::length);
  EXPECT_DOUBLE_EQ(a.value("o", "angle").quantity.si, std::numbers::pi / 2);
  EXPECT_EQ(a.value("o", "angle").quantity.dimension, Dimension::angle);
  EXPECT_DOUBLE_EQ(a.value("o", "time").quantity.si, 60);
  EXPECT_DOUBLE_EQ(a.value("o", "force").quantity.si, 2000);
  EXPECT_DOUBLE_EQ(a.value("o", "torque").quantity.si, 3);
  const Value& where = a.value("o", "where");
  ASSERT_EQ(where.kind, Value::Kind::position);
  ASSERT_EQ(where.position.size(), 3U);
  EXPECT_DOUBLE_EQ(where.position[0].si, 0.4);
  EXPECT_DOUBLE_EQ(where.position[1].si, 1.0);
  EXPECT_DOUBLE_EQ(where.position[2].si, 1.2);
  ASSERT_EQ(a.value("o", "sizes").items.size(), 2U);
  EXPECT_DOUBLE_EQ(a.value("o", "sizes").items[0].quantity.si, 1000);
  EXPECT_DOUBLE_EQ(a.value("o", "sizes").items[1].quantity.si, 0.25);
  EXPECT_DOUBLE_EQ(a.value("p", "mass").quantity.si, 0.4);
  EXPECT_DOUBLE_EQ(a.value("p", "angle").quantity.si, -2);  // signed: a turn either way
  EXPECT_DOUBLE_EQ(a.value("p", "time").quantity.si, 0.02);
  EXPECT_DOUBLE_EQ(a.value("p", "depth").quantity.si, 0.3);
  // A signed exponent and a negative coordinate; a negative depth is an error (ImpossibleNumbers).
  EXPECT_DOUBLE_EQ(a.value("p", "where").position[0].si, -0.3);
}

TEST(SemaValues, UnknownPropertyIsSuggested) {
  Analysed a(std::string(thing) + "object o : thing { mas = 1 kg  colour = red }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_unknown_property_suggest", "sema_unknown_property"})) << a.messages();
  const diag::Diagnostic& d = a.diags.diagnostics()[0];
  EXPECT_EQ(d.message, "'o' has no property 'mas'; did you mean 'mass'?");
  EXPECT_EQ(a.text(d.range), "mas");
  EXPECT_EQ(a.diags.diagnostics()[1].message, "'o' has no property 'colour'");
}

TEST(SemaValues, DuplicateValue) {
  Analysed a(std::string(thing) + "object o : thing { count = 1  count = 2 }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_duplicate_value);
  EXPECT_EQ(d.message, "'count' is given a value twice");
  EXPECT_EQ(a.where(d.range), "20:31");
  EXPECT_EQ(a.value("o", "count").quantity.si, 1);  // the first value stands
}

struct Mismatch {
  const char* property;
  const char* value;    ///< as written
  const char* message;  ///< the expected message
  const char* caret;    ///< the text the diagnostic points at
};

TEST(SemaValues, TypeMismatchForEveryType) {
  const Mismatch cases[] = {
      {"flag", "3", "expected a bool, found the number 3", "3"},
      {"flag", "on", "expected a bool, found 'on'", "on"},
      {"flag", "nil", "expected a bool, found nil", "nil"},
      {"count", "yes", "expected a number, found 'yes'", "yes"},
      {"count", "2 kg", "expected a number, found '2 kg'", "2 kg"},
      {"mass", "2 m", "expected a mass, found '2 m'", "2 m"},
      {"mass", "2", "expected a mass, found the number 2", "2"},
      {"depth", "1 kg", "expected a length, found '1 kg'", "1 kg"},
      {"force", "1 m", "expected a force, found '1 m'", "1 m"},
      {"angle", "1 s", "expected an angle, found '1 s'", "1 s"},
      {"time", "90 deg", "expected a time, found '90 deg'", "90 deg"},
      {"torque", "1 N", "expected a torque, found '1 N'", "1 N"},
      {"label", "hello", "expected a string, found 'hello'", "hello"},
      {"label", "4", "expected a string, found the number 4", "4"},
      {"status", "\"on\"", "expected a symbol, found a string", "\"on\""},
      {"status", "1", "expected a symbol, found the number 1", "1"},
      {"where", "1 m", "expected a position, found '1 m'", "1 m"},
      {"where", "(1 m, 2 m, 3 kg)", "expected a length, found '3 kg'", "3 kg"},
      {"where", "(1, 2 m, 3 m)", "expected a length, found the number 1", "1"},
      {"other", "5", "expected an object, found the number 5", "5"},
      {"other", "{rack-1}", "expected an object, found a set", "{rack-1}"},
      {"mount", "yes", "expected a rack, found 'yes'", "yes"},
      {"tags", "on", "expected a set of symbol, found 'on'", "on"},
      {"tags", "nil", "expected a set of symbol, found nil", "nil"},
      {"sizes", "{1 m, 2 kg}", "expected a length, found '2 kg'", "2 kg"},
  };
  for (const Mismatch& m : cases) {
    std::string line = std::string("object o : thing { ") + m.property + " = " + m.value + " }\n";
    SCOPED_TRACE(line);
    Analysed a(thing + line);
    const diag::Diagnostic& d = a.only();
    EXPECT_EQ(d.id, DiagId::sema_type_mismatch);
    EXPECT_EQ(d.message, m.message);
    EXPECT_EQ(a.where(d.range).substr(0, 3), "20:");  // on the object's line
    std::string_view caret = a.text(d.range);
    if (std::string_view(m.caret).find_first_not_of("0123456789") == std::string_view::npos) {
      caret = caret.substr(0, caret.find_last_not_of(' ') + 1);  // see PlainNumberIsPointedAtExactly
    }
    EXPECT_EQ(caret, m.caret);
  }
}

TEST(SemaValues, PlainNumberIsPointedAtExactly) {
  // The caret covers the number, not the blank after it.
  Analysed a(std::string(thing) + "object o : thing { flag = 3 }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(a.text(d.range), "3");
}

TEST(SemaValues, CaretStopsBeforeAComment) {
  Analysed a(std::string(thing) + "object o : thing { count = yes   # \"quoted\" in a comment\n  flag = 2 }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_type_mismatch", "sema_type_mismatch"})) << a.messages();
  EXPECT_EQ(a.text(a.diags.diagnostics()[0].range), "yes");
  EXPECT_EQ(a.text(a.diags.diagnostics()[1].range), "2");
}

TEST(SemaValues, ReferenceRestrictedToACharacteristic) {
  // `mount : rack` holds a rack or nil; another object is a type error.
  Analysed a(std::string(thing) + "object not-a-rack : thing\nobject o : thing { mount = not-a-rack }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_type_mismatch);
  EXPECT_EQ(a.text(d.range), "not-a-rack");
}

TEST(SemaValues, ReferenceToAnUnknownObject) {
  Analysed a(std::string(thing) + "object o : thing { other = rack-2  mount = nobody }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_unknown_name_suggest", "sema_unknown_name"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message, "unknown name 'rack-2'; did you mean 'rack-1'?");
}

TEST(SemaValues, NilIsTheEmptyReference) {
  Analysed a(std::string(thing) + "object o : thing { other = nil  mount = nil }\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.value("o", "mount").kind, Value::Kind::nil);
}

TEST(SemaValues, VariableIsNotAValue) {
  Analysed a(std::string(thing) + "object o : thing { count = N? }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_variable_not_allowed);
  EXPECT_EQ(d.message, "a variable cannot be the value of a property: 'N?'");
}

TEST(SemaValues, DeclarationsNotAllowedInAnInstance) {
  Analysed a(std::string(thing) + "object o : thing { extra : number  on grasp() { } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_member_not_allowed", "sema_member_not_allowed"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message,
            "a property declaration is not allowed in an object or agent (declare it in a characteristic)");
}

TEST(SemaValues, PartsAndParentAgree) {
  // docs/language.md: "sema checks that parts and parents agree".
  Analysed a(
      "characteristic c\n"
      "object whole : c { parts = {piece} }\n"
      "object other : c\n"
      "object piece : c { parent = other }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_parts_parent_mismatch);
  EXPECT_EQ(d.severity, diag::Severity::warning);
}

// --- functional constraints ---------------------------------------------------------------------

constexpr const char* fig2_world =
    "primitive push(O? : physical-object, Distance? : length)\n"
    "primitive wait(T? : time)\n"
    "characteristic physical-object { mass : mass  coordinates : position }\n"
    "characteristic rack : physical-object { power-status : symbol = on }\n"
    "characteristic slot : physical-object {\n"
    "  occupied : bool = no  parent-object : rack = nil  observation-pt : position\n"
    "}\n"
    "characteristic pcb : physical-object {\n"
    "  attached-p : bool = yes  attached-to : slot = nil  depth : length = 16 cm\n"
    "}\n"
    "object rack-1 : rack\n";

constexpr const char* fig2 =
    "on pcb push(Distance?) {\n"
    "  subgoals {\n"
    "    pcb.attached-p = no   Slot?.occupied = no   Slot?.parent-object = P-Obj?\n"
    "    P-Obj?.power-status = off   pcb.coordinates = Slot?.observation-pt   pcb.depth = Distance?\n"
    "  }\n"
    "  main-effects { pcb.attached-to = Slot? }\n"
    "  side-effects { pcb.attached-p = yes   pcb.coordinates = Slot?.coordinates }\n"
    "}\n";

std::vector<std::string> texts(const std::vector<Condition>& cs) {
  std::vector<std::string> out;
  for (const Condition& c : cs) out.push_back(to_string(c));
  return out;
}

TEST(SemaConstraints, Fig2WithAnImplicitPatient) {
  Analysed a(std::string(fig2_world) + fig2);
  EXPECT_EQ(a.messages(), "");
  const Characteristic* pcb = a.model.characteristic("pcb");
  ASSERT_EQ(pcb->constraints.size(), 1U);
  const Constraint& c = pcb->constraints[0];
  EXPECT_EQ(c.owner, pcb);
  EXPECT_EQ(c.primitive, a.model.primitive("push"));
  EXPECT_EQ(c.params, (std::vector<std::string>{"self", "Distance"}));
  EXPECT_EQ(texts(c.conditions.subgoals),
            (std::vector<std::string>{"self.attached-p = no", "Slot?.occupied = no", "Slot?.parent-object = P-Obj?",
                                      "P-Obj?.power-status = off", "self.coordinates = Slot?.observation-pt",
                                      "self.depth = Distance?"}));
  EXPECT_EQ(texts(c.conditions.main_effects), (std::vector<std::string>{"self.attached-to = Slot?"}));
  EXPECT_EQ(texts(c.conditions.side_effects),
            (std::vector<std::string>{"self.attached-p = yes", "self.coordinates = Slot?.coordinates"}));
  EXPECT_TRUE(c.conditions.preconditions.empty());
  EXPECT_EQ(c.conditions.subgoals[0].lhs.root.kind, Term::Kind::self);
  // The scope: Distance? is parameter 1, a length; Slot? is inferred from the effect.
  ASSERT_EQ(c.scope.count("Distance"), 1U);
  EXPECT_EQ(c.scope.at("Distance").param, 1);
  EXPECT_EQ(to_string(c.scope.at("Distance").type), "length");
  ASSERT_EQ(c.scope.count("Slot"), 1U);
  EXPECT_EQ(c.scope.at("Slot").param, -1);
  EXPECT_EQ(to_string(c.scope.at("Slot").type), "slot");
  EXPECT_EQ(c.scope.count("P-Obj"), 1U);
  EXPECT_EQ(c.scope.count("self"), 0U);
}

TEST(SemaConstraints, FullForm) {
  // Every parameter listed, the patient first: O? is the constrained object, a pcb.
  Analysed a(std::string(fig2_world) + "on pcb push(O?, D?) { subgoals { O?.attached-p = no  self.depth = D? } }\n");
  EXPECT_EQ(a.messages(), "");
  const Constraint& full = a.model.characteristic("pcb")->constraints.at(0);
  EXPECT_EQ(full.params, (std::vector<std::string>{"O", "D"}));
  EXPECT_EQ(full.scope.at("O").param, 0);
  EXPECT_EQ(full.scope.at("D").param, 1);
  EXPECT_EQ(to_string(full.scope.at("O").type), "pcb");
}

TEST(SemaConstraints, AgentFormKeepsThePatientAParameter) {
  // An agent characteristic is no physical-object: its constraint lists every parameter and O? is
  // the thing pushed (with the primitive's type), while self is the agent.
  Analysed a(std::string(fig2_world) +
             "characteristic arm { payload : mass  on push(O?, D?) { preconditions { O?.mass <= self.payload } } }\n");
  EXPECT_EQ(a.messages(), "");
  const Constraint& c = a.model.characteristic("arm")->constraints.at(0);
  EXPECT_EQ(c.params, (std::vector<std::string>{"O", "D"}));
  EXPECT_EQ(to_string(c.scope.at("O").type), "physical-object");
}

TEST(SemaConstraints, FullFormPatientTypeMustFitTheOwner) {
  // A wider declared type is narrowed to the owner; an unrelated one is an error.
  Analysed wide(std::string(fig2_world) + "on pcb push(O? : physical-object, D?) { subgoals { O?.attached-p = no } }\n");
  EXPECT_EQ(wide.messages(), "");
  EXPECT_EQ(to_string(wide.model.characteristic("pcb")->constraints.at(0).scope.at("O").type), "pcb");
  Analysed wrong(std::string(fig2_world) + "on pcb push(O? : rack, D?) { }\n");
  const diag::Diagnostic& d = wrong.only();
  EXPECT_EQ(d.id, DiagId::sema_constraint_param_type);
  EXPECT_EQ(d.message, "'O?' is declared a rack here, but that parameter of 'push' is a pcb");
  EXPECT_EQ(wrong.text(d.range), "O? : rack");
}

TEST(SemaConstraints, FormInsideACharacteristic) {
  Analysed a(std::string(fig2_world) +
             "characteristic board : pcb { on push(D?) { main-effects { self.attached-p = yes } } }\n");
  EXPECT_EQ(a.messages(), "");
  const Constraint& inner = a.model.characteristic("board")->constraints.at(0);
  EXPECT_EQ(inner.params, (std::vector<std::string>{"self", "D"}));
  EXPECT_EQ(inner.owner, a.model.characteristic("board"));
  EXPECT_TRUE(a.model.characteristic("pcb")->constraints.empty());
}

TEST(SemaConstraints, ParameterTypesAgreeWithThePrimitive) {
  // push's Distance? is a length: the constraint cannot declare it a mass.
  Analysed a(std::string(fig2_world) + "on pcb push(D? : mass) { }\n");
  ASSERT_EQ(a.diags.error_count(), 1U) << a.messages();
  EXPECT_EQ(a.text(a.diags.diagnostics()[0].range).substr(0, 2), "D?");
}

TEST(SemaConstraints, WrongArity) {
  Analysed a(std::string(fig2_world) + "on pcb push() { }\non pcb push(A?, B?, C?) { }\non pcb wait() { }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_constraint_arity", "sema_constraint_arity", "sema_constraint_arity"})) << a.messages();
  const diag::Diagnostic& d = a.diags.diagnostics()[0];
  EXPECT_EQ(d.message, "'push' has 2 parameters: a constraint lists all of them, or all but the patient");
  EXPECT_EQ(a.where(d.range), "12:8");
  EXPECT_EQ(a.text(d.range), "push");
  ASSERT_EQ(d.notes.size(), 1U);
  EXPECT_EQ(d.notes[0].id, DiagId::note_declared_here);
  EXPECT_EQ(a.where(d.notes[0].range), "1:1");
  // wait() has no patient: leaving its one parameter out is not allowed.
  EXPECT_EQ(a.text(a.diags.diagnostics()[2].range), "wait");
}

TEST(SemaConstraints, SelfAndTheCharacteristicsNameDenoteThePatient) {
  Analysed a(std::string(fig2_world) +
             "on pcb push(D?) { subgoals { self.attached-p = no  pcb.attached-p = no  pcb.depth = self.depth } }\n");
  EXPECT_EQ(a.messages(), "");
  const Constraint& c = a.model.characteristic("pcb")->constraints.at(0);
  ASSERT_EQ(c.conditions.subgoals.size(), 3U);
  for (const Condition& k : c.conditions.subgoals) EXPECT_EQ(k.lhs.root.kind, Term::Kind::self);
  EXPECT_EQ(c.conditions.subgoals[2].rhs.root.kind, Term::Kind::self);
  EXPECT_EQ(to_string(c.conditions.subgoals[0]), to_string(c.conditions.subgoals[1]));
}

TEST(SemaConstraints, ObjectPathsInAConstraint) {
  // A constraint may name a declared object: `rack-1.power-status` is rack-1's property.
  Analysed a(std::string(fig2_world) + "on pcb push(D?) { subgoals { rack-1.power-status = off } }\n");
  EXPECT_EQ(a.messages(), "");
}

TEST(SemaConstraints, EffectsAreAssignmentsToProperties) {
  Analysed a(std::string(fig2_world) +
             "on pcb push(D?) {\n"
             "  main-effects { self.attached-p != no  D? = 3 m }\n"
             "  side-effects { self.depth < 1 m }\n"
             "}\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_effect_not_assignment", "sema_effect_not_property", "sema_effect_not_assignment"}))
      << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "an effect assigns with '=', not '!='");
  EXPECT_EQ(a.text(ds[0].range), "self.attached-p != no");
  EXPECT_EQ(ds[1].message, "an effect assigns a property: 'D?' is not a property");
  EXPECT_EQ(a.text(ds[1].range), "D?");
  EXPECT_EQ(ds[2].message, "an effect assigns with '=', not '<'");
}

TEST(SemaConstraints, OrderingComparesNumbers) {
  Analysed a(std::string(fig2_world) +
             "on pcb push(D?) { preconditions { self.attached-p < yes  D? >= 1 cm  self.mass <= 2 kg\n"
             "  self.coordinates > self.coordinates  self.attached-to <= nil } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_ordering_needs_numbers", "sema_ordering_needs_numbers", "sema_ordering_needs_numbers"}))
      << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "'<' compares numbers or quantities, not a bool");
  EXPECT_EQ(a.text(ds[0].range), "self.attached-p < yes");
  EXPECT_EQ(ds[1].message, "'>' compares numbers or quantities, not a position");
  EXPECT_EQ(ds[2].message, "'<=' compares numbers or quantities, not a slot");
}

TEST(SemaConstraints, IncomparableDimensions) {
  Analysed a(std::string(fig2_world) +
             "on pcb push(D?) { preconditions { self.mass <= self.depth  self.depth = D?  self.mass = D?\n"
             "  self.attached-p = 1 } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_incomparable", "sema_incomparable", "sema_incomparable"})) << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "cannot compare a mass with a length");
  EXPECT_EQ(a.text(ds[0].range), "self.mass <= self.depth");
  EXPECT_EQ(ds[1].message, "cannot compare a mass with a length");
  EXPECT_EQ(ds[2].message, "cannot compare a bool with a number");
}

TEST(SemaConstraints, PathsFollowReferences) {
  Analysed a(std::string(fig2_world) +
             "on pcb push(D?) { subgoals { self.attached-to.parent-object.power-status = off\n"
             "  self.attached-to.occupid = yes  self.depth.x = 1  self.nowhere = 1 } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_unknown_property_suggest", "sema_not_an_object", "sema_unknown_property"}))
      << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "'slot' has no property 'occupid'; did you mean 'occupied'?");
  EXPECT_EQ(a.text(ds[0].range), "occupid");
  EXPECT_EQ(ds[1].message, "'self.depth' is a length, which has no property 'x'");
  EXPECT_EQ(a.text(ds[1].range), "x");
  EXPECT_EQ(ds[2].message, "'pcb' has no property 'nowhere'");
}

TEST(SemaConstraints, UnknownPropertyOfAVariable) {
  Analysed a(std::string(fig2_world) + "on pcb push(D?) { subgoals { X?.ocupied = yes  Y?.zzzz = 1 } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_no_property_anywhere_suggest", "sema_no_property_anywhere"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message,
            "no characteristic declares a property 'ocupied'; did you mean 'occupied'?");
}

TEST(SemaConstraints, VariablesCodesignate) {
  // X? denotes one thing in the whole constraint: a length cannot also be a mass.
  Analysed a(std::string(fig2_world) + "on pcb push(D?) { subgoals { self.depth = X?  self.mass = X? } }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_incomparable);
  EXPECT_EQ(d.message, "cannot compare a mass with a length");
  EXPECT_EQ(to_string(a.model.characteristic("pcb")->constraints.at(0).scope.at("X").type), "length");
}

TEST(SemaConstraints, ConstraintPlacement) {
  Analysed a(std::string(fig2_world) +
             "on push(D?) { }\n"
             "characteristic board : pcb { on pcb push(D?) { } }\n"
             "on nothing push(D?) { }\n"
             "on pcb pusj(D?) { }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_constraint_names_characteristic", "sema_constraint_needs_characteristic",
                          "sema_unknown_characteristic", "sema_unknown_primitive_suggest"}))
      << a.messages();
}

TEST(SemaConstraints, SelfOutsideAConstraint) {
  Analysed a(std::string(fig2_world) + "task t() { preconditions { self.mass = 1 kg } }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_self_outside_constraint);
  EXPECT_EQ(a.text(d.range), "self");
}

// --- tasks ------------------------------------------------------------------------------------------

constexpr const char* task_world =
    "primitive grasp(O? : physical-object)\n"
    "primitive release(O? : physical-object)\n"
    "primitive move-to(Place? : location)\n"
    "primitive carry-to(O? : physical-object, Place? : location)\n"
    "characteristic location\n"
    "characteristic physical-object { mass : mass }\n"
    "characteristic replaceable-object : physical-object\n"
    "object part-1 : replaceable-object\n"
    "object dock : location\n"
    "task fetch(O? : physical-object) { g : grasp(O?) }\n";

TEST(SemaTasks, SubtasksCallPrimitivesAndTasks) {
  Analysed a(std::string(task_world) +
             "task swap(Old? : replaceable-object) {\n"
             "  take : fetch(Old?)\n"
             "  let-go : release(Old?)\n"
             "  get-new : fetch(New? : replaceable-object)\n"
             "  go : move-to(dock)\n"
             "  take [<, m] let-go\n"
             "}\n");
  EXPECT_EQ(a.messages(), "");
  const Task& t = a.task("swap");
  ASSERT_EQ(t.subtasks.size(), 4U);
  EXPECT_EQ(t.subtasks[0].label, "take");
  EXPECT_EQ(t.subtasks[0].task, a.model.task("fetch"));
  EXPECT_EQ(t.subtasks[0].primitive, nullptr);
  EXPECT_EQ(t.subtasks[1].primitive, a.model.primitive("release"));
  EXPECT_EQ(to_string(t.subtasks[2].args.at(0)), "New?");
  EXPECT_EQ(t.subtasks[3].args.at(0).root.object, a.model.instance("dock"));
  ASSERT_EQ(t.scope.count("New"), 1U);
  EXPECT_EQ(to_string(t.scope.at("New").type), "replaceable-object");
  EXPECT_EQ(t.scope.at("Old").param, 0);
  ASSERT_EQ(t.network.size(), 4U);
  EXPECT_EQ(t.network.node(1).name, "let-go");
  EXPECT_EQ(t.network.get(0, 1), *temporal::parse_relation("[<, m]"));
  EXPECT_TRUE(t.network.get(0, 2).is_universal());  // unrelated
  ASSERT_EQ(t.links.size(), 1U);
}

TEST(SemaTasks, ArityErrorsPointAtTheDeclaration) {
  Analysed a(std::string(task_world) + "task t(O?) {\n  a : carry-to(O?)\n  b : fetch()\n}\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_arity", "sema_arity"})) << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "'carry-to' takes 2 arguments, 1 given");
  EXPECT_EQ(a.text(ds[0].range), "carry-to");
  EXPECT_EQ(a.where(ds[0].range), "12:7");
  ASSERT_EQ(ds[0].notes.size(), 1U);
  EXPECT_EQ(a.where(ds[0].notes[0].range), "4:1");
  EXPECT_EQ(ds[0].notes[0].message, "'carry-to' declared here");
  ASSERT_EQ(ds[1].notes.size(), 1U);
  EXPECT_EQ(a.where(ds[1].notes[0].range), "10:1");
  // The subtask stays in the network even though its call is broken.
  EXPECT_EQ(a.task("t").network.size(), 2U);
}

TEST(SemaTasks, ArityIsSingularForOne) {
  Analysed a(std::string(task_world) + "task t() {\n  a : grasp()\n}\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.message, "'grasp' takes 1 argument, 0 given");
}

TEST(SemaTasks, ArgumentTypes) {
  Analysed a(std::string(task_world) +
             "task t() {\n"
             "  a : grasp(dock)\n"
             "  c : move-to(2 kg)\n"
             "  e : grasp(3 : location)\n"
             "}\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_type_mismatch", "sema_type_mismatch", "sema_type_mismatch"})) << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "expected a physical-object, found 'dock'");
  EXPECT_EQ(a.text(ds[0].range), "dock");
  ASSERT_EQ(ds[0].notes.size(), 1U);
  EXPECT_EQ(a.text(ds[0].notes[0].range), "object dock : location");
  EXPECT_EQ(a.text(ds[1].range), "2 kg");
  EXPECT_EQ(ds[2].message, "expected a variable before ':', found a value");
  EXPECT_TRUE(a.task("t").subtasks[0].args.empty());  // a broken call keeps its label only
}

TEST(SemaTasks, TypedVariableMeetsAnotherParameterType) {
  // X? is declared a location, and fetch wants a physical-object: one error, at X?.
  Analysed a(std::string(task_world) + "task t() {\n  b : fetch(X? : location)\n}\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_variable_retyped);
  EXPECT_EQ(d.message, "'X?' is a physical-object here, but a location before");
  EXPECT_EQ(a.text(d.range), "X?");
}

TEST(SemaTasks, UnknownObjectAsArgument) {
  // A name where an object is expected is an unknown object, as in conditions, not a symbol.
  Analysed a(std::string(task_world) + "task t() {\n  d : grasp(nobody)\n  f : grasp(part-2)\n}\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_unknown_name", "sema_unknown_name_suggest"})) << a.messages();
  EXPECT_EQ(a.text(a.diags.diagnostics()[0].range), "nobody");
}

TEST(SemaTasks, DuplicateLabels) {
  Analysed a(std::string(task_world) + "task t(O?) {\n  a : grasp(O?)\n  a : release(O?)\n}\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_duplicate_label);
  EXPECT_EQ(d.message, "subtask 'a' is defined twice in task 't'");
  EXPECT_EQ(a.where(d.range), "13:3");
  ASSERT_EQ(d.notes.size(), 1U);
  EXPECT_EQ(a.where(d.notes[0].range), "12:3");
  EXPECT_EQ(a.task("t").subtasks.size(), 1U);
}

TEST(SemaTasks, UnknownLabelsAndRelations) {
  Analysed a(std::string(task_world) +
             "task t(O?) {\n  let-go : release(O?)\n  hold : grasp(O?)\n"
             "  hold < lett-go\n  hold [<, xx] let-go\n  hold < zzzzzz\n  hold < hold\n  hold = hold\n}\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_unknown_label_suggest", "sema_unknown_relation", "sema_unknown_label",
                          "sema_self_link"}))
      << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "task 't' has no subtask 'lett-go'; did you mean 'let-go'?");
  EXPECT_EQ(a.text(ds[0].range), "lett-go");
  EXPECT_EQ(a.text(ds[1].range), "xx");
  EXPECT_EQ(ds[2].message, "task 't' has no subtask 'zzzzzz'");
  EXPECT_EQ(ds[3].message, "subtask 'hold' relates to itself only by '='");
}

TEST(SemaTasks, InconsistentNetworkNamesTheLinks) {
  Analysed a(std::string(task_world) +
             "task loop(O?) {\n"
             "  a : grasp(O?)  b : grasp(O?)  c : grasp(O?)  d : grasp(O?)\n"
             "  a < d\n"
             "  a < b\n"
             "  b [<] c\n"
             "  c (<) a\n"
             "  d > b\n"
             "}\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_inconsistent_task);
  EXPECT_EQ(d.message, "the temporal links of task 'loop' cannot all hold");
  EXPECT_EQ(a.text(d.range), "loop");
  std::vector<std::string> notes;
  for (const diag::Note& n : d.notes) {
    EXPECT_EQ(n.id, DiagId::note_link);
    notes.push_back(std::string(a.text(n.range)) + " | " + n.message);
  }
  std::sort(notes.begin(), notes.end());
  EXPECT_EQ(notes, (std::vector<std::string>{"a < b | link 'a [<] b'", "b [<] c | link 'b [<] c'",
                                             "c (<) a | link 'c [<] a'"}));
}

TEST(SemaTasks, ClosureIsStoredInTheNetwork) {
  Analysed a(std::string(task_world) + "task t(O?) {\n  a : grasp(O?)  b : grasp(O?)  c : grasp(O?)\n  a [s] b\n  b [o] c\n}\n");
  EXPECT_EQ(a.messages(), "");
  const Task& t = a.task("t");
  EXPECT_EQ(to_string(t.network.get(0, 2)), "[<, m, o]");
  EXPECT_EQ(t.network.get(2, 0), t.network.get(0, 2).converse());
  EXPECT_EQ(to_string(t.links.at(0).relation), "[s]");  // the links as written
}

TEST(SemaTasks, NarrowedLinksAreNotesWhenVerbose) {
  std::string text = std::string(task_world) +
                     "task t(O?) {\n  a : grasp(O?)  b : grasp(O?)  c : grasp(O?)\n"
                     "  a < b\n  b < c\n  a [<, >] c\n}\n";
  Analysed quiet(text);
  EXPECT_EQ(quiet.messages(), "");
  SemaOptions options;
  options.verbose = true;
  Analysed verbose(text, options);
  const diag::Diagnostic& d = verbose.only();
  EXPECT_EQ(d.id, DiagId::sema_link_narrowed);
  EXPECT_EQ(d.message, "closure narrows 'a [<, >] c' to [<]");
  EXPECT_EQ(verbose.text(d.range), "a [<, >] c");
}

TEST(SemaTasks, Recursion) {
  Analysed a(std::string(task_world) +
             "task ping() { p : pong() }\n"
             "task pong() { q : ping() }\n"
             "task self-call() { again : self-call() }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_task_recursion", "sema_task_recursion"})) << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "task 'ping' calls itself: ping -> pong -> ping");
  EXPECT_EQ(a.text(ds[0].range), "q : ping()");
  EXPECT_EQ(ds[1].message, "task 'self-call' calls itself: self-call -> self-call");
}

TEST(SemaTasks, UnknownCallable) {
  Analysed a(std::string(task_world) + "task t(O?) { a : grasb(O?)  b : levitate(O?) }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_unknown_callable_suggest", "sema_unknown_callable"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message, "unknown task or primitive 'grasb'; did you mean 'grasp'?");
}

TEST(SemaTasks, UndecidedWithinTheLimits) {
  // A network that path consistency does not decide (the golden case's), with one search node.
  std::ifstream in(std::string(AIP_SOURCE_DIR) + "/tests/cli/aipc/sema_undecided_task.aip");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(text.empty());
  SemaOptions options;
  options.temporal_limits.max_nodes = 1;
  Analysed a(text, options);
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_undecided_task);
  EXPECT_EQ(d.severity, diag::Severity::warning);
  EXPECT_EQ(d.message, "could not decide within the limits whether the links of task 'hard' can all hold");
  EXPECT_EQ(a.text(d.range), "hard");
  // With the default limits the search decides: the links cannot all hold.
  Analysed decided(text);
  EXPECT_EQ(decided.ids(), Ids{"sema_inconsistent_task"});
}

// --- problems --------------------------------------------------------------------------------------

constexpr const char* problem_world =
    "primitive grasp(O? : physical-object)\n"
    "characteristic physical-object { mass : mass  held : bool = no }\n"
    "characteristic robot\n"
    "object part-1 : physical-object\n"
    "agent puma : robot\n"
    "task hold(O? : physical-object) { g : grasp(O?) }\n";

TEST(SemaProblems, GoalInitAndAgents) {
  Analysed a(std::string(problem_world) +
             "problem p {\n"
             "  init { part-1.mass = 2 kg }\n"
             "  goal { part-1.held = yes  part-1.mass <= 3 kg }\n"
             "  agents { puma }\n"
             "  object spare : physical-object { mass = 1 kg }\n"
             "}\n");
  EXPECT_EQ(a.messages(), "");
  const Problem* p = a.model.problem("p");
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(texts(p->init), (std::vector<std::string>{"part-1.mass = 2 kg"}));
  EXPECT_EQ(texts(p->goal), (std::vector<std::string>{"part-1.held = yes", "part-1.mass <= 3 kg"}));
  EXPECT_EQ(p->agents, (std::vector<const Instance*>{a.model.instance("puma")}));
  EXPECT_FALSE(p->perform.has_value());
  EXPECT_EQ(a.instance("spare").problem, "p");
  EXPECT_EQ(a.value("spare", "mass").quantity.si, 1);
}

TEST(SemaProblems, Perform) {
  Analysed a(std::string(problem_world) + "problem p { perform hold(part-1) }\n");
  EXPECT_EQ(a.messages(), "");
  const Problem* p = a.model.problem("p");
  ASSERT_TRUE(p->perform.has_value());
  EXPECT_EQ(p->perform->task, a.model.task("hold"));
  EXPECT_EQ(p->perform->args.at(0).root.object, a.model.instance("part-1"));
}

TEST(SemaProblems, ConditionsRespectRestrictions) {
  // mount holds a rack; part-1 is no rack, so the goal can never hold.
  Analysed a(std::string(problem_world) +
             "characteristic rack\ncharacteristic holder { mount : rack = nil }\nobject h : holder\n"
             "problem p { goal { h.mount = part-1 } }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_incomparable);
}

TEST(SemaProblems, InitOnlyAssigns) {
  Analysed a(std::string(problem_world) + "problem p { init { part-1.mass < 2 kg } goal { part-1.held = yes } }\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_init_not_assignment);
  EXPECT_EQ(d.message, "init assigns with '=', not '<'");
  EXPECT_EQ(a.text(d.range), "part-1.mass < 2 kg");
}

TEST(SemaProblems, GoalOrPerform) {
  Analysed a(std::string(problem_world) +
             "problem both { goal { part-1.held = yes } perform hold(part-1) }\n"
             "problem neither { init { part-1.held = no } }\n"
             "problem twice { perform hold(part-1) perform hold(part-1) }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_problem_goal_and_perform", "sema_problem_no_goal", "sema_duplicate_value"}))
      << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "problem 'both' has both a goal and a perform; give one");
  EXPECT_EQ(a.text(ds[0].range), "both");
  EXPECT_EQ(ds[1].message, "problem 'neither' has neither a goal nor a perform");
}

TEST(SemaProblems, AgentsMustBeAgents) {
  Analysed a(std::string(problem_world) + "problem p { goal { part-1.held = yes } agents { part-1, pumma, nobody-at-all } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_not_an_agent", "sema_unknown_name_suggest", "sema_unknown_agent"})) << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(ds[0].message, "'part-1' is an object, not an agent");
  ASSERT_EQ(ds[0].notes.size(), 1U);
  EXPECT_EQ(a.where(ds[0].notes[0].range), "4:1");
  EXPECT_EQ(a.text(ds[1].range), "pumma");
  EXPECT_EQ(ds[2].message, "unknown agent 'nobody-at-all'");
  EXPECT_TRUE(a.model.problem("p")->agents.empty());
}

// --- modules --------------------------------------------------------------------------------------------

/// A fresh folder for the files of one test, removed afterwards.
class SemaModules : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(::testing::TempDir()) / (std::string("aip-sema-") + info->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  std::string write(const std::string& relative, const std::string& text) {
    fs::path p = root_ / relative;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  [[nodiscard]] std::string path(const std::string& relative) const { return (root_ / relative).string(); }

  fs::path root_;
};

TEST_F(SemaModules, ImportsResolveFromTheImportingFileFirst) {
  std::string main = write("main.aip", "import \"lib/shapes\"\nobject o : square\n");
  write("lib/shapes.aip", "import \"base\"\ncharacteristic square : base-shape\n");
  write("lib/base.aip", "characteristic base-shape\n");
  write("base.aip", "characteristic wrong-base\n");  // beside main.aip: not the one lib/ means
  Analysed a(std::vector<std::string>{main}, SemaOptions{});
  EXPECT_EQ(a.messages(), "");
  EXPECT_NE(a.model.characteristic("base-shape"), nullptr);
  EXPECT_EQ(a.model.characteristic("wrong-base"), nullptr);
  // Every file after the files it imports.
  ASSERT_EQ(a.model.files.size(), 3U);
  EXPECT_EQ(fs::path(a.model.files[0]).filename(), "base.aip");
  EXPECT_EQ(fs::path(a.model.files[1]).filename(), "shapes.aip");
  EXPECT_EQ(fs::path(a.model.files[2]).filename(), "main.aip");
}

TEST_F(SemaModules, ThenTheIncludeFolders) {
  std::string main = write("src/main.aip", "import \"shared\"\nimport \"local\"\nobject o : from-include\nobject p : local-one\n");
  write("inc1/other.aip", "characteristic unused\n");
  write("inc2/shared.aip", "characteristic from-include\n");
  write("inc2/local.aip", "characteristic shadowed\n");
  write("src/local.aip", "characteristic local-one\n");
  SemaOptions options;
  options.include_dirs = {path("inc1"), path("inc2")};
  Analysed a(std::vector<std::string>{main}, options);
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.model.characteristic("shadowed"), nullptr);
  EXPECT_NE(a.model.characteristic("local-one"), nullptr);
}

TEST_F(SemaModules, EachFileIsReadOnce) {
  std::string main = write("main.aip", "import \"left\"\nimport \"right.aip\"\nimport \"./left.aip\"\n");
  write("left.aip", "import \"common\"\n");
  write("right.aip", "import \"common.aip\"\n");
  write("common.aip", "characteristic shared\n");
  Analysed a(std::vector<std::string>{main, path("common.aip")}, SemaOptions{});
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.model.files.size(), 4U);
}

TEST_F(SemaModules, ImportCycleNamesTheChain) {
  std::string main = write("a.aip", "import \"b\"\ncharacteristic in-a\n");
  write("b.aip", "import \"c\"\ncharacteristic in-b\n");
  write("c.aip", "import \"a.aip\"\ncharacteristic in-c\n");
  Analysed a(std::vector<std::string>{main}, SemaOptions{});
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_import_cycle);
  EXPECT_EQ(d.message, "import cycle: a.aip -> b.aip -> c.aip -> a.aip");
  EXPECT_EQ(a.text(d.range), "\"a.aip\"");
  EXPECT_EQ(fs::path(a.sources.file(d.range.file).path()).filename(), "c.aip");
  // Everything is still declared, once.
  EXPECT_NE(a.model.characteristic("in-a"), nullptr);
  EXPECT_NE(a.model.characteristic("in-c"), nullptr);
}

TEST_F(SemaModules, DuplicateImportIsAWarning) {
  std::string main = write("main.aip", "import \"lib\"\nimport \"lib\"\n");
  write("lib.aip", "characteristic c\n");
  Analysed a(std::vector<std::string>{main}, SemaOptions{});
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_duplicate_import);
  EXPECT_EQ(d.severity, diag::Severity::warning);
  EXPECT_EQ(d.message, "'lib' is imported twice");
  EXPECT_EQ(a.where(d.range), "2:8");
  ASSERT_EQ(d.notes.size(), 1U);
  EXPECT_EQ(d.notes[0].id, DiagId::note_previous_import);
  EXPECT_EQ(a.where(d.notes[0].range), "1:8");
  EXPECT_FALSE(a.diags.has_errors());
}

TEST_F(SemaModules, MissingModuleListsTheSearchedFolders) {
  std::string main = write("src/main.aip", "import \"nowhere\"\n");
  SemaOptions options;
  options.include_dirs = {path("inc")};
  Analysed a(std::vector<std::string>{main}, options);
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_import_not_found);
  // The module as written; the folders (which depend on the machine) in a note.
  EXPECT_EQ(d.message, "cannot find module 'nowhere'");
  EXPECT_EQ(a.text(d.range), "\"nowhere\"");
  ASSERT_EQ(d.notes.size(), 1U);
  EXPECT_EQ(d.notes[0].id, DiagId::note_searched);
  EXPECT_EQ(d.notes[0].message, "searched " + path("src") + ", " + path("inc"));
}

TEST_F(SemaModules, InMemoryTextImportsFromTheIncludeFolders) {
  write("inc/lib.aip", "characteristic from-lib\n");
  SemaOptions options;
  options.include_dirs = {path("inc")};
  Analysed a("import \"lib\"\nobject o : from-lib\n", options);
  EXPECT_EQ(a.messages(), "");
}

TEST_F(SemaModules, TooManyFiles) {
  std::string main = write("main.aip", "import \"one\"\nimport \"two\"\n");
  write("one.aip", "");
  write("two.aip", "");
  SemaOptions options;
  options.max_files = 2;
  Analysed a(std::vector<std::string>{main}, options);
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_too_many_files);
  EXPECT_EQ(a.text(d.range), "\"two\"");
}

TEST_F(SemaModules, AFanOfImportsStopsAtTheLimitWithOneError) {
  std::string text;
  for (int i = 0; i < 40; ++i) {
    std::string name = "m" + std::to_string(i);
    write(name + ".aip", "characteristic c" + std::to_string(i) + "\n");
    text += "import \"" + name + "\"\n";
  }
  std::string main = write("main.aip", text);
  SemaOptions options;
  options.max_files = 5;
  Analysed a(std::vector<std::string>{main}, options);
  // One error, however many imports are left: none of them is followed.
  EXPECT_EQ(a.ids(), (Ids{"sema_too_many_files"})) << a.messages();
  EXPECT_EQ(a.diags.diagnostics()[0].message, "more than 5 files imported (raise the limit with --max-files)");
  EXPECT_EQ(a.model.files.size(), 5U);
  EXPECT_EQ(a.text(a.diags.diagnostics()[0].range), "\"m4\"");
}

TEST_F(SemaModules, ImportsNestAtMost256Deep) {
  // f0 imports f1, which imports f2, …: following them must not recurse without bound.
  for (int i = 0; i < 300; ++i)
    write("f" + std::to_string(i) + ".aip", "import \"f" + std::to_string(i + 1) + "\"\n");
  write("f300.aip", "characteristic deepest\n");
  Analysed a(std::vector<std::string>{path("f0.aip")}, SemaOptions{});
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_import_too_deep);
  EXPECT_EQ(d.message, "imports nest more than 256 deep");
  EXPECT_EQ(fs::path(a.sources.file(d.range.file).path()).filename(), "f255.aip");
  EXPECT_EQ(a.model.characteristic("deepest"), nullptr);
}

// --- limits ---------------------------------------------------------------------------------------------

/// Analyses `text` on a thread with a stack of `bytes` (as a host application's worker thread
/// might have), then exits with status 0: run it in a death test, so a crash fails only the test.
[[noreturn]] void analyse_on_a_thread(const std::string& text, std::size_t bytes, const SemaOptions& options = {}) {
  pthread_attr_t attr;
  pthread_attr_init(&attr);
  pthread_attr_setstacksize(&attr, bytes);
  pthread_t thread;
  struct Job {
    std::string text;
    SemaOptions options;
  };
  auto run = [](void* arg) -> void* {
    const auto* job = static_cast<const Job*>(arg);
    diag::SourceManager sources;
    diag::DiagnosticEngine diags;
    (void)analyse_text("deep.aip", job->text, sources, diags, job->options);
    return nullptr;
  };
  Job copy{text, options};
  if (pthread_create(&thread, &attr, run, &copy) != 0) std::exit(2);
  pthread_join(thread, nullptr);
  std::exit(0);
}

TEST(SemaLimits, DeepTaskChainDoesNotExhaustTheStack) {
  // t0 calls t1, which calls t2, …: the recursion check must not need stack per task.
  constexpr int depth = 10000;
  std::string text = "primitive wait()\n";
  for (int i = 0; i + 1 < depth; ++i)
    text += "task t" + std::to_string(i) + "() { s : t" + std::to_string(i + 1) + "() }\n";
  text += "task t" + std::to_string(depth - 1) + "() { s : wait() }\n";
  EXPECT_EXIT(analyse_on_a_thread(text, 1U << 20U), ::testing::ExitedWithCode(0), "");
}

std::string characteristic_chain(int depth) {
  std::string text = "object o : c0\n";
  for (int i = 0; i + 1 < depth; ++i)
    text += "characteristic c" + std::to_string(i) + " : c" + std::to_string(i + 1) + "\n";
  return text + "characteristic c" + std::to_string(depth - 1) + " { p : number = 1 }\n";
}

TEST(SemaLimits, DeepCharacteristicChainDoesNotExhaustTheStack) {
  // c0 : c1, c1 : c2, …: linearisation must neither recurse per level nor merge in cubic time.
  constexpr int depth = 6000;
  std::string text = characteristic_chain(depth);
  SemaOptions options;
  options.max_ancestors = 10'000;
  EXPECT_EXIT(analyse_on_a_thread(text, 512U << 10U, options), ::testing::ExitedWithCode(0), "");
  Analysed a(text, options);
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(a.model.characteristic("c0")->linearization.size(), static_cast<std::size_t>(depth) + 1);
  EXPECT_EQ(a.value("o", "p").quantity.si, 1);
}

TEST(SemaLimits, TooManyAncestorsIsOneError) {
  // 50,000 levels: the characteristic past the bound is reported, its heirs are cut silently.
  std::string text = characteristic_chain(50'000);
  EXPECT_EXIT(analyse_on_a_thread(text, 512U << 10U), ::testing::ExitedWithCode(0), "");
  Analysed a(text);
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_too_many_ancestors);
  EXPECT_EQ(d.message, "characteristic 'c48999' has more than 1000 ancestors (raise the limit with --max-ancestors)");
  EXPECT_EQ(a.text(d.range), "characteristic c48999 : c49000");
  EXPECT_EQ(a.model.characteristic("c49000")->linearization.size(), 1001U);
  EXPECT_EQ(a.model.characteristic("c0")->linearization.size(), 2U);
}

TEST(SemaLimits, DeepInheritanceCycleDoesNotExhaustTheStack) {
  constexpr int depth = 5000;
  std::string text;
  for (int i = 0; i < depth; ++i)
    text += "characteristic c" + std::to_string(i) + " : c" + std::to_string((i + 1) % depth) + "\n";
  SemaOptions options;
  options.max_ancestors = 10'000;
  EXPECT_EXIT(analyse_on_a_thread(text, 512U << 10U, options), ::testing::ExitedWithCode(0), "");
}

}  // namespace
}  // namespace aip::model
