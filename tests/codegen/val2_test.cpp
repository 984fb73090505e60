// The val2 backend: every program for the PUMA-560 passes the VAL II checker, and the checker
// itself refuses what is wrong.
#include <gtest/gtest.h>

#include "codegen/generate.hpp"
#include "codegen/val2_check.hpp"

namespace aip::codegen {
namespace {

using testing::generate;
using testing::Val2Checker;
using translate::testing::translate_shipped;

std::string joined(const std::vector<std::string>& v) {
  std::string out;
  for (const std::string& s : v) out += s + "\n";
  return out;
}

TEST(Val2, EveryProgramForThePuma560PassesTheChecker) {
  for (const char* problem : {"replace-board-7", "replace-board-7-by-task", "replace-board-7-rack-off", "replace-boards-2-and-7"}) {
    SCOPED_TRACE(problem);
    auto t = translate_shipped("examples/replace-pcb", problem, "puma-560.aip", "puma-560");
    ASSERT_TRUE(t->result.accepted) << t->reasons();
    const std::string program = generate(*t, "val2");
    Val2Checker check;
    EXPECT_EQ(joined(check.check(program)), "") << program;
    EXPECT_GT(check.motions(), 5U);
    // Each primitive step is traced to its plan step and its .aip line.
    for (const auto& stage : t->result.stages) {
      for (int s : stage) {
        const std::string& name = t->result.plan.steps[static_cast<std::size_t>(s)].name;
        EXPECT_NE(program.find(" " + name + " "), std::string::npos) << name << "\n" << program;
      }
    }
    EXPECT_NE(program.find(".aip:"), std::string::npos);
  }
}

TEST(Val2, DefinesLocationsFromTheWorldsCoordinatesAndSlowsDownForFragileBoards) {
  auto t = translate_shipped("examples/replace-pcb", "replace-board-7-by-task", "puma-560.aip", "puma-560");
  ASSERT_TRUE(t->result.accepted);
  const std::string program = generate(*t, "val2");
  // replace-board-7-by-task, cut to VAL II's 15 characters.
  EXPECT_EQ(program.rfind(".PROGRAM replace.board.7()\n", 0), 0U) << program;
  // slot-3-front is at (2.05 m, 0.16 m, 1.2 m); slot-1-front, where no step goes, is not defined.
  EXPECT_NE(program.find("\tSET slot.3.front = TRANS(2050, 160, 1200, 0, 90, 0)\n"), std::string::npos) << program;
  EXPECT_EQ(program.find("slot.1.front"), std::string::npos) << program;
  // The board is pulled out by its depth, 0.16 m, slowly: it is fragile.
  EXPECT_NE(program.find("\tSPEED 20\t; board-7 is fragile\n\tDEPARTS 160\n"), std::string::npos) << program;
  EXPECT_NE(program.find("\tSPEED 20\t; board-8 is fragile\n\tDEPARTS -160\n"), std::string::npos) << program;
  // The switch is not fragile: its turn runs at the program's speed.
  EXPECT_NE(program.find("\tCLOSEI\n\tDRIVE 6, 90, 25\n"), std::string::npos) << program;
  // Options: the speeds.
  const std::string fast = generate(*t, "val2", {{"speed", "80"}, {"slow", "10"}});
  EXPECT_NE(fast.find("\tSPEED 80 ALWAYS\n"), std::string::npos);
  EXPECT_NE(fast.find("\tSPEED 10\t; board-7 is fragile\n"), std::string::npos);
}

TEST(Val2, AnAgentWithNoVal2InstructionsIsAnError) {
  auto t = translate_shipped("examples/replace-pcb", "replace-board-7", "dual-arm-robot.aip", "dual-arm-robot");
  ASSERT_TRUE(t->result.accepted);
  std::string errors;
  (void)generate(*t, "val2", {}, &errors);
  EXPECT_NE(errors.find("dual-arm-robot has no instruction for grasp in target val2"), std::string::npos) << errors;
}

TEST(Val2Checker, RefusesWhatIsNotValid) {
  const std::string head = ".PROGRAM p()\n\tSET a = TRANS(1, 2, 3, 0, 90, 0)\n";
  EXPECT_TRUE(Val2Checker().check(head + "\tAPPRO a, 50\n\tMOVES a\n\tCLOSEI\n\tOPENI\n.END\n").empty());
  auto says = [&](const std::string& body, const std::string& what) {
    const std::string errors = joined(Val2Checker().check(head + body));
    EXPECT_NE(errors.find(what), std::string::npos) << body << "\n" << errors;
  };
  says("\tMOVES b\n.END\n", "location 'b' is used before it is defined");
  says("\tMOVES a\n\tCLOSEI\n\tCLOSEI\n\tOPENI\n.END\n", "CLOSEI with the gripper closed");
  says("\tMOVES a\n\tCLOSEI\n.END\n", "still closed at the end");
  says("\tMOVES a\n\tOPENI\n\tOPENI\n.END\n", "OPENI with the gripper open");
  says("\tMOVES a\n\tJUMP a\n.END\n", "'JUMP' is not a statement");
  says("\tAPPRO a\n.END\n", "APPRO takes a location and a distance");
  says("\tDRIVE 7, 10, 25\n.END\n", "the joint is 1 to 6");
  says("\tSPEED 150\n\tMOVES a\n.END\n", "at most 100");
  says("\tMOVES a\n", "must end with .END");
  says("MOVES a\n.END\n", "indented with a tab");
  EXPECT_FALSE(Val2Checker().check(".PROGRAM bad-name()\n\tSET a = TRANS(1, 2, 3, 0, 90, 0)\n\tMOVES a\n.END\n").empty());
}

}  // namespace
}  // namespace aip::codegen
