// The code generators: the registry's option checking, and the english backend's procedures for
// agents of different skill and capacity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>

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

// Lines that are a numbered step (not a block title): `  1.4 Pull the failed board out 160 mm.`
std::size_t numbered_steps(const std::string& text) {
  std::istringstream in(text);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) {
    const std::size_t digits = line.find_first_not_of(' ');
    if (digits == std::string::npos || !std::isdigit(static_cast<unsigned char>(line[digits]))) continue;
    const std::size_t dot = line.find_first_not_of("0123456789", digits);
    if (dot == std::string::npos || line[dot] != '.' || dot + 1 >= line.size()) continue;
    const std::size_t sub = line.find_first_not_of("0123456789", dot + 1);
    n += sub != std::string::npos && sub > dot + 1 && line[sub] == ' ' ? 1 : 0;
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
  // A novice reads every action but a second going to where the crewmember is already.
  EXPECT_LE(numbered_steps(n), primitives) << n;
  EXPECT_GE(numbered_steps(n) + 3, primitives) << n;
  EXPECT_LT(numbered_steps(e), numbered_steps(n)) << e;
  // The expert's steps are the tasks' own sentences (`emit english` in stdlib/tasks.aip).
  EXPECT_NE(e.find(" Remove the failed pump.\n"), std::string::npos) << e;
  EXPECT_NE(n.find("1 (novice: every action as a step)"), std::string::npos) << n;
  // The level can be forced either way.
  EXPECT_EQ(numbered_steps(generate(*expert, "english", {{"level", "novice"}})), numbered_steps(n));
}

TEST(English, AnExpertProcedureIsShorterForAGoalProblemToo) {
  for (const auto& [example, problem] : std::vector<std::pair<std::string, std::string>>{
           {"examples/replace-pcb", "replace-board-7"}, {"examples/replace-pump", "replace-pump-27"}}) {
    auto novice = translate_shipped(example, problem, "crew.aip", "crew-novice");
    auto expert = translate_shipped(example, problem, "crew.aip", "crew-expert");
    ASSERT_TRUE(novice->result.accepted && expert->result.accepted) << problem;
    const std::string n = generate(*novice, "english"), e = generate(*expert, "english");
    EXPECT_LE(numbered_steps(e) * 3, numbered_steps(n) * 2) << n << e;
  }
}

TEST(English, HasTheHeaderOfACrewProcedure) {
  auto t = translate_shipped("examples/replace-pump", "replace-pump-27-by-task", "crew.aip", "crew-novice");
  ASSERT_TRUE(t->result.accepted);
  const std::string text = generate(*t, "english");
  std::size_t at = 0;
  for (const char* head : {"OBJECTIVE:\n  Replace the failed pump.", "LOCATION:\n  The pump power controller panel",
                           "DURATION:\n", "CREW:\n  1 (novice", "PARTS:\n", "TOOLS AND MATERIALS:\n", "PROCEDURE\n",
                           "CLOSEOUT", "END OF PROCEDURE"}) {
    const std::size_t found = text.find(head, at);
    ASSERT_NE(found, std::string::npos) << head << "\n" << text;
    at = found;
  }
  // Parts with their part numbers, tools from the fastener's `tool` and `torque-needed`.
  EXPECT_NE(text.find("The spare pump, P/N "), std::string::npos) << text;
  EXPECT_NE(text.find("3/8-inch drive ratchet with a 13 mm socket and a torque wrench, set to 20 N·m"), std::string::npos) << text;
  // The duration: the stages at the agent's action-time, 60 s, rounded up to five minutes.
  const double minutes = std::max(5.0, std::ceil(static_cast<double>(t->result.stages.size()) / 5.0) * 5.0);
  EXPECT_NE(text.find(fmt::format("DURATION:\n  {:g} minutes", minutes)), std::string::npos) << text;
  // Blocks by task, numbered with sub-steps.
  EXPECT_NE(text.find("\n1. POWER OFF THE LABORATORY LOW-TEMPERATURE LOOP\n"), std::string::npos) << text;
  EXPECT_NE(text.find("\n  1.1 "), std::string::npos) << text;
  EXPECT_NE(text.find("√ The laboratory low-temperature loop is powered off"), std::string::npos) << text;
}

// PARTS lists what the crewmember brings: the spare, never the unit in its mount that goes out.
TEST(English, PartsListTheSparesNotTheUnitsTheyReplace) {
  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> cases{
      {"examples/replace-pcb", "replace-board-7", "spare board, P/N AVB-0042", "The failed board"},
      {"examples/replace-pcb", "replace-board-7-by-task", "spare board, P/N AVB-0042", "The failed board"},
      {"examples/replace-pump", "replace-pump-27", "The spare pump, P/N", "The failed pump,"},
      {"examples/change-filter", "change-bfe-3", "The spare bacteria filter, P/N BFE", "The used bacteria filter"},
      {"examples/change-filter", "change-bfe-3-by-task", "The spare bacteria filter, P/N BFE", "The used bacteria filter"},
      {"examples/swap-oru", "swap-mbsu-1", "The spare MBSU, P/N MBSU", "The failed MBSU,"}};
  for (const auto& [example, problem, spare, failed] : cases) {
    auto t = translate_shipped(example, problem, "crew.aip", "crew-novice");
    ASSERT_TRUE(t->result.accepted) << problem << ": " << t->reasons();
    const std::string text = generate(*t, "english");
    const std::size_t from = text.find("PARTS:\n"), to = text.find("TOOLS AND MATERIALS:");
    ASSERT_NE(from, std::string::npos);
    ASSERT_NE(to, std::string::npos);
    const std::string parts = text.substr(from, to - from);
    EXPECT_NE(parts.find(spare), std::string::npos) << problem << "\n" << parts;
    EXPECT_EQ(parts.find(failed), std::string::npos) << problem << "\n" << parts;
  }
}

TEST(English, StatesTheModelsHazardsRightBeforeTheStepTheyConcern) {
  auto t = translate_shipped("examples/replace-pcb", "replace-board-7", "puma-560.aip", "puma-560");
  ASSERT_TRUE(t->result.accepted);
  const std::string text = generate(*t, "english");
  // stdlib powered-equipment's live-power warning and fragile-object's breakage caution, both
  // during push and pull: before the pull of board-7 (the rack's power is read by its conditions).
  const std::size_t warning = text.find("WARNING\n      Avionics rack 1 carries electrical power.");
  const std::size_t caution = text.find("CAUTION\n      The failed board is fragile: a force above 80 N can damage it.");
  const std::size_t pull = text.find("Pull the failed board");
  ASSERT_NE(warning, std::string::npos) << text;
  ASSERT_NE(caution, std::string::npos) << text;
  ASSERT_NE(pull, std::string::npos) << text;
  EXPECT_LT(warning, caution);
  EXPECT_LT(caution, pull);
  // No step between the warning and the pull: they come right before the step (the one number
  // counted is the pull's own, before its words).
  EXPECT_EQ(numbered_steps(text.substr(warning, pull - warning)), 1U) << text;
  // Board-9's caution comes before its push, not before the first grasp.
  const std::size_t caution9 = text.find("CAUTION\n      The second spare board is fragile");
  ASSERT_NE(caution9, std::string::npos) << text;
  EXPECT_EQ(numbered_steps(text.substr(caution9, text.find("Push the second spare board") - caution9)), 1U) << text;
  EXPECT_EQ(text.find("power switch is fragile"), std::string::npos) << text;  // a switch is not fragile
  // Once per hazard and object, and holding no action.
  EXPECT_EQ(text.find("WARNING", warning + 1), std::string::npos) << text;
  EXPECT_EQ(text.find("Confirm"), std::string::npos) << text;
  EXPECT_NE(text.find("√ The failed board is out of its mount"), std::string::npos) << text;
  // The PUMA-560 gives no English sentences: a step reads as its primitive and arguments.
  EXPECT_NE(text.find("rotate ccw the rack 1 power switch, 90°."), std::string::npos) << text;
  // A crewmember's come from `emit english` in stdlib/agents.aip.
  auto crew = translate_shipped("examples/replace-pcb", "replace-board-7", "crew.aip", "crew-novice");
  ASSERT_TRUE(crew->result.accepted);
  EXPECT_NE(generate(*crew, "english").find("rotate the rack 1 power switch counterclockwise 90°."), std::string::npos)
      << generate(*crew, "english");
}

// A library of its own words: no stdlib hazard, no `power-status`; the WARNING is the model's.
TEST(English, AHazardOfAnotherVocabularyIsStatedToo) {
  const std::string text =
      "import \"stdlib/objects\"\nimport \"agents/crew.aip\"\n"
      "characteristic heater : physical-object {\n"
      "  surface : symbol = scalding\n"
      "  hazard burn : warning during grasp while { self.surface = scalding }\n"
      "    \"{self} is hot enough to burn skin on contact.\"\n"
      "  hazard noted : note during release \"{self} weighs {self.mass}.\"\n"
      "}\n"
      "object bench : location { coordinates = (1 m, 0.3 m, 1 m) }\n"
      "object shelf : location { coordinates = (1.3 m, 0.3 m, 1 m) }\n"
      "object heater-1 : heater { location = bench  coordinates = (1 m, 0.3 m, 1 m)  mass = 1 kg  size = 0.1 m"
      "  grip-width = 40 mm }\n" +
      translate::testing::carry_task("move-it") + "problem p { perform move-it(heater-1, shelf) }\n";
  auto t = translate::testing::translate_text(text, "p", "crew-novice");
  ASSERT_TRUE(t->result.accepted);
  const std::string out = generate(*t, "english");
  // No display name: the object's name as words.
  const std::size_t warning = out.find("WARNING\n      Heater 1 is hot enough to burn skin on contact.");
  const std::size_t grasp = out.find("grasp heater 1");
  ASSERT_NE(warning, std::string::npos) << out;
  ASSERT_NE(grasp, std::string::npos) << out;
  EXPECT_EQ(numbered_steps(out.substr(warning, grasp - warning)), 1U) << out;
  const std::size_t note = out.find("NOTE\n      Heater 1 weighs 1 kg.");
  ASSERT_NE(note, std::string::npos) << out;
  EXPECT_EQ(numbered_steps(out.substr(note, out.find("Release heater 1") - note)), 1U) << out;
  EXPECT_EQ(out.find("CAUTION"), std::string::npos) << out;
  // The task has no `emit english`: its block reads its name and first argument.
  EXPECT_NE(out.find("1. MOVE IT HEATER 1\n"), std::string::npos) << out;
}

// Phrases and display names are the model's: a library of its own words gets its own.
TEST(English, ReadsTheModelsPhrasesAndDisplayNames) {
  const std::string text =
      "import \"stdlib/objects\"\nimport \"agents/crew.aip\"\n"
      "characteristic lamp : physical-object {\n"
      "  lit : bool = yes\n"
      "  phrase lit = no \"{self} is dark\"\n"
      "  phrase lit \"{self} is lit: {value}\"\n"
      "  on rotate-ccw(A?) { main-effects { self.lit = no } }\n"
      "}\n"
      "object bench : location { display = \"the work bench\"  coordinates = (1 m, 0.3 m, 1 m) }\n"
      "object lamp-4 : lamp { display = \"the reading lamp\"  location = bench  coordinates = (1 m, 0.3 m, 1 m)"
      "  mass = 1 kg  size = 0.1 m  grip-width = 40 mm }\n"
      "task dim(L? : lamp) {\n  emit english \"Dim {L?} for the night.\"\n  go : move-to(bench)\n"
      "  turn : rotate-ccw(L?, 45 deg)\n  go [<, m] turn\n}\n"
      "problem p { perform dim(lamp-4) }\n";
  auto t = translate::testing::translate_text(text, "p", "crew-novice");
  ASSERT_TRUE(t->result.accepted);
  const std::string out = generate(*t, "english");
  EXPECT_NE(out.find("DIM THE READING LAMP FOR THE NIGHT\n"), std::string::npos) << out;
  EXPECT_NE(out.find("OBJECTIVE:\n  Dim the reading lamp for the night.\n"), std::string::npos) << out;
  EXPECT_NE(out.find("LOCATION:\n  The work bench\n"), std::string::npos) << out;
  EXPECT_NE(out.find("Translate to the work bench."), std::string::npos) << out;
  EXPECT_NE(out.find("Rotate the reading lamp counterclockwise 45°."), std::string::npos) << out;
  EXPECT_NE(out.find("√ The reading lamp is dark\n"), std::string::npos) << out;
  for (const char* leak : {"lamp-4", "lit:", "rad"}) EXPECT_EQ(out.find(leak), std::string::npos) << leak << "\n" << out;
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

// The words of the model that are identifiers: names with a hyphen or a digit (board-7,
// power-status, attached-p), of objects, places, properties and characteristics.
std::vector<std::string> identifiers(const model::Model& m) {
  std::set<std::string> out;
  auto add = [&](const std::string& n) {
    if (n.find('-') != std::string::npos || std::any_of(n.begin(), n.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
      out.insert(n);
  };
  for (const model::Instance& i : m.instances) {
    add(i.name);
    for (const model::Property* p : i.properties) add(p->name);
  }
  for (const model::Characteristic& c : m.characteristics) add(c.name);
  return {out.begin(), out.end()};
}

// Whether `word` occurs in `text` as a whole word (not inside a longer name).
bool has_word(const std::string& text, const std::string& word) {
  auto part = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_'; };
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    const bool before = at > 0 && part(text[at - 1]);
    const bool after = at + word.size() < text.size() && part(text[at + word.size()]);
    if (!before && !after) return true;
  }
  return false;
}

// Issue 18's "done": the English of every shipped problem, for either crewmember, carries no model
// identifier, no radians, no coordinates, puts every WARNING, CAUTION and NOTE right before a step,
// never repeats a step, and ends with a closeout.
TEST(English, EveryShippedProblemReadsInTheAuthorsWords) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> shipped{
      {"examples/replace-pcb", {"replace-board-7", "replace-board-7-by-task", "replace-board-7-rack-off", "replace-boards-2-and-7"}},
      {"examples/replace-pump", {"replace-pump-27", "replace-pump-27-by-task"}},
      {"examples/change-filter", {"change-bfe-3", "change-bfe-3-by-task"}},
      {"examples/swap-oru", {"swap-mbsu-1", "swap-mbsu-1-by-task"}}};
  const std::regex coordinates(R"(\(-?[0-9.]+ m, )");
  for (const auto& [example, problems] : shipped) {
    for (const std::string& problem : problems) {
      for (const char* agent : {"crew-novice", "crew-expert"}) {
        auto t = translate_shipped(example, problem, "crew.aip", agent);
        ASSERT_TRUE(t->result.accepted) << problem << " " << agent << ": " << t->reasons();
        const std::string text = generate(*t, "english");
        const std::string what = problem + " for " + agent + ":\n" + text;
        for (const std::string& id : identifiers(t->loaded->model)) EXPECT_FALSE(has_word(text, id)) << id << " in " << what;
        EXPECT_FALSE(has_word(text, "rad")) << what;
        EXPECT_FALSE(std::regex_search(text, coordinates)) << what;
        EXPECT_NE(text.find("CLOSEOUT"), std::string::npos) << what;
        // Each level word is followed, after its indented text, by a step or another level word.
        std::istringstream in(text);
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);) lines.push_back(line);
        std::string previous;
        for (std::size_t i = 0; i < lines.size(); ++i) {
          const std::string& l = lines[i];
          if (l == "    WARNING" || l == "    CAUTION" || l == "    NOTE") {
            std::size_t j = i + 1;
            while (j < lines.size() && (lines[j].rfind("      ", 0) == 0 || lines[j].empty())) ++j;
            ASSERT_LT(j, lines.size()) << what;
            const std::string& next = lines[j];
            const bool level = next == "    WARNING" || next == "    CAUTION" || next == "    NOTE";
            EXPECT_TRUE(level || numbered_steps(next + "\n") == 1) << "after line " << i << ": '" << next << "' in " << what;
          }
          // No step said twice in a row.
          if (numbered_steps(l + "\n") == 1) {
            const std::string words = l.substr(l.find(' ', l.find_first_not_of(' ')) + 1);
            EXPECT_NE(words, previous) << what;
            previous = words;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace aip::codegen
