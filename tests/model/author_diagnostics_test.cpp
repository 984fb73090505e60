// The analyser's diagnostics for authors' mistakes (docs/language.md, "Diagnostics"): an unknown
// unit is reported without losing its object, one error per root cause, variables used once.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/model/sema.hpp"
#include "model/analysed.hpp"

namespace aip::model {
namespace {

namespace fs = std::filesystem;
using diag::DiagId;
using testing::Analysed;

// --- impossible numbers -------------------------------------------------------------------------------

TEST(ImpossibleNumbers, NonFiniteValuesAreErrorsAtTheirPosition) {
  // 1e999 is infinity as a double, and so is 1e308 km once in metres: neither is a value.
  Analysed a(
      "characteristic c { mass : mass  at : position  n : number  far : length }\n"
      "object o : c { mass = 1e999 kg  at = (-1e999 m, 0 m, 0 m)  n = 1e400  far = 1e308 km }\n");
  EXPECT_EQ(a.ids(), (std::vector<std::string>{"sema_not_finite", "sema_not_finite", "sema_not_finite",
                                                "sema_not_finite"}))
      << a.messages();
  EXPECT_EQ(a.text(a.diags.diagnostics()[0].range), "1e999 kg");
  EXPECT_EQ(a.text(a.diags.diagnostics()[1].range), "-1e999 m");
  EXPECT_EQ(a.text(a.diags.diagnostics()[2].range), "1e400");
  EXPECT_EQ(a.text(a.diags.diagnostics()[3].range), "1e308 km");
}

TEST(ImpossibleNumbers, NegativeMagnitudesAreErrorsButCoordinatesAndAnglesMayBeNegative) {
  Analysed a(
      "characteristic c { mass : mass  size : length  push : force  turn : torque  at : position  tilt : angle }\n"
      "object o : c { mass = -2 kg  size = -1 cm  push = -3 N  turn = -1 Nm  at = (-1 m, -2 m, 0 m)  tilt = -5 deg }\n"
      "characteristic holder { payload : mass = -5 kg }\n");
  EXPECT_EQ(a.ids(), (std::vector<std::string>{"sema_negative_quantity", "sema_negative_quantity",
                                                "sema_negative_quantity", "sema_negative_quantity",
                                                "sema_negative_quantity"}))
      << a.messages();
  std::vector<std::string> at;
  for (const diag::Diagnostic& d : a.diags.diagnostics()) at.emplace_back(a.text(d.range));
  std::sort(at.begin(), at.end());
  EXPECT_EQ(at, (std::vector<std::string>{"-1 Nm", "-1 cm", "-2 kg", "-3 N", "-5 kg"}));
  EXPECT_NE(a.messages().find("a mass cannot be negative, found '-2 kg'"), std::string::npos) << a.messages();
}

// --- unknown units ------------------------------------------------------------------------------------

TEST(UnknownUnit, IsReportedWithTheUnitsOfItsDimensionAndTheObjectIsKept) {
  Analysed a(
      "characteristic pcb { mass : mass  depth : length  colour : symbol }\n"
      "object board-7 : pcb { mass = 0.4 lb  depth = 3 cm  colur = red }\n");
  EXPECT_EQ(a.messages(),
            "2:35: unknown unit 'lb'; the units of mass are kg, g\n"
            "2:53: 'board-7' has no property 'colur'; did you mean 'colour'?\n");
  EXPECT_EQ(a.diags.diagnostics()[0].id, DiagId::sema_unknown_unit);
  EXPECT_EQ(a.text(a.diags.diagnostics()[0].range), "lb");
  // The object is there, with the values that were right; the wrong one keeps its default.
  EXPECT_DOUBLE_EQ(a.value("board-7", "depth").quantity.si, 0.03);
  EXPECT_EQ(a.value("board-7", "mass").kind, Value::Kind::unknown);
}

TEST(UnknownUnit, SuggestsAUnitOfTheSameDimension) {
  Analysed a(
      "characteristic c { mass : mass  at : position  n : number }\n"
      "object o : c { mass = 2 kgs  at = (1 m, 2 inch, 3 m)  n = 3 lb }\n");
  EXPECT_EQ(a.messages(),
            "2:25: unknown unit 'kgs'; did you mean 'kg'?\n"
            "2:43: unknown unit 'inch'; the units of length are m, cm, mm, km\n"
            "2:61: unknown unit 'lb'; the units are kg, g, m, cm, mm, km, N, kN, rad, deg, s, ms, min, h, Nm, mNm\n");
  EXPECT_EQ(a.ids(),
            (std::vector<std::string>{"sema_unknown_unit_suggest", "sema_unknown_unit", "sema_unknown_unit_any"}));
}

TEST(UnknownUnit, InConditionsAndArgumentsTheOtherSideGivesTheDimension) {
  Analysed a(
      "characteristic c { mass : mass }\n"
      "primitive push(O? : c, D? : length)\n"
      "on c push(D?) { subgoals { self.mass < 3 lb   D? > 1 mmm } }\n"
      "task t(O? : c) { p : push(O?, 3 ft) }\n");
  EXPECT_EQ(a.messages(),
            "3:42: unknown unit 'lb'; the units of mass are kg, g\n"
            "3:54: unknown unit 'mmm'; did you mean 'mm'?\n"
            "4:33: unknown unit 'ft'; the units of length are m, cm, mm, km\n");
  // No type error follows: the quantity's unit is the one mistake.
  EXPECT_EQ(a.diags.error_count(), 3U);
}

// --- one error per root cause ---------------------------------------------------------------------

constexpr const char* board_characteristics =
    "characteristic physical-object { mass : mass  held : bool = no }\n"
    "characteristic pcb : physical-object { depth : length  attached-p : bool = yes }\n"
    "primitive grasp(O? : physical-object)\n"
    "primitive push(O? : physical-object, D? : length)\n";

TEST(RootCause, AnUnknownCharacteristicOfAnObjectIsTheOneError) {
  Analysed a(std::string(board_characteristics) +
             "object board-7 : pbc {\n"
             "  mass = 0.4 kg  depth = 0.2 m  attached-p = no  held = no\n"
             "}\n");
  EXPECT_EQ(a.messages(), "5:18: unknown characteristic 'pbc'\n");
  EXPECT_TRUE(a.instance("board-7").incomplete);
  EXPECT_FALSE(a.characteristic("pcb").incomplete);
}

TEST(RootCause, WhatDoesNotDependOnTheUnknownCharacteristicIsStillReported) {
  Analysed a(std::string(board_characteristics) +
             "object board-7 : pbc { mass = yes  dept = 0.2 m }\n"
             "object board-8 : pcb { mas = 0.4 kg }\n");
  // A value against the one type its property has anywhere; a property that no characteristic
  // declares; and the misspelt property of an object whose characteristics are all known.
  EXPECT_EQ(a.messages(),
            "5:18: unknown characteristic 'pbc'\n"
            "5:31: expected a mass, found 'yes'\n"
            "5:36: no characteristic declares a property 'dept'; did you mean 'depth'?\n"
            "6:24: 'board-8' has no property 'mas'; did you mean 'mass'?\n");
}

TEST(RootCause, AnUnknownBaseLeavesItsHeirsAndTheirUsesUnreported) {
  Analysed a(std::string(board_characteristics) +
             "characteristic my-pcb : physical-objet { colour : symbol = green  attached-p = no }\n"
             "characteristic my-board : my-pcb\n"
             "on my-pcb push(D?) { subgoals { self.depth = D?  self.held = no  my-pcb.mass < 1 kg } }\n"
             "object board-7 : my-board { depth = 0.2 m  colour = red }\n"
             "task seat(B? : my-pcb) {\n"
             "  preconditions { B?.attached-p = no }\n"
             "  take : grasp(B?)\n"
             "  in : push(B?, 0.2 m)\n"
             "  take [<] in\n"
             "}\n"
             "task other(O? : physical-object) { s : seat(O?) }\n"
             "problem p { init { board-7.held = no } perform seat(board-7) }\n"
             "problem q { perform grasp(board-7) }\n");
  EXPECT_EQ(a.messages(), "5:25: unknown characteristic 'physical-objet'; did you mean 'physical-object'?\n");
  EXPECT_TRUE(a.characteristic("my-pcb").incomplete);
  EXPECT_TRUE(a.characteristic("my-board").incomplete);
  EXPECT_TRUE(a.instance("board-7").incomplete);
  EXPECT_EQ(a.value("board-7", "colour").text, "red");  // what is known is still analysed
}

TEST(RootCause, AnInheritanceErrorMakesTheCharacteristicIncompleteToo) {
  Analysed a(
      "characteristic a : b { x : number }\n"
      "characteristic b : a { y : number }\n"
      "object o : a { y = 1  x = 2 }\n");
  EXPECT_EQ(a.ids(), (std::vector<std::string>{"sema_inheritance_cycle"}));
  EXPECT_TRUE(a.instance("o").incomplete);
}

TEST(RootCause, APerformWhoseCallHasAnErrorIsStillAPerform) {
  Analysed a(std::string(board_characteristics) + "object b : pcb\nproblem p { perform grap(b) }\n");
  EXPECT_EQ(a.messages(), "6:21: unknown task or primitive 'grap'; did you mean 'grasp'?\n");
}

TEST(RootCause, ADeclarationLeftOutForASyntaxErrorIsNotReportedWhereItIsUsed) {
  Analysed a(
      "characteristic physical-object { mass : mass }\n"
      "characteristic pcb : physical-object { depth : = 3 }\n"
      "primitive grasp(O? : physical-object)\n"
      "object board-7 : pcb { mass = 0.4 kg  depth = 0.2 m }\n"
      "task t(B? : pcb) { g : grasp(B?) }\n"
      "task u(B? : physical-object) { a : grasp(B? }\n"
      "problem p { perform u(board-7) }\n"
      "problem q { perform v(board-7) }\n");
  // The two syntax errors, and the one name that is unknown whatever the broken text meant.
  EXPECT_EQ(a.messages(),
            "2:48: expected a type, found '='\n"
            "6:45: expected ',' or ')', found '}'\n"
            "8:21: unknown task or primitive 'v'; did you mean 't'?\n");
  EXPECT_TRUE(a.instance("board-7").incomplete);
}

/// Files in a fresh folder, removed afterwards.
class RootCauseFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    root_ = fs::path(::testing::TempDir()) / (std::string("aip-root-cause-") + info->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(root_ / name) << text;
    return (root_ / name).string();
  }
  fs::path root_;
};

TEST_F(RootCauseFiles, AMissingModuleIsTheOneErrorForTheNamesItMightDeclare) {
  write("lib.aip", board_characteristics);
  std::string main = write("main.aip",
                           "import \"lib\"\n"
                           "import \"tasks\"\n"
                           "characteristic my-pcb : replaceable-object { colour : symbol }\n"
                           "object board-7 : pcb { mass = 0.4 kg  slot = slot-3  colour = red }\n"
                           "task swap(Old? : removable) {\n"
                           "  preconditions { Old?.attached-to = Slot?  Slot?.cover = open }\n"
                           "  r : replace(Old?)\n"
                           "  g : grasp(Old?)\n"
                           "  s : stow(Old?, Slot?)\n"
                           "  g [<] r\n"
                           "  g [<] x\n"
                           "}\n"
                           "on pcb lift(D?) { }\n"
                           "problem p { perform swap(board-7)  agents { puma } }\n");
  Analysed a(std::vector<std::string>{main}, SemaOptions{});
  // What a missing module might declare is not reported; what none could is: a property of a
  // characteristic whose bases are all known, and a subtask label.
  std::string searched = "  2:8: note: searched " + root_.string() + "\n";
  EXPECT_EQ(a.messages(), "2:8: cannot find module 'tasks'\n" + searched +
                              "4:39: 'board-7' has no property 'slot'\n"
                              "4:54: 'board-7' has no property 'colour'\n"
                              "11:9: task 'swap' has no subtask 'x'; did you mean 'r'?\n");
}

TEST_F(RootCauseFiles, WithEveryModuleFoundUnknownNamesAreReported) {
  std::string main = write("main.aip", "object board-7 : pcb\nproblem p { perform swap(board-7) }\n");
  Analysed a(std::vector<std::string>{main}, SemaOptions{});
  EXPECT_EQ(a.ids(), (std::vector<std::string>{"sema_unknown_characteristic", "sema_unknown_callable"}));
}

// --- variables used once ------------------------------------------------------------------------------

constexpr const char* discard_world =
    "characteristic location\n"
    "characteristic part { discard : location  spares : location }\n"
    "primitive carry-to(O? : part, P? : location)\n"
    "primitive release(O? : part)\n"
    "primitive grasp(O? : part)\n";

TEST(SingleUse, AMisspeltVariableSuggestsTheBoundOneWithANoteAtIt) {
  Analysed a(std::string(discard_world) +
             "task discard(Old? : part) {\n"
             "  preconditions { Old?.discard = Bin? }\n"
             "  bring  : carry-to(Old?, Bn?)\n"
             "  let-go : release(Old?)\n"
             "  bring [<, m] let-go\n"
             "}\n");
  // One warning for the pair: `Bin?` is written once too, but the two are one mistake.
  EXPECT_EQ(a.messages(),
            "8:27: 'Bn?' is used only once in task 'discard'; did you mean 'Bin?'?\n"
            "  7:34: note: 'Bin?' is used here\n");
  const diag::Diagnostic& d = a.only();
  EXPECT_EQ(d.id, DiagId::sema_single_use_suggest);
  EXPECT_EQ(d.severity, diag::Severity::warning);
  EXPECT_EQ(a.text(d.range), "Bn?");
  EXPECT_EQ(a.text(d.notes[0].range), "Bin?");
  EXPECT_FALSE(a.diags.has_errors());
}

TEST(SingleUse, TheLaterOfTwoNearSingleUsesIsTheOneReported) {
  Analysed a(std::string(discard_world) +
             "task discard(Old? : part) {\n"
             "  preconditions { Old?.discard = Bn? }\n"
             "  bring : carry-to(Old?, Bin?)\n"
             "}\n");
  EXPECT_EQ(a.messages(),
            "8:26: 'Bin?' is used only once in task 'discard'; did you mean 'Bn?'?\n"
            "  7:34: note: 'Bn?' is used here\n");
}

TEST(SingleUse, AParameterIsSuggestedWithANoteAtItsDeclaration) {
  Analysed a(std::string(discard_world) +
             "task stow(Old? : part) {\n"
             "  preconditions { Old?.discard = Bin? }\n"
             "  bring : carry-to(Od?, Bin?)\n"
             "}\n");
  EXPECT_EQ(a.messages(),
            "8:20: 'Od?' is used only once in task 'stow'; did you mean 'Old?'?\n"
            "  6:11: note: 'Old?' declared here\n");
}

TEST(SingleUse, AnUntypedArgumentWrittenOnceIsTheOnlyUseThatWarnsWithoutANearName) {
  Analysed a(std::string(discard_world) +
             "task bring(O? : part) {\n"
             "  preconditions { O?.spares = Store? }\n"  // some value exists: not a mistake
             "  go : carry-to(O?, Place?)\n"
             "}\n");
  EXPECT_EQ(a.messages(),
            "8:21: 'Place?' is used only once in task 'bring': nothing else binds it, so any value will do\n"
            "  8:21: note: if the planner is to choose it, give it a type where it is introduced: 'Place? : TYPE'\n");
}

TEST(SingleUse, WhatIsMeantToBeWrittenOnceDoesNotWarn) {
  // A parameter the body does not use, a new object introduced with its type, a condition that
  // some value exists, and the argument of a call that has an error of its own.
  Analysed a(std::string(discard_world) +
             "task fetch-any(Unused? : part) {\n"
             "  preconditions { Unused?.spares = Somewhere? }\n"
             "  take : grasp(New? : part)\n"
             "  lose : relese(Other?)\n"
             "}\n");
  EXPECT_EQ(a.ids(), (std::vector<std::string>{"sema_unknown_callable_suggest"})) << a.messages();
}

// The pair is reported at the later use only if that one is warned about: not in a broken call.
TEST(SingleUse, ThePairIsReportedAtTheEarlierUseWhenTheLaterIsInACallWithAnError) {
  Analysed a(std::string(discard_world) +
             "task t(O? : part) {\n"
             "  preconditions { O?.spares = Store? }\n"
             "  lose : relese(Stor?)\n"
             "}\n");
  EXPECT_EQ(a.messages(),
            "8:10: unknown task or primitive 'relese'; did you mean 'release'?\n"
            "7:31: 'Store?' is used only once in task 't'; did you mean 'Stor?'?\n"
            "  8:17: note: 'Stor?' is used here\n");
}

TEST(SingleUse, SingleLettersAreNotNearEachOther) {
  Analysed a(std::string(discard_world) +
             "task t(O? : part) { preconditions { O?.spares = S?  O?.discard = D? } g : grasp(O?) }\n");
  EXPECT_EQ(a.messages(), "");
}

TEST(SingleUse, InAConstraint) {
  Analysed a(std::string(discard_world) +
             "characteristic box : part { depth : location }\n"
             "on box carry-to(Place?) {\n"
             "  subgoals { self.depth = Plase?   self.spares = Anywhere? }\n"
             "  main-effects { self.discard = Place? }\n"
             "}\n"
             "on box grasp() { subgoals { self.spares = Spare?  self.discard = Spares? } }\n");
  EXPECT_EQ(a.messages(),
            "8:27: 'Plase?' is used only once in the constraint of 'box' on 'carry-to'; did you mean 'Place?'?\n"
            "  7:17: note: 'Place?' declared here\n"
            "11:66: 'Spares?' is used only once in the constraint of 'box' on 'grasp'; did you mean 'Spare?'?\n"
            "  11:43: note: 'Spare?' is used here\n");
}

// The rule was chosen so that nothing shipped warns: every warning there would be a false one.
TEST(SingleUse, NoShippedFileWarns) {
  for (const char* file :
       {"stdlib/primitives.aip", "stdlib/objects.aip", "stdlib/agents.aip", "stdlib/tasks.aip", "agents/puma-560.aip",
        "agents/dual-arm-robot.aip", "agents/dexterous-robot.aip", "agents/crew.aip", "agents/simulator.aip",
        "examples/replace-pcb.aip", "examples/replace-pump.aip", "examples/change-filter.aip", "examples/swap-oru.aip",
        "docs/tutorial/lamp.aip", "docs/tutorial/bench-arm.aip"}) {
    SemaOptions options;
    options.include_dirs = {AIP_SOURCE_DIR};
    Analysed a(std::vector<std::string>{std::string(AIP_SOURCE_DIR) + "/" + file}, options);
    EXPECT_EQ(a.messages(), "") << file;
  }
}

}  // namespace
}  // namespace aip::model
