// Planning a shipped problem and translating its plan for a shipped agent, for the tests.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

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

/// Objects for `lid-and-knob`: a lid on the bench, held while a knob beside it is turned, with
/// `tray` as its stowage; each argument a point as the language writes it, `(2.3 m, 0.75 m, 1 m)`.
inline std::string lid_and_knob(const std::string& bench, const std::string& knob, const std::string& tray) {
  return "object bench : location { coordinates = " + bench + " }\n"
         "object tray : location { coordinates = " + tray + " }\n"
         "object lid : physical-object { location = bench   coordinates = " + bench +
         "   mass = 0.2 kg   grip-width = 20 mm   stow-at = tray }\n"
         "object knob : physical-object { location = bench   coordinates = " + knob +
         "   mass = 0.1 kg   grip-width = 20 mm }\n"
         "task hold-and-turn() {\n"
         "  take : grasp(lid)\n  turn : rotate-cw(knob, 90 deg)\n  drop : release(lid)\n"
         "  take [<, m] turn\n  turn [<, m] drop\n}\n"
         "problem lid-and-knob { perform hold-and-turn() }\n";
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

/// The steps translation inserted into the agent's plan, in the order of their stages, each as
/// its primitive and arguments: `move-to site-b`, `carry-to lid tray`.
inline std::vector<std::string> inserted_steps(const Translated& t) {
  std::vector<std::string> out;
  const std::size_t planned = t.planned.plan.steps.size();
  for (const auto& stage : t.result.stages) {
    for (int s : stage) {
      if (static_cast<std::size_t>(s) < planned) continue;
      const planner::PlanStep& step = t.result.plan.steps[static_cast<std::size_t>(s)];
      std::string call = step.primitive ? step.primitive->name : "?";
      for (const planner::Term& a : step.args) call += a.is_var() ? " ?" : " " + model::to_string(t.domain->constants.value(a.id));
      out.push_back(call);
    }
  }
  return out;
}

}  // namespace aip::translate::testing
