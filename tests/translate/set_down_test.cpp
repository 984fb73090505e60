// Setting a held object down (docs/translation.md, "Setting a held object down"): where one
// hand would have to hold two things, or a move would leave a held object behind, translation
// carries it to the stowage the model declares (role `stowage`), releases it, and takes it up
// again before the next step on it; never when the plan can be done without, and never where the
// agent cannot reach the stowage or carry the object.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>

#include <fmt/format.h>

#include "translate/support.hpp"

namespace aip::translate {
namespace {

using testing::translate_text;
using testing::Translated;

std::vector<std::string> inserted(const Translated& t) { return testing::inserted_steps(t); }

// The stage of the step whose call is `call` (`grasp(bfe-3)`), or -1.
int stage_of(const Translated& t, const std::string& call) {
  for (std::size_t k = 0; k < t.result.stages.size(); ++k) {
    for (int s : t.result.stages[k]) {
      if (planner::call_text(*t.domain, t.result.plan, t.result.plan.steps[static_cast<std::size_t>(s)]) == call) {
        return static_cast<int>(k);
      }
    }
  }
  return -1;
}

std::string read_source(const std::string& path) {
  std::ifstream in(std::string(AIP_SOURCE_DIR) + "/" + path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A one-armed crewmember: the fan-filter change with one hand.
const char* const one_armed = R"(
agent one-armed-crew : crewmember {
  arms = 1
  hands = 1
}
)";

TEST(SetDown, AOneArmedCrewmemberChangesTheFilterBySettingTheCoverDown) {
  const std::string text = read_source("examples/change-filter.aip") + "import \"stdlib/agents\"\n" + one_armed;
  for (Method method : {Method::endpoint, Method::closure}) {
    TranslateOptions options;
    options.method = method;
    auto t = translate_text(text, "change-bfe-3", "one-armed-crew", options);
    ASSERT_TRUE(t->result.accepted) << to_string(method) << ": " << t->reasons();
    const std::vector<std::string> in = inserted(*t);
    for (const char* want : {"carry-to bfe-cover bfe-cover-park", "release bfe-cover", "grasp bfe-cover",
                             "carry-to bfe-cover bfe-cover-front"}) {
      EXPECT_NE(std::find(in.begin(), in.end(), want), in.end()) << to_string(method) << ": " << want;
    }
    // The cover goes down before the hand takes the old filter, and comes back before it goes on.
    const int down = stage_of(*t, "carry-to(bfe-cover, bfe-cover-park)");
    const int back = stage_of(*t, "carry-to(bfe-cover, bfe-cover-front)");
    EXPECT_LT(stage_of(*t, "pull(bfe-cover, 0.1 m)"), down);
    EXPECT_LT(down, stage_of(*t, "grasp(bfe-3)"));
    EXPECT_LT(stage_of(*t, "release(bfe-14)"), back);
    EXPECT_LT(back, stage_of(*t, "push(bfe-cover, 0.1 m)"));
    // One hand: one step per stage.
    for (const auto& stage : t->result.stages) EXPECT_EQ(stage.size(), 1U);
  }
  // The task form parks the cover itself: nothing to set down.
  auto by_task = translate_text(text, "change-bfe-3-by-task", "one-armed-crew");
  ASSERT_TRUE(by_task->result.accepted) << by_task->reasons();
  for (const std::string& s : inserted(*by_task)) EXPECT_EQ(s.rfind("move-to", 0), 0U) << s;
}

TEST(SetDown, WithoutAStowageTheOneArmedCrewmemberIsRejectedForItsHand) {
  std::string text = read_source("examples/change-filter.aip");
  const std::string line = "  stow-at = bfe-cover-park\n";
  const std::size_t at = text.find(line);
  ASSERT_NE(at, std::string::npos);
  text.erase(at, line.size());
  auto t = translate_text(text + "import \"stdlib/agents\"\n" + one_armed, "change-bfe-3", "one-armed-crew");
  EXPECT_FALSE(t->result.accepted);
  EXPECT_TRUE(t->says("self.holding = nil fails (one-armed-crew.holding = bfe-cover")) << t->reasons();
}

// A lid held while a knob beside it is turned, for an arm bolted down before the bench (the
// PUMA-560's mount and reach); `tray` is where the lid may be set down.
std::string lid_and_knob(const std::string& tray, const std::string& agent_file = "puma-560") {
  return "import \"stdlib/objects\"\nimport \"agents/" + agent_file + "\"\n" +
         testing::lid_and_knob("(2.3 m, 0.75 m, 1.0 m)", "(2.35 m, 0.8 m, 1.0 m)", tray);
}

TEST(SetDown, AFixedArmSetsTheLidDownWithinItsReachAndTakesItUpAgain) {
  auto t = translate_text(lid_and_knob("(2.0 m, 1.3 m, 1.0 m)"), "lid-and-knob", "puma-560");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  EXPECT_EQ(inserted(*t), (std::vector<std::string>{"carry-to lid tray", "release lid", "grasp lid", "carry-to lid bench"}));
  // grasp, [carry to the tray, release], turn, [grasp, carry back], release: seven stages.
  ASSERT_EQ(t->result.stages.size(), 7U);
  EXPECT_EQ(stage_of(*t, "rotate-cw(knob, 90°)"), 3);
  // The inserted steps are steps of the agent's plan: named after the plan's own, subtasks of
  // the task, within its span, and related to every other step in both networks.
  const std::size_t planned = t->planned.plan.steps.size();
  ASSERT_EQ(t->result.plan.steps.size(), planned + 4);
  std::vector<std::string> names;
  for (std::size_t s = planned; s < t->result.plan.steps.size(); ++s) {
    const planner::PlanStep& step = t->result.plan.steps[s];
    names.push_back(step.name);
    ASSERT_GE(step.parent, 0);
    EXPECT_EQ(t->result.plan.steps[static_cast<std::size_t>(step.parent)].name, "hold-and-turn-1");
    const auto parent = t->result.span[static_cast<std::size_t>(step.parent)];
    EXPECT_LE(parent.first, t->result.span[s].first);
    EXPECT_GE(parent.second, t->result.span[s].second);
    for (std::size_t j = 2; j < t->result.plan.steps.size(); ++j) {
      if (j == s) continue;
      EXPECT_FALSE(t->result.network.get(static_cast<temporal::NodeId>(s), static_cast<temporal::NodeId>(j)).is_universal())
          << step.name << " and " << t->result.plan.steps[j].name;
    }
  }
  EXPECT_EQ(names, (std::vector<std::string>{"carry-to-1", "release-2", "grasp-2", "carry-to-2"}));
  // The world at the end: the lid back on the bench, released; the knob turned.
  planner::State end = t->world.initial;
  for (const auto& stage : t->result.writes) {
    for (const StateWrite& w : stage) end.set(w.fluent, w.value);
  }
  const planner::ConstId lid = t->domain->constants.object(t->loaded->model.instance("lid"));
  const planner::ConstId bench = t->domain->constants.object(t->loaded->model.instance("bench"));
  EXPECT_EQ(end.get(planner::Fluent{t->domain->symbols.intern("location"), {planner::Term::constant(lid)}}), bench);
}

TEST(SetDown, AStowageBeyondAFixedArmsReachIsNoWayOut) {
  auto t = translate_text(lid_and_knob("(4.0 m, 0.75 m, 1.0 m)"), "lid-and-knob", "puma-560");
  EXPECT_FALSE(t->result.accepted);
  EXPECT_TRUE(t->says("puma-560 cannot rotate-cw(knob, 90°) then: self.holding = nil fails")) << t->reasons();
}

TEST(SetDown, NothingIsSetDownWhereTheAgentHasAHandFree) {
  auto t = translate_text(lid_and_knob("(2.0 m, 1.3 m, 1.0 m)", "dual-arm-robot"), "lid-and-knob", "dual-arm-robot");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  for (const std::string& s : inserted(*t)) EXPECT_EQ(s.rfind("move-to", 0), 0U) << s;
}

}  // namespace
}  // namespace aip::translate
