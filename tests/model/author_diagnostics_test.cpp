// The analyser's diagnostics for authors' mistakes (docs/language.md, "Diagnostics"): an unknown
// unit is reported without losing its object, one error per root cause, variables used once.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "aip/diag/diagnostic.hpp"
#include "aip/model/sema.hpp"
#include "model/analysed.hpp"

namespace aip::model {
namespace {

using diag::DiagId;
using testing::Analysed;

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
  EXPECT_EQ(a.ids(), (std::vector<std::string>{"sema_unknown_unit_suggest", "sema_unknown_unit",
                                               "sema_unknown_unit_any"}));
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

}  // namespace
}  // namespace aip::model
