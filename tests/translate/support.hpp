// Planning a shipped problem and translating its plan for a shipped agent, for the tests.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "aip/translate/translate.hpp"
#include "planner/load.hpp"

namespace aip::translate::testing {

struct Translated {
  std::unique_ptr<planner::testing::Loaded> loaded;
  std::unique_ptr<planner::Domain> domain;
  planner::World world;
  planner::PlanResult planned;
  AgentPlan result;
  [[nodiscard]] std::string reasons() const {
    std::string out;
    for (const Rejection& r : result.rejections) out += r.message + "\n";
    return out;
  }
  [[nodiscard]] bool says(const std::string& text) const { return reasons().find(text) != std::string::npos; }
};

/// The text of a task `name(O? : physical-object, T? : location)`: grasp O?, carry it to T? and
/// release it, one after the other.
inline std::string carry_task(const std::string& name) {
  return "task " + name +
         "(O? : physical-object, T? : location) {\n"
         "  take : grasp(O?)\n  carry : carry-to(O?, T?)\n  drop : release(O?)\n"
         "  take [<, m] carry   carry [<, m] drop\n}\n";
}

/// Loads `text` (which imports what it needs), plans `problem` and translates the plan for `agent`.
inline std::unique_ptr<Translated> translate_text(const std::string& text, const std::string& problem,
                                                  const std::string& agent, const TranslateOptions& options = {}) {
  auto t = std::make_unique<Translated>();
  t->loaded = planner::testing::load_text(text);
  t->domain = std::make_unique<planner::Domain>(t->loaded->model);
  const model::Problem* pr = t->loaded->model.problem(problem);
  EXPECT_NE(pr, nullptr) << problem;
  if (!pr) return t;
  t->world = planner::make_world(*t->domain, *pr);
  t->planned = planner::make_plan(*t->domain, t->world);
  EXPECT_EQ(t->planned.status, planner::PlanResult::Status::found) << problem << ": " << t->planned.failure;
  const model::Instance* a = t->loaded->model.instance(agent);
  EXPECT_NE(a, nullptr) << agent;
  if (!a || t->planned.status != planner::PlanResult::Status::found) return t;
  t->result = translate(*t->domain, t->world, t->planned.plan, *a, options);
  return t;
}

/// The same for a shipped example (`examples/replace-pump`) and agent file (`crew.aip`).
inline std::unique_ptr<Translated> translate_shipped(const std::string& example, const std::string& problem,
                                                     const std::string& agent_file, const std::string& agent,
                                                     const TranslateOptions& options = {}) {
  return translate_text("import \"" + example + "\"\nimport \"agents/" + agent_file + "\"\n", problem, agent, options);
}

}  // namespace aip::translate::testing
