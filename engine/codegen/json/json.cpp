// The json backend: the agent-independent plan and its translation for one agent as one document.
#include "aip/codegen/json/json.hpp"

#include <nlohmann/json.hpp>

#include "aip/codegen/register.hpp"
#include "aip/codegen/trace.hpp"
#include "aip/temporal/relation.hpp"

namespace aip::codegen {

namespace {

using Json = nlohmann::ordered_json;

// A value as data: one key naming its kind (a quantity's dimension), holding the value; every
// quantity in the SI unit the schema names for its dimension.
Json value_json(const model::Value& v) {
  switch (v.kind) {
    case model::Value::Kind::unknown: return {{"unknown", nullptr}};
    case model::Value::Kind::nil: return {{"nil", nullptr}};
    case model::Value::Kind::boolean: return {{"boolean", v.boolean}};
    case model::Value::Kind::quantity:
      return {{v.quantity.dimension == model::Dimension::none ? "number" : std::string(model::to_string(v.quantity.dimension)),
               v.quantity.si}};
    case model::Value::Kind::string: return {{"string", v.text}};
    case model::Value::Kind::symbol: return {{"symbol", v.text}};
    case model::Value::Kind::object: return {{"object", v.object ? v.object->name : std::string()}};
    case model::Value::Kind::position: {
      Json xyz = Json::array();
      for (const model::Quantity& q : v.position) xyz.push_back(q.si);
      return {{"position", std::move(xyz)}};
    }
    case model::Value::Kind::set: {
      Json items = Json::array();
      for (const model::Value& x : v.items) items.push_back(value_json(x));
      return {{"set", std::move(items)}};
    }
  }
  return {{"unknown", nullptr}};
}

// A step's argument as the plan binds it: its value, or the variable the plan leaves free.
Json term_json(const planner::Domain& d, const planner::Plan& p, planner::Term t) {
  t = planner::bound(p, t);
  if (t.is_var()) return {{"variable", planner::to_string(d, p, t)}};
  return value_json(d.constants.value(t.id));
}

// Every document opens with what it is and the version of its form (docs/backends.md).
Json document(std::string_view format) {
  Json j;
  j["format"] = format;
  j["version"] = json_version;
  return j;
}

nlohmann::ordered_json plan_object(const planner::Domain& d, const planner::PlanResult& r, const model::Problem& problem,
                                   const diag::SourceManager& sources) {
  const planner::Plan& p = r.plan;
  nlohmann::ordered_json j;
  j["problem"] = problem.name;
  nlohmann::ordered_json steps = nlohmann::ordered_json::array();
  for (std::size_t i = 2; i < p.steps.size(); ++i) {
    const planner::PlanStep& st = p.steps[i];
    nlohmann::ordered_json s;
    s["name"] = st.name;
    s["kind"] = st.task ? "task" : "primitive";
    s["call"] = planner::call_text(d, p, st);
    s["label"] = st.label;
    s["parent"] = st.parent >= 0 ? nlohmann::ordered_json(p.steps[static_cast<std::size_t>(st.parent)].name) : nullptr;
    nlohmann::ordered_json args = nlohmann::ordered_json::array();
    for (const planner::Term& t : st.args) args.push_back(term_json(d, p, t));
    s["args"] = std::move(args);
    s["declared"] = position(sources, declaration(st));
    steps.push_back(std::move(s));
  }
  j["steps"] = std::move(steps);
  nlohmann::ordered_json links = nlohmann::ordered_json::array();
  for (const planner::CausalLink& k : p.links) {
    if (!k.active) continue;
    links.push_back({{"producer", p.steps[static_cast<std::size_t>(k.producer)].name},
                     {"consumer", p.steps[static_cast<std::size_t>(k.consumer)].name},
                     {"condition", planner::to_string(d, p, k.condition)}});
  }
  j["links"] = std::move(links);
  nlohmann::ordered_json rel = nlohmann::ordered_json::array();
  for (std::size_t a = 2; a < p.steps.size(); ++a) {
    for (std::size_t b = a + 1; b < p.steps.size(); ++b) {
      temporal::Relation x = p.network.get(static_cast<temporal::NodeId>(a), static_cast<temporal::NodeId>(b));
      if (x.is_universal()) continue;
      rel.push_back({{"from", p.steps[a].name}, {"to", p.steps[b].name}, {"relation", temporal::to_string(x)}});
    }
  }
  j["relations"] = std::move(rel);
  nlohmann::ordered_json res = nlohmann::ordered_json::array();
  for (const planner::Resolution& x : p.resolutions) {
    const planner::CausalLink& k = p.links[static_cast<std::size_t>(x.link)];
    res.push_back({{"kind", std::string(planner::to_string(x.kind))},
                   {"threat", p.steps[static_cast<std::size_t>(x.threat)].name},
                   {"producer", p.steps[static_cast<std::size_t>(k.producer)].name},
                   {"consumer", p.steps[static_cast<std::size_t>(k.consumer)].name},
                   {"condition", planner::to_string(d, p, k.condition)}});
  }
  j["resolutions"] = std::move(res);
  nlohmann::ordered_json writes = nlohmann::ordered_json::array();
  for (const planner::Interference& x : p.interferences) {
    writes.push_back({{"kind", std::string(planner::to_string(x.kind))},
                      {"first", p.steps[static_cast<std::size_t>(x.first)].name},
                      {"first_effect", effect_text(d, p, x.first, x.first_effect)},
                      {"second", p.steps[static_cast<std::size_t>(x.second)].name},
                      {"second_effect", effect_text(d, p, x.second, x.second_effect)}});
  }
  j["interferences"] = std::move(writes);
  return j;
}


nlohmann::ordered_json translation_object(const planner::Domain& d, const model::Problem& problem, const translate::AgentPlan& r,
                                          const diag::SourceManager& sources) {
  const planner::Plan& p = r.plan;
  nlohmann::ordered_json j;
  j["problem"] = problem.name;
  j["agent"] = r.agent->name;
  j["method"] = std::string(translate::to_string(r.method));
  j["accepted"] = r.accepted;
  j["arms"] = r.capacity;
  // A fixed agent's mount, in the world's frame (metres, radians); null for a mobile agent.
  j["mount"] = r.pose ? nlohmann::ordered_json{{"base", r.pose->base}, {"heading", r.pose->heading},
                                               {"shoulder_height", r.pose->shoulder_height}}
                      : nlohmann::ordered_json(nullptr);
  nlohmann::ordered_json bindings = nlohmann::ordered_json::array();
  for (const translate::Binding& b : r.bindings) {
    nlohmann::ordered_json alt = nlohmann::ordered_json::array();
    for (planner::ConstId c : b.alternatives) alt.push_back(value_json(d.constants.value(c)));
    bindings.push_back({{"variable", b.name}, {"value", value_json(d.constants.value(b.value))}, {"chosen", b.free}, {"alternatives", alt}});
  }
  j["bindings"] = std::move(bindings);
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();
  for (const auto& stage : r.stages) {
    nlohmann::ordered_json st = nlohmann::ordered_json::array();
    for (int s : stage) {
      const planner::PlanStep& ps = p.steps[static_cast<std::size_t>(s)];
      st.push_back({{"step", ps.name},
                    {"call", planner::call_text(d, p, ps)},
                    {"arm", r.arm[static_cast<std::size_t>(s)]},
                    {"arms", r.arms[static_cast<std::size_t>(s)]},
                    {"within", within(p, s)},
                    {"source", position(sources, origin(p, s))}});
    }
    stages.push_back(std::move(st));
  }
  j["stages"] = std::move(stages);
  nlohmann::ordered_json pruned = nlohmann::ordered_json::array();
  for (const translate::Pruning& x : r.pruned) {
    pruned.push_back({{"from", p.steps[static_cast<std::size_t>(x.first)].name},
                      {"to", p.steps[static_cast<std::size_t>(x.second)].name},
                      {"before", temporal::to_string(x.before)},
                      {"after", temporal::to_string(x.after)},
                      {"reason", x.reason}});
  }
  j["narrowed"] = std::move(pruned);
  if (r.method == translate::Method::endpoint) {
    nlohmann::ordered_json sets = nlohmann::ordered_json::array();
    for (std::size_t s = 2; s < r.begin_set.size(); ++s) {
      if (!p.steps[s].task) continue;
      auto names = [&](const std::vector<int>& v) {
        nlohmann::ordered_json a = nlohmann::ordered_json::array();
        for (int x : v) a.push_back(p.steps[static_cast<std::size_t>(x)].name);
        return a;
      };
      sets.push_back({{"task", p.steps[s].name}, {"begin", names(r.begin_set[s])}, {"end", names(r.end_set[s])}});
    }
    j["endpoint_sets"] = std::move(sets);
  } else {
    j["orderings"] = r.stats.orderings;
  }
  nlohmann::ordered_json rejections = nlohmann::ordered_json::array();
  for (const translate::Rejection& x : r.rejections) {
    rejections.push_back({{"kind", std::string(translate::to_string(x.kind))},
                          {"message", x.message},
                          {"step", x.step >= 0 ? nlohmann::ordered_json(p.steps[static_cast<std::size_t>(x.step)].name) : nullptr},
                          {"source", x.step >= 0 ? position(sources, origin(p, x.step)) : ""}});
  }
  j["rejections"] = std::move(rejections);
  j["search"] = {{"nodes", r.stats.nodes}, {"backtracks", r.stats.backtracks}};
  return j;
}

class JsonBackend final : public Backend {
 public:
  Output generate(const Input& in, const OptionValues& /*options*/, diag::DiagnosticEngine& /*diags*/) const override {
    if (in.document == Document::plan) return {plan_json(in.domain, in.planned, in.problem, in.sources), {}};
    if (in.document == Document::translation) return {translation_json(in.domain, in.problem, *in.translation, in.sources), {}};
    Json j = document("aip-compile");
    j["problem"] = in.problem.name;
    j["agent"] = in.translation->agent->name;
    j["plan"] = plan_object(in.domain, in.planned, in.problem, in.sources);
    j["translation"] = translation_object(in.domain, in.problem, *in.translation, in.sources);
    return {j.dump(2) + "\n", {}};
  }
};

}  // namespace

std::string plan_json(const planner::Domain& d, const planner::PlanResult& r, const model::Problem& problem,
                      const diag::SourceManager& sources) {
  Json j = document("aip-plan");
  j.update(plan_object(d, r, problem, sources));
  return j.dump(2) + "\n";
}

std::string translation_json(const planner::Domain& d, const model::Problem& problem, const translate::AgentPlan& r,
                             const diag::SourceManager& sources) {
  Json j = document("aip-translation");
  j.update(translation_object(d, problem, r, sources));
  return j.dump(2) + "\n";
}

std::string agents_json(const model::Problem& problem, std::string_view method, const std::vector<AgentVerdict>& verdicts) {
  Json j = document("aip-agents");
  j["problem"] = problem.name;
  j["method"] = method;
  Json rows = Json::array();
  for (const AgentVerdict& v : verdicts) {
    rows.push_back({{"agent", v.agent}, {"verdict", v.verdict}, {"steps", v.steps}, {"stages", v.stages},
                    {"concurrent_stages", v.concurrent_stages}, {"arms", v.arms}, {"reason", v.reason}});
  }
  j["agents"] = std::move(rows);
  return j.dump(2) + "\n";
}

void register_json(Registry& r) {
  r.add({"json", "JSON document",
         "the agent-independent plan and the agent-dependent one: steps, links, relations, bindings, stages, traces",
         ".json", {}, [] { return std::make_unique<JsonBackend>(); },
         {Document::program, Document::plan, Document::translation},
         {}});
}

}  // namespace aip::codegen
