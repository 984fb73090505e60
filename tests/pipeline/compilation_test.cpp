// The compilation: load once (with the shipped agents only when needed), choose, plan, translate,
// generate, and every failure a diagnostic.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "aip/pipeline/compilation.hpp"

namespace aip::pipeline {
namespace {

Options options() {
  Options o;
  o.data_root = AIP_SOURCE_DIR;
  o.sema.include_dirs = {AIP_SOURCE_DIR};
  return o;
}

std::string example(const std::string& name) { return std::string(AIP_SOURCE_DIR) + "/examples/" + name; }

std::string messages(const Compilation& c) {
  std::string out;
  for (const diag::Diagnostic& d : c.diagnostics().diagnostics()) out += d.message + "\n";
  return out;
}

bool loaded_file(const Compilation& c, const std::string& suffix) {
  return std::any_of(c.model().files.begin(), c.model().files.end(), [&](const std::string& f) { return f.ends_with(suffix); });
}

TEST(Compilation, ShippedAgentsAreAnalysedOnlyWhenTheFilesLackTheAgent) {
  Compilation plain(options());
  ASSERT_TRUE(plain.load({example("replace-pcb.aip")})) << messages(plain);
  EXPECT_FALSE(loaded_file(plain, "agents/puma-560.aip"));
  EXPECT_EQ(plain.agent("puma-560"), nullptr);
  EXPECT_NE(messages(plain).find("no agent named 'puma-560'"), std::string::npos) << messages(plain);

  Compilation wanting(options());
  ASSERT_TRUE(wanting.load({example("replace-pcb.aip")}, AgentNeed::named("puma-560"))) << messages(wanting);
  EXPECT_TRUE(loaded_file(wanting, "agents/puma-560.aip"));
  ASSERT_NE(wanting.agent("puma-560"), nullptr);

  // A file that defines the agent itself gets no shipped ones.
  Compilation own(options());
  ASSERT_TRUE(own.load_text("own.aip", R"(import "stdlib/agents"
agent my-arm : one-arm-robot, parallel-gripper { payload = 1 kg  reach = 1 m }
)", AgentNeed::named("my-arm"))) << messages(own);
  EXPECT_FALSE(loaded_file(own, "agents/puma-560.aip"));
  EXPECT_EQ(own.agents().size(), 1U);
}

TEST(Compilation, LoadsOnce) {
  Compilation c(options());
  ASSERT_TRUE(c.load({example("replace-pcb.aip")}));
  const std::size_t files = c.sources().size();
  EXPECT_FALSE(c.load({example("replace-pump.aip")}));
  EXPECT_EQ(c.sources().size(), files);
}

TEST(Compilation, ChoosesAProblemByNameWithASuggestion) {
  Compilation c(options());
  ASSERT_TRUE(c.load({example("replace-pcb.aip")}));
  EXPECT_NE(c.problem("replace-board-7"), nullptr);
  EXPECT_EQ(c.problem("replace-bord-7"), nullptr);
  EXPECT_NE(messages(c).find("did you mean 'replace-board-7'?"), std::string::npos) << messages(c);
  EXPECT_EQ(c.problem(""), nullptr);  // the file defines several
  EXPECT_NE(messages(c).find("choose one with --problem"), std::string::npos) << messages(c);
}

TEST(Compilation, PlansTranslatesAndGeneratesTheFlagshipProcedure) {
  Compilation c(options());
  ASSERT_TRUE(c.load({example("replace-pcb.aip")}, AgentNeed::named("puma-560"))) << messages(c);
  const model::Problem* problem = c.problem("replace-board-7");
  ASSERT_NE(problem, nullptr);
  const Planned& planned = c.plan(*problem);
  ASSERT_TRUE(planned.found()) << planned.result.failure;
  const model::Instance* puma = c.agent("puma-560");
  ASSERT_NE(puma, nullptr);
  const Translation& t = c.translate(planned, *puma, {});
  ASSERT_TRUE(t.accepted()) << messages(c);
  const codegen::Plugin* val2 = c.target("val2");
  ASSERT_NE(val2, nullptr);
  const std::optional<codegen::OptionValues> o = c.target_options(*val2, {"speed=40"});
  ASSERT_TRUE(o);
  const std::optional<codegen::Output> program = c.generate(t, *val2, *o);
  ASSERT_TRUE(program) << messages(c);
  EXPECT_NE(program->text.find(".PROGRAM "), std::string::npos);
  EXPECT_NE(program->text.find("SPEED 40 ALWAYS"), std::string::npos) << program->text;
  EXPECT_FALSE(c.diagnostics().has_errors()) << messages(c);

  // The plan alone goes through the registry too, to a backend that writes plan documents.
  const codegen::Plugin* json = c.target("json");
  ASSERT_NE(json, nullptr);
  const std::optional<codegen::Output> doc = c.generate(planned, *json, {});
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->text.rfind("{", 0), 0U);
  EXPECT_FALSE(c.generate(planned, *val2, *o));
  EXPECT_NE(messages(c).find("target val2 does not write the plan document"), std::string::npos) << messages(c);
}

TEST(Compilation, ARejectionIsReportedAtTheStepAndHasNoProgram) {
  Compilation c(options());
  ASSERT_TRUE(c.load({example("replace-pump.aip")}, AgentNeed::named("puma-560"))) << messages(c);
  const model::Problem* problem = c.problem("replace-pump-27");
  ASSERT_NE(problem, nullptr);
  const Planned& planned = c.plan(*problem);
  ASSERT_TRUE(planned.found());
  const Translation& quiet = c.translate(planned, *c.agent("puma-560"), {}, Report::quiet);
  EXPECT_FALSE(quiet.accepted());
  EXPECT_FALSE(c.diagnostics().has_errors());
  const Translation& t = c.translate(planned, *c.agent("puma-560"), {});
  EXPECT_FALSE(t.accepted());
  ASSERT_TRUE(c.diagnostics().has_errors());
  const diag::Diagnostic& first = c.diagnostics().diagnostics().front();
  EXPECT_EQ(first.id, diag::DiagId::translate_rejected);
  EXPECT_TRUE(first.range.valid());
  EXPECT_FALSE(first.notes.empty());
  EXPECT_FALSE(c.generate(t, *c.target("val2"), {}));
  EXPECT_NE(messages(c).find("puma-560 was rejected for 'replace-pump-27'"), std::string::npos) << messages(c);
}

TEST(Compilation, AnUnknownTargetIsSuggested) {
  Compilation c(options());
  EXPECT_EQ(c.target("val3"), nullptr);
  EXPECT_NE(messages(c).find("did you mean 'val2'?"), std::string::npos) << messages(c);
  const codegen::Plugin* english = c.target("english");
  ASSERT_NE(english, nullptr);
  EXPECT_FALSE(c.target_options(*english, {"level"}));
  EXPECT_FALSE(c.target_options(*english, {"level=master"}));
}

}  // namespace
}  // namespace aip::pipeline
