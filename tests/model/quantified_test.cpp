// Quantified conditions (`forall V? : C where … { … }`) in the parser and the analyser: where they
// may be written, what they are analysed into, and the diagnostics at their text.
#include <gtest/gtest.h>

#include "model/analysed.hpp"

namespace aip::model {
namespace {

using testing::Analysed;
using Ids = std::vector<std::string>;

constexpr const char* world =
    "primitive turn(O? : part)\n"
    "characteristic part { fastened : bool = no  mounted-in : rack = nil  open : bool = yes }\n"
    "characteristic bolt : part\n"
    "characteristic rack { power : symbol = off }\n"
    "object rack-1 : rack\n"
    "object bolt-1 : bolt { mounted-in = rack-1 }\n";

TEST(SemaQuantified, InSubgoalsPreconditionsTasksAndGoals) {
  Analysed a(std::string(world) +
             "characteristic switch : part {\n"
             "  controls : rack = nil\n"
             "  on turn() {\n"
             "    preconditions { self.controls = R?\n"
             "                    forall B? : bolt where B?.mounted-in = R? { B?.open = yes } }\n"
             "    subgoals { forall P? : part where P?.mounted-in = R?, P?.open = yes { P?.fastened = yes } }\n"
             "    main-effects { R?.power = on }\n"
             "  }\n"
             "}\n"
             "task secure(R? : rack) {\n"
             "  subgoals { forall P? : part { P?.fastened = yes } }\n"
             "  go : turn(S? : switch)\n"
             "}\n"
             "problem all-fast { goal { forall P? : bolt where P?.mounted-in = rack-1 { P?.fastened = yes } } }\n");
  EXPECT_EQ(a.messages(), "");
  const Characteristic& sw = a.characteristic("switch");
  ASSERT_EQ(sw.constraints.size(), 1U);
  const Conditions& c = sw.constraints[0].conditions;
  ASSERT_EQ(c.foralls.size(), 2U);
  EXPECT_TRUE(c.foralls[0].precondition);
  EXPECT_FALSE(c.foralls[1].precondition);
  EXPECT_EQ(to_string(c.foralls[1]), "forall P? : part where P?.mounted-in = R? P?.open = yes { P?.fastened = yes }");
  EXPECT_EQ(c.preconditions.size(), 1U);  // the quantified condition is not a plain one
  EXPECT_EQ(c.foralls[1].over, a.model.characteristic("part"));
  EXPECT_EQ(c.foralls[1].range.size(), 2U);
  EXPECT_EQ(a.model.task("secure")->conditions.foralls.size(), 1U);
  ASSERT_EQ(a.model.problem("all-fast")->goal_foralls.size(), 1U);
  EXPECT_TRUE(a.model.problem("all-fast")->goal.empty());
  // The quantifier's variable is its own: not one of the scope's.
  EXPECT_EQ(sw.constraints[0].scope.count("P"), 0U);
}

TEST(SemaQuantified, UnknownCharacteristicAndPropertyAreReportedAtTheirText) {
  Analysed a(std::string(world) + "problem p { goal { forall P? : prt { P?.fastened = yes }\n"
                                  "  forall Q? : bolt { Q?.fastend = yes } } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_unknown_characteristic_suggest", "sema_unknown_property_suggest"})) << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(a.text(ds[0].range), "prt");
  EXPECT_EQ(ds[0].message, "unknown characteristic 'prt'; did you mean 'part'?");
  EXPECT_EQ(a.text(ds[1].range), "fastend");
}

TEST(SemaQuantified, EveryOtherVariableMustBeBoundOutside) {
  Analysed a(std::string(world) + "problem p { goal { forall P? : part where P?.mounted-in = R? { P?.fastened = yes } } }\n"
                                  "problem q { goal { X?.power = on  forall P? : part where P?.mounted-in = X? { P?.open = Y? } } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_forall_unbound", "sema_forall_unbound"})) << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(a.text(ds[0].range), "R?");
  EXPECT_EQ(a.where(ds[0].range), "7:59");
  EXPECT_EQ(a.text(ds[1].range), "Y?");  // X? is bound by the goal's other condition
}

TEST(SemaQuantified, NotAnEffectNorNestedNorOnAVariableOfTheScope) {
  Analysed a(std::string(world) +
             "characteristic switch : part {\n"
             "  on turn() {\n"
             "    subgoals { self.open = P?  forall P? : part { P?.fastened = yes } }\n"
             "    side-effects { forall Q? : part { Q?.fastened = no } }\n"
             "  }\n"
             "}\n"
             "problem p { init { forall P? : part { P?.open = no } }\n"
             "  goal { forall P? : part { forall Q? : part { Q?.open = no } } } }\n");
  EXPECT_EQ(a.ids(), (Ids{"sema_forall_variable_taken", "sema_forall_in_effect", "sema_forall_in_effect", "sema_forall_nested"}))
      << a.messages();
  const auto& ds = a.diags.diagnostics();
  EXPECT_EQ(a.text(ds[0].range), "P?");
  EXPECT_EQ(a.text(ds[1].range), "forall Q? : part { Q?.fastened = no }");
  EXPECT_EQ(a.text(ds[3].range), "forall Q? : part { Q?.open = no }");
}

TEST(SemaQuantified, SyntaxErrorsSayWhatWasExpected) {
  Analysed a(std::string(world) + "problem p { goal { forall part { P?.open = no } } }\n");
  ASSERT_FALSE(a.diags.diagnostics().empty());
  EXPECT_NE(a.messages().find("expected a variable such as 'P?' after 'forall'"), std::string::npos) << a.messages();
  Analysed b(std::string(world) + "problem p { goal { forall P? : part where P?.open = no P?.fastened = yes } }\n");
  ASSERT_FALSE(b.diags.diagnostics().empty());
  EXPECT_NE(b.messages().find("'{' and the conditions that hold for each"), std::string::npos) << b.messages();
}

}  // namespace
}  // namespace aip::model
