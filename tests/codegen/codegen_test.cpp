// The code generators: the registry's option checking, and the english backend's procedures for
// agents of different skill and capacity.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "aip/codegen/codegen.hpp"
#include "codegen/generate.hpp"

namespace aip::codegen {
namespace {

using testing::generate;
using translate::testing::translate_shipped;

TEST(Registry, ListsEveryBuiltInBackendWithItsOptions) {
  const Registry& r = registry();
  for (const char* key : {"json", "dot", "english"}) EXPECT_NE(r.find(key), nullptr) << key;
  EXPECT_EQ(r.find("nothing"), nullptr);
  const std::string text = describe(r);
  EXPECT_NE(text.find("-O level=auto|novice|expert"), std::string::npos) << text;
  EXPECT_NE(text.find("-O trace=flag"), std::string::npos) << text;
}

TEST(Registry, ChecksOptionsAgainstTheirTypes) {
  const Plugin& english = *registry().find("english");
  OptionValues v;
  std::string error;
  ASSERT_TRUE(Registry::check_options(english, {}, v, error)) << error;
  EXPECT_EQ(v.text("level"), "auto");  // the default
  EXPECT_FALSE(v.flag("trace"));
  ASSERT_TRUE(Registry::check_options(english, {{"level", "expert"}, {"trace", "yes"}}, v, error)) << error;
  EXPECT_EQ(v.text("level"), "expert");
  EXPECT_TRUE(v.flag("trace"));
  EXPECT_FALSE(Registry::check_options(english, {{"level", "master"}}, v, error));
  EXPECT_NE(error.find("one of auto, novice, expert"), std::string::npos) << error;
  EXPECT_FALSE(Registry::check_options(english, {{"trace", "maybe"}}, v, error));
  EXPECT_NE(error.find("yes or no"), std::string::npos) << error;
  EXPECT_FALSE(Registry::check_options(english, {{"colour", "red"}}, v, error));
  EXPECT_NE(error.find("no option 'colour'"), std::string::npos) << error;
  Plugin numeric{"n", "n", "n", ".n", {{"speed", OptionSpec::Type::number, "10", {}, "mm/s"}}, nullptr, {Document::program}, {}};
  EXPECT_TRUE(Registry::check_options(numeric, {{"speed", "2.5"}}, v, error));
  EXPECT_DOUBLE_EQ(v.number("speed"), 2.5);
  EXPECT_FALSE(Registry::check_options(numeric, {{"speed", "fast"}}, v, error));
}

// Lines that start with a step number: `  4. Pull board-7 out 160 mm.`
std::size_t numbered_steps(const std::string& text) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    const std::size_t digits = line.find_first_not_of(' ');
    if (digits == std::string::npos || !std::isdigit(static_cast<unsigned char>(line[digits]))) continue;
    const std::size_t dot = line.find_first_not_of("0123456789", digits);
    n += dot != std::string::npos && line.compare(dot, 2, ". ") == 0 ? 1 : 0;
  }
  return n;
}

TEST(English, AnExpertReadsTasksWhereANoviceReadsEveryAction) {
  auto novice = translate_shipped("examples/replace-pump", "replace-pump-27-by-task", "crew.aip", "crew-novice");
  auto expert = translate_shipped("examples/replace-pump", "replace-pump-27-by-task", "crew.aip", "crew-expert");
  ASSERT_TRUE(novice->result.accepted && expert->result.accepted);
  const std::string n = generate(*novice, "english"), e = generate(*expert, "english");
  std::size_t primitives = 0;
  for (const auto& stage : novice->result.stages) primitives += stage.size();
  EXPECT_EQ(numbered_steps(n), primitives) << n;
  EXPECT_LT(numbered_steps(e), numbered_steps(n)) << e;
  EXPECT_NE(e.find("Remove pump-27."), std::string::npos) << e;
  EXPECT_NE(n.find("(novice: every action as a step)"), std::string::npos);
  // The level can be forced either way.
  EXPECT_EQ(numbered_steps(generate(*expert, "english", {{"level", "novice"}})), primitives);
}

TEST(English, WarnsOfPowerBeforeTheStepThatNeedsItOffAndCautionsOfFragileObjects) {
  auto t = translate_shipped("examples/replace-pcb", "replace-board-7", "puma-560.aip", "puma-560");
  ASSERT_TRUE(t->result.accepted);
  const std::string text = generate(*t, "english");
  const std::size_t warning = text.find("WARNING\n  Rack-1 is powered equipment");
  const std::size_t pull = text.find("Pull board-7");
  ASSERT_NE(warning, std::string::npos) << text;
  ASSERT_NE(pull, std::string::npos) << text;
  EXPECT_LT(warning, pull);
  // No other step lies between them: the warning is right before the step.
  EXPECT_EQ(numbered_steps(text.substr(warning, pull - warning)), 1U) << text;
  EXPECT_NE(text.find("CAUTION\n  Board-7 is fragile: apply no more than 80 N to it."), std::string::npos) << text;
  EXPECT_EQ(text.find("Rack-1-switch is fragile"), std::string::npos) << text;  // a switch is not fragile
  EXPECT_NE(text.find("√ board-7 attached-p: no"), std::string::npos) << text;
  // The PUMA-560 gives no English sentences: a step reads as its primitive and arguments.
  EXPECT_NE(text.find("Rotate ccw rack-1-switch, 90°."), std::string::npos) << text;
  // A crewmember's come from `emit english` in stdlib/agents.aip.
  auto crew = translate_shipped("examples/replace-pcb", "replace-board-7", "crew.aip", "crew-novice");
  ASSERT_TRUE(crew->result.accepted);
  EXPECT_NE(generate(*crew, "english").find("Rotate rack-1-switch counterclockwise 90°."), std::string::npos);
}

TEST(English, SpellsOutConcurrencyOnlyForAnAgentWithTwoHands) {
  auto puma = translate_shipped("examples/replace-pcb", "replace-board-7", "puma-560.aip", "puma-560");
  // The two bolts of the switching unit, side by side, may be turned at once.
  auto crew = translate_shipped("examples/swap-oru", "swap-mbsu-1-by-task", "crew.aip", "crew-novice");
  ASSERT_TRUE(puma->result.accepted && crew->result.accepted);
  EXPECT_EQ(generate(*puma, "english").find("may be done at the same time"), std::string::npos);
  const std::string text = generate(*crew, "english");
  const bool concurrent = std::any_of(crew->result.stages.begin(), crew->result.stages.end(), [](const auto& s) { return s.size() > 1; });
  ASSERT_TRUE(concurrent);
  EXPECT_NE(text.find("may be done at the same time (one with each hand)"), std::string::npos) << text;
}

}  // namespace
}  // namespace aip::codegen
