// Physical validation: the shipped agents against the shipped plans' objects.
#include <gtest/gtest.h>

#include <algorithm>

#include "aip/translate/physical.hpp"
#include "planner/load.hpp"

namespace aip::translate {
namespace {

using planner::testing::load_text;

struct Verdict {
  bool planned = false;
  std::vector<Rejection> rejections;
};

// Plans `problem` of `example` and validates the plan for `agent` of agents/`agent_file`.
Verdict validate(const std::string& example, const std::string& problem, const std::string& agent_file,
                 const std::string& agent) {
  auto l = load_text("import \"" + example + "\"\nimport \"agents/" + agent_file + "\"\n");
  Verdict v;
  planner::Domain d(l->model);
  const model::Problem* pr = l->model.problem(problem);
  EXPECT_NE(pr, nullptr) << problem;
  if (!pr) return v;
  planner::World w = planner::make_world(d, *pr);
  planner::PlanResult r = planner::make_plan(d, w);
  v.planned = r.status == planner::PlanResult::Status::found;
  const model::Instance* a = nullptr;
  for (const model::Instance& x : l->model.instances) {
    if (x.name == agent) a = &x;
  }
  EXPECT_NE(a, nullptr) << agent;
  if (a && v.planned) v.rejections = physical_rejections(d, w, r.plan, *a);
  return v;
}

bool any_says(const std::vector<Rejection>& rs, const std::string& text) {
  return std::any_of(rs.begin(), rs.end(), [&](const Rejection& r) { return r.message.find(text) != std::string::npos; });
}

std::string all(const std::vector<Rejection>& rs) {
  std::string out;
  for (const Rejection& r : rs) out += r.message + "\n";
  return out;
}

TEST(Physical, TheHeavyPumpIsTooHeavyForThePuma560AndNotForTheCrew) {
  Verdict puma = validate("examples/replace-pump", "replace-pump-27", "puma-560.aip", "puma-560");
  ASSERT_TRUE(puma.planned);
  EXPECT_TRUE(any_says(puma.rejections, "puma-560 cannot grasp(pump-27): O?.mass <= self.payload fails (pump-27.mass = 14 kg, "
                                        "puma-560.payload = 2.5 kg)"))
      << all(puma.rejections);
  Verdict crew = validate("examples/replace-pump", "replace-pump-27", "crew.aip", "crew-expert");
  ASSERT_TRUE(crew.planned);
  EXPECT_TRUE(crew.rejections.empty()) << all(crew.rejections);
}

TEST(Physical, SmallFastenersAreBeyondTheGripperAndWithinTheThreeFingeredHand) {
  Verdict gripper = validate("examples/change-filter", "change-bfe-3", "puma-560.aip", "puma-560");
  ASSERT_TRUE(gripper.planned);
  EXPECT_TRUE(any_says(gripper.rejections, "rotate-ccw(bfe-screw-1")) << all(gripper.rejections);
  EXPECT_TRUE(any_says(gripper.rejections, "grip-width >= self.min-grip")) << all(gripper.rejections);
  Verdict hand = validate("examples/change-filter", "change-bfe-3", "dexterous-robot.aip", "dexterous-robot");
  ASSERT_TRUE(hand.planned);
  EXPECT_FALSE(any_says(hand.rejections, "bfe-screw")) << all(hand.rejections);
}

TEST(Physical, TheSimulatorIsNeverRejectedOnCapacity) {
  for (const auto& [example, problem] : std::vector<std::pair<std::string, std::string>>{
           {"examples/replace-pump", "replace-pump-27"}, {"examples/replace-pcb", "replace-board-7"},
           {"examples/change-filter", "change-bfe-3"}, {"examples/swap-oru", "swap-mbsu-1"}}) {
    Verdict v = validate(example, problem, "simulator.aip", "simulator");
    ASSERT_TRUE(v.planned) << problem;
    EXPECT_TRUE(v.rejections.empty()) << problem << "\n" << all(v.rejections);
  }
}

}  // namespace
}  // namespace aip::translate
