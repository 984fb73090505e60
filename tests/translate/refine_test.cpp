// Refinement for a mobile agent (docs/translation.md, "Refinement for a mobile agent"): the moves
// translation inserts where a procedure does not say how the agent gets to its work, the hold
// that keeps an agent from going where it must, and parts that go where their whole is carried.
#include <gtest/gtest.h>

#include <algorithm>

#include <fmt/format.h>

#include "translate/support.hpp"

namespace aip::translate {
namespace {

using testing::translate_text;
using testing::Translated;

std::vector<std::string> inserted(const Translated& t) { return testing::inserted_steps(t); }

// The stage a plan step is in, or -1.
int stage_of(const Translated& t, int step) {
  for (std::size_t k = 0; k < t.result.stages.size(); ++k) {
    const auto& st = t.result.stages[k];
    if (std::find(st.begin(), st.end(), step) != st.end()) return static_cast<int>(k);
  }
  return -1;
}

// `text` with `from` (which it holds) replaced by `to`.
std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

int step_named(const Translated& t, const std::string& name) {
  for (std::size_t i = 0; i < t.result.plan.steps.size(); ++i) {
    if (t.result.plan.steps[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

// Two valves 2 m apart, turned one after the other, by a crewmember of reach 0.7 m.
std::string two_sites(const std::string& start) {
  return fmt::format(R"(import "stdlib/objects"
import "stdlib/agents"
agent crew-x : crewmember {{ {} }}
object site-a : location {{ coordinates = (0 m, 0 m, 1 m) }}
object site-b : location {{ coordinates = (2 m, 0 m, 1 m) }}
object home : location {{ coordinates = (0 m, 3 m, 1 m) }}
object knob-a : physical-object {{ location = site-a   coordinates = (0 m, 0.1 m, 1 m)   mass = 0.1 kg   grip-width = 20 mm }}
object knob-b : physical-object {{ location = site-b   coordinates = (2 m, 0.1 m, 1 m)   mass = 0.1 kg   grip-width = 20 mm }}
task turns() {{
  a : rotate-cw(knob-a, 90 deg)
  b : rotate-cw(knob-b, 90 deg)
  a [<, m] b
}}
problem turn-both {{ perform turns() }}
)",
                     start);
}

TEST(Refine, AMoveIsInsertedBeforeAStepAwayFromWhereTheAgentIs) {
  auto t = translate_text(two_sites(""), "turn-both", "crew-x");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  // Its starting place unknown, the agent starts at the first valve and goes to the second.
  EXPECT_EQ(inserted(*t), std::vector<std::string>{"move-to site-b"});
  const int move = static_cast<int>(t->planned.plan.steps.size());
  ASSERT_EQ(t->result.stages.size(), 3U);
  EXPECT_EQ(stage_of(*t, move), 1);
  EXPECT_LT(stage_of(*t, step_named(*t, "rotate-cw-1")), stage_of(*t, move));
  EXPECT_GT(stage_of(*t, step_named(*t, "rotate-cw-2")), stage_of(*t, move));
  // The move is a subtask of the task, within it in both networks, and writes where the agent is.
  EXPECT_EQ(t->result.plan.steps[static_cast<std::size_t>(move)].parent, step_named(*t, "turns-1"));
  EXPECT_EQ(t->result.plan.network.size(), t->result.plan.steps.size());
  EXPECT_EQ(t->result.network.size(), t->result.plan.steps.size());
  const auto rel = t->result.network.get(static_cast<temporal::NodeId>(move), static_cast<temporal::NodeId>(step_named(*t, "rotate-cw-1")));
  EXPECT_TRUE(rel.contains(temporal::Base::after) || rel.contains(temporal::Base::met_by)) << temporal::to_string(rel);
  ASSERT_EQ(t->result.writes[1].size(), 1U);
  EXPECT_EQ(t->result.writes[1][0].step, move);
  EXPECT_EQ(t->result.span[static_cast<std::size_t>(step_named(*t, "turns-1"))], (std::pair<int, int>{0, 2}));
}

TEST(Refine, AnAgentThatStartsElsewhereMovesFirst) {
  auto t = translate_text(two_sites("location = home"), "turn-both", "crew-x");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  EXPECT_EQ(inserted(*t), (std::vector<std::string>{"move-to site-a", "move-to site-b"}));
  EXPECT_EQ(t->result.stages.size(), 4U);
}

TEST(Refine, AnAgentWithinReachOfTheNextSiteDoesNotMove) {
  const std::string text = replaced(two_sites(""), "(2 m, 0 m, 1 m)", "(0.5 m, 0 m, 1 m)");
  auto t = translate_text(text, "turn-both", "crew-x");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  EXPECT_TRUE(inserted(*t).empty());
}

TEST(Refine, AMountedArmIsNeverMoved) {
  const std::string text = replaced(two_sites(""), "agent crew-x : crewmember {  }",
               "agent crew-x : one-arm-robot, fixed-base, parallel-gripper { payload = 5 kg  reach = 3 m  force = 50 N  "
               "guarded-force = 5 N  torque = 5 Nm  base = (1 m, 0 m, 0 m)  can { rotate-cw, move-to } }");
  auto t = translate_text(text, "turn-both", "crew-x");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  EXPECT_TRUE(inserted(*t).empty());
}

// The spring door of a sensor held open while the old cartridge goes to the trash 1.43 m away.
constexpr const char* held_door = R"(import "stdlib/objects"
import "stdlib/agents"
import "agents/crew"
object site : location { coordinates = (0 m, 0 m, 1 m) }
object trash : location { coordinates = (1.43 m, 0 m, 1 m) }
object door-1 : physical-object { location = site   coordinates = (0 m, 0.1 m, 1 m)   mass = 0.3 kg   grip-width = 20 mm }
object cartridge-1 : physical-object { location = site   coordinates = (0 m, 0.1 m, 0.9 m)   mass = 0.2 kg   grip-width = 30 mm }
task discard() {
  hold : grasp(door-1)
  take : grasp(cartridge-1)
  carry : carry-to(cartridge-1, trash)
  drop : release(cartridge-1)
  let-go : release(door-1)
  hold [<, m] take   take [<, m] carry   carry [<, m] drop   drop [<, m] let-go
}
problem discard-cartridge { perform discard() }
)";

TEST(Refine, AnAgentHoldingSomethingCannotGoBeyondItsReachOfIt) {
  auto t = translate_text(held_door, "discard-cartridge", "crew-novice");
  EXPECT_FALSE(t->result.accepted);
  EXPECT_TRUE(t->says("takes crew-novice to trash, but crew-novice holds door-1 at site")) << t->reasons();
  EXPECT_TRUE(t->says("1.43 m away, beyond its reach of 0.70 m")) << t->reasons();
}

TEST(Refine, LettingGoFirstIsAccepted) {
  const std::string text = replaced(held_door, "carry [<, m] drop   drop [<, m] let-go",
                                    "take [<, m] let-go   let-go [<, m] carry   carry [<, m] drop");
  auto t = translate_text(text, "discard-cartridge", "crew-novice");
  EXPECT_TRUE(t->result.accepted) << t->reasons();
}

// A unit and its captive bolt, stowed together; the unit is carried to its site and bolted down.
constexpr const char* captive_bolt = R"(import "stdlib/objects"
import "stdlib/agents"
import "agents/crew"
object stowage : location { coordinates = (0 m, 3 m, 1 m) }
object site : location { coordinates = (0 m, 0 m, 1 m) }
object unit-1 : physical-object {
  parts = {unit-1-bolt}   location = stowage   coordinates = (0 m, 3 m, 1 m)   mass = 2 kg   grip-width = 50 mm
}
object unit-1-bolt : fastener { parent = unit-1   location = stowage   coordinates = (0 m, 3.25 m, 1.25 m)   fastened = no }
task install() {
  take : grasp(unit-1)
  carry : carry-to(unit-1, site)
  drop : release(unit-1)
  bolt : rotate-cw(unit-1-bolt, 1800 deg)
  take [<, m] carry   carry [<, m] drop   drop [<, m] bolt
}
problem install-unit { perform install() }
)";

TEST(Refine, APartGoesWhereItsWholeIsCarried) {
  auto t = translate_text(captive_bolt, "install-unit", "crew-novice");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  EXPECT_TRUE(inserted(*t).empty());  // no move back to the stowage to turn the bolt
  // The carry writes the bolt's place and its point, which keeps its offset from the unit's.
  const int carry = step_named(*t, "carry-to-1");
  const auto k = static_cast<std::size_t>(stage_of(*t, carry));
  std::string written;
  for (const StateWrite& w : t->result.writes[k]) {
    written += fmt::format("{}.{} = {}\n", model::to_string(t->domain->constants.value(w.fluent.args[0].id)),
                           t->domain->symbols.name(w.fluent.attr), model::to_string(t->domain->constants.value(w.value)));
  }
  EXPECT_NE(written.find("unit-1-bolt.location = site"), std::string::npos) << written;
  EXPECT_NE(written.find("unit-1-bolt.coordinates = (0 m, 0.25 m, 1.25 m)"), std::string::npos) << written;
}

}  // namespace
}  // namespace aip::translate
