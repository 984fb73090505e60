// The load shared by the hands that carry an object, and the bindings report naming only
// objects of the kind the plan uses a variable as.
#include <gtest/gtest.h>

#include <algorithm>

#include "translate/support.hpp"

namespace aip::translate {
namespace {

using testing::translate_shipped;
using testing::translate_text;

std::string crate(const std::string& mass) {
  return R"(import "stdlib/objects"
import "agents/dual-arm-robot"
object bench : location { coordinates = (0 m, 0 m, 1 m) }
object shelf : location { coordinates = (0.3 m, 0 m, 1 m) }
object box : physical-object { location = bench   mass = )" + mass + R"(   grip-width = 40 mm   hands-needed = 2 }
problem move-box { perform shift(box, shelf) }
)" + testing::carry_task("shift");
}

TEST(SharedLoad, TwoArmsOfTenKilogramsCarryAFifteenKilogramObjectTogether) {
  auto light = translate_text(crate("15 kg"), "move-box", "dual-arm-robot");
  EXPECT_TRUE(light->result.accepted) << light->reasons();
  auto heavy = translate_text(crate("25 kg"), "move-box", "dual-arm-robot");
  EXPECT_FALSE(heavy->result.accepted);
  EXPECT_TRUE(heavy->says("dual-arm-robot cannot grasp(box): O?.mass <= self.payload fails (box.mass = 25 kg, "
                          "dual-arm-robot.payload = 10 kg per arm × 2 hands)"))
      << heavy->reasons();
}

TEST(BindingsReport, OnlyVariablesAStepUsesAreBoundAndOnlyToObjectsOfTheKindThePlanUsesThemAs) {
  // The task form reads `pump-27.fastener` in a condition the plan resolved otherwise: no step
  // uses that variable, so it is not bound (it was reported with a place and agents).
  auto by_task = translate_shipped("examples/replace-pump", "replace-pump-27-by-task", "crew.aip", "crew-novice");
  ASSERT_TRUE(by_task->result.accepted) << by_task->reasons();
  for (const Binding& b : by_task->result.bindings) EXPECT_NE(b.name, "pump-27.fastener");
  for (const char* agent : {"crew-novice", "simulator"}) {
    const std::string file = std::string(agent) == "simulator" ? "simulator.aip" : "crew.aip";
    auto t = translate_shipped("examples/replace-pump", "replace-pump-27-by-task", file, agent);
    ASSERT_TRUE(t->result.accepted) << t->reasons();
    const planner::Domain& d = *t->domain;
    for (const Binding& b : t->result.bindings) {
      std::vector<planner::ConstId> all = b.alternatives;
      all.push_back(b.value);
      for (planner::ConstId c : all) {
        const model::Instance* o = d.constants.value(c).object;
        ASSERT_NE(o, nullptr) << b.name;
        EXPECT_FALSE(o->is_agent) << b.name << " = " << o->name;
        if (b.name.ends_with(".fastener")) {
          EXPECT_TRUE(o->has(t->loaded->model.characteristic("fastener"))) << b.name << " = " << o->name;
        }
      }
    }
  }
}

}  // namespace
}  // namespace aip::translate
