// The sim backend: a self-contained HTML page that draws the world and plays the agent-dependent
// plan stage by stage, and the command stream it plays (written beside it, for other simulators).
#include <algorithm>
#include <map>
#include <set>
#include <unordered_set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aip/codegen/register.hpp"
#include "aip/codegen/trace.hpp"

namespace aip::codegen {

namespace {

using Json = nlohmann::ordered_json;

// The page, with @@TITLE@@ and @@COMMANDS@@ to fill (engine/codegen/sim/page.html, three.js
// inlined at build time), in pieces that together are the page (cmake/embed.cmake).
constexpr const char* page_pieces[] = {
#include "sim_page.inc"
};

std::string page_template() {
  std::string out;
  for (const char* piece : page_pieces) out += piece;
  return out;
}

std::string html_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

// JSON inside a <script> element: `</` would end the element, so it is written `<\/`, which
// JSON reads as the same string.
std::string script_safe(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
  return out;
}

Json position_json(const std::vector<model::Quantity>& p) {
  Json a = Json::array();
  for (const model::Quantity& q : p) a.push_back(q.si);
  return a;
}

class Stream {
 public:
  Stream(const Input& in, const OptionValues& o, diag::DiagnosticEngine& diags)
      : in_(in), d_(in.domain), p_(in.translation->plan), r_(*in.translation), agent_(*in.translation->agent), diags_(diags),
        instructions_(o.text("instructions")) {}

  Json run() {
    Json j;
    j["format"] = "aip-sim-commands";
    j["version"] = 2;
    j["problem"] = in_.problem.name;
    j["source"] = position(in_.sources, in_.problem.where);
    j["agent"] = agent_json();
    j["frame"] = {{"units", "m"}, {"x", "along"}, {"y", "out of the face"}, {"z", "up"}};
    // The state that changes: every fluent a stage writes.
    std::unordered_set<planner::Fluent, planner::FluentHash> seen;
    for (const auto& stage : r_.writes) {
      for (const translate::StateWrite& w : stage) {
        if (seen.insert(w.fluent).second) dynamic_.push_back(w.fluent);
      }
    }
    j["objects"] = objects_json();
    planner::State state = in_.world.initial;
    j["initial"] = state_json(state);
    j["goal"] = goal_json();
    Json steps = Json::array(), stages = Json::array();
    for (std::size_t k = 0; k < r_.stages.size(); ++k) {
      Json ids = Json::array();
      for (int s : r_.stages[k]) {
        ids.push_back(p_.steps[static_cast<std::size_t>(s)].name);
        steps.push_back(step_json(s, k));
      }
      stages.push_back(std::move(ids));
      for (const translate::StateWrite& w : r_.writes[k]) state.set(w.fluent, w.value);
    }
    j["steps"] = std::move(steps);
    j["stages"] = std::move(stages);
    j["tasks"] = tasks_json();
    j["final"] = state_json(state);
    return j;
  }

 private:
  Json agent_json() const {
    Json is = Json::array();
    for (const model::Characteristic* c : agent_.linearization) is.push_back(c->name);
    // The properties the page reads by meaning (where things are, what a hand holds), by role.
    Json roles = Json::object();
    for (std::size_t i = 0; i < model::role_count; ++i) {
      const auto role = static_cast<model::Role>(i);
      if (const auto name = d_.model.role(role)) roles[std::string(model::role_name(role))] = std::string(*name);
    }
    return {{"name", agent_.name},
            {"arms", r_.capacity},
            {"is", std::move(is)},
            {"roles", std::move(roles)},
            {"mount", r_.pose ? Json{{"base", r_.pose->base}, {"heading", r_.pose->heading},
                                     {"shoulder_height", r_.pose->shoulder_height}}
                              : Json(nullptr)},
            {"source", position(in_.sources, agent_.where)}};
  }

  // Every object of the world but the agents, with what a renderer draws it by.
  Json objects_json() const {
    Json out = Json::array();
    for (const model::Instance* o : in_.world.objects) {
      if (o->is_agent) continue;
      Json is = Json::array();
      for (const model::Characteristic* c : o->linearization) is.push_back(c->name);
      Json x{{"name", o->name}, {"is", std::move(is)}};
      auto value = [&](const char* name) -> const model::Value* {
        auto it = o->values.find(name);
        return it == o->values.end() ? nullptr : &it->second;
      };
      const model::Value* at = model::role_value(in_.domain.model, *o, model::Role::coordinates);
      x["coordinates"] = at && at->kind == model::Value::Kind::position ? position_json(at->position) : Json(nullptr);
      const model::Value* size = model::role_value(in_.domain.model, *o, model::Role::size);
      x["size"] = size && size->kind == model::Value::Kind::quantity ? Json(size->quantity.si) : Json(nullptr);
      const model::Value* parent = value("parent");
      x["parent"] = parent && parent->kind == model::Value::Kind::object ? Json(parent->object->name) : Json(nullptr);
      Json parts = Json::array();
      if (const model::Value* v = value("parts"); v && v->kind == model::Value::Kind::set) {
        for (const model::Value& item : v->items) {
          if (item.kind == model::Value::Kind::object) parts.push_back(item.object->name);
        }
      }
      x["parts"] = std::move(parts);
      x["hazards"] = hazards_json(*o);
      x["source"] = position(in_.sources, o->where);
      out.push_back(std::move(x));
    }
    return out;
  }

  // The object's hazards (docs/language.md, "Hazards"): the page marks the object while every
  // `while` condition holds in the state it shows.
  Json hazards_json(const model::Instance& o) const {
    Json out = Json::array();
    for (const model::Hazard* h : o.hazards()) {
      Json present = Json::array();
      for (const model::Condition& c : h->present) {
        Json k{{"attr", c.lhs.attrs.front()}, {"op", std::string(model::to_string(c.op))}};
        model::Value v;
        if (c.rhs.root.kind == model::Term::Kind::object) {
          v.kind = model::Value::Kind::object;
          v.object = c.rhs.root.object;
        } else {
          v = c.rhs.root.value;
        }
        k["value"] = model::to_string(v);
        if (v.kind == model::Value::Kind::quantity) k["si"] = v.quantity.si;
        present.push_back(std::move(k));
      }
      out.push_back({{"name", h->name},
                     {"level", std::string(model::to_string(h->level))},
                     {"text", model::hazard_text(*h, o, o.name, [](const model::Value& v) { return model::to_string(v); })},
                     {"while", std::move(present)},
                     {"source", position(in_.sources, h->where)}});
    }
    return out;
  }

  // One fluent and its value: `{object, attr, arm, value}`, with the value's position (metres)
  // or SI number when it has one.
  Json fluent_json(const planner::Fluent& f, std::optional<planner::ConstId> v) const {
    Json x;
    x["object"] = f.args.empty() ? Json(nullptr) : Json(value_text(d_, f.args[0].id));
    x["attr"] = d_.symbols.name(f.attr);
    x["arm"] = f.args.size() > 1 ? Json(static_cast<int>(d_.constants.value(f.args[1].id).quantity.si)) : Json(nullptr);
    value_json(x, v);
    return x;
  }

  void value_json(Json& x, std::optional<planner::ConstId> v) const {
    if (!v) {
      x["value"] = nullptr;
      return;
    }
    const model::Value& m = d_.constants.value(*v);
    x["value"] = value_text(d_, *v);
    if (m.kind == model::Value::Kind::position) x["position"] = position_json(m.position);
    if (m.kind == model::Value::Kind::quantity) x["si"] = m.quantity.si;
  }

  Json state_json(const planner::State& s) const {
    Json out = Json::array();
    for (const planner::Fluent& f : dynamic_) {
      std::optional<planner::ConstId> v = s.get(f);
      // An arm's own state starts as the agent's.
      if (!v && f.args.size() > 1) v = s.get(planner::Fluent{f.attr, {f.args[0]}});
      out.push_back(fluent_json(f, v));
    }
    return out;
  }

  // The problem's goal conditions as bound in the plan (those the goal step has).
  Json goal_json() const {
    Json out = Json::array();
    if (p_.steps.size() < 2) return out;
    for (const planner::Literal& l : p_.steps[1].subgoals) {
      Json x{{"text", planner::to_string(d_, p_, l)}};
      std::vector<planner::ConstId> args;
      for (const planner::Term& t : l.fluent.args) {
        if (auto c = bound(t)) args.push_back(*c);
      }
      const std::optional<planner::ConstId> want = bound(l.value);
      if (!l.binding && !args.empty() && args.size() == l.fluent.args.size() && want) {
        x["object"] = value_text(d_, args[0]);
        x["attr"] = d_.symbols.name(l.fluent.attr);
        x["op"] = std::string(model::to_string(l.op));
        value_json(x, want);
      }
      out.push_back(std::move(x));
    }
    return out;
  }

  // A term's constant as bound in the plan; nullopt for a variable left free.
  std::optional<planner::ConstId> bound(const planner::Term& t) const {
    const planner::Term b = bound_term(p_, t);
    return b.is_var() ? std::nullopt : std::optional<planner::ConstId>(b.id);
  }

  Json step_json(int s, std::size_t stage) {
    const planner::PlanStep& st = p_.steps[static_cast<std::size_t>(s)];
    Json x;
    x["id"] = st.name;
    x["primitive"] = st.primitive ? st.primitive->name : st.name;
    x["call"] = planner::call_text(d_, p_, st);
    x["stage"] = stage;
    Json arms = Json::array();
    for (int a : r_.arms[static_cast<std::size_t>(s)]) arms.push_back(a);
    x["arms"] = std::move(arms);
    Json objects = Json::array();
    for (const model::Instance* o : step_objects(d_, p_, st)) objects.push_back(o->name);
    x["objects"] = std::move(objects);
    x["within"] = within(p_, s);
    x["parent"] = st.parent >= 0 ? Json(p_.steps[static_cast<std::size_t>(st.parent)].name) : Json(nullptr);
    x["source"] = position(in_.sources, origin(p_, s));
    const auto [target, lines] = instruction(st);
    x["instruction"] = {{"target", target}, {"lines", lines}};
    Json writes = Json::array();
    for (const translate::StateWrite& w : r_.writes[stage]) {
      if (w.step == s) writes.push_back(fluent_json(w.fluent, w.value));
    }
    x["writes"] = std::move(writes);
    return x;
  }

  // What the agent is told to do for the step: its own instructions for the backend the option
  // names, or (auto) for the first of sim, val2 and english it has; else the call itself.
  std::pair<std::string, std::vector<std::string>> instruction(const planner::PlanStep& st) {
    std::vector<std::string> targets;
    if (instructions_ == "auto") targets = {"sim", "val2", "english"};
    else if (instructions_ != "call") targets = {instructions_};
    for (const std::string& target : targets) {
      const model::Emit* e = st.primitive ? find_emit(agent_, target, st.primitive) : nullptr;
      if (!e) continue;
      // The arguments as that backend writes them (VAL II: each object's own location name).
      const Plugin* backend = registry().find(target);
      std::vector<std::string> args;
      for (const planner::Term& t : st.args) {
        const model::Value* v = argument_value(d_, p_, t);
        if (!v) args.push_back(planner::to_string(d_, p_, t));
        else if (backend && backend->format_argument) args.push_back(backend->format_argument(*v));
        else args.push_back(model::to_string(*v));
      }
      return {target, fill(*e, args)};
    }
    if (instructions_ != "auto" && instructions_ != "call" && missing_.insert(st.primitive).second) {
      diags_.report(diag::DiagId::codegen_no_instruction, agent_.where, agent_.name, st.primitive ? st.primitive->name : st.name,
                    instructions_);
    }
    return {"call", {planner::call_text(d_, p_, st)}};
  }

  // The higher-level steps with the stages they span, for the timeline.
  Json tasks_json() const {
    Json out = Json::array();
    const Hierarchy h(p_);
    // Breadth first, outermost first: the queue is the list itself, read from the front.
    std::vector<std::pair<int, int>> queue;
    for (int t : h.top) queue.emplace_back(t, 0);
    for (std::size_t next = 0; next < queue.size(); ++next) {
      const auto [s, depth] = queue[next];  // a copy: the list grows below
      const planner::PlanStep& st = p_.steps[static_cast<std::size_t>(s)];
      const auto span = r_.span[static_cast<std::size_t>(s)];
      if (st.task && span.first >= 0) {
        out.push_back({{"id", st.name}, {"call", planner::call_text(d_, p_, st)}, {"depth", depth},
                       {"first", span.first}, {"last", span.second},
                       {"parent", st.parent >= 0 ? Json(p_.steps[static_cast<std::size_t>(st.parent)].name) : Json(nullptr)}});
      }
      for (int c : h.children[static_cast<std::size_t>(s)]) queue.emplace_back(c, depth + 1);
    }
    return out;
  }

  const Input& in_;
  const planner::Domain& d_;
  const planner::Plan& p_;
  const translate::AgentPlan& r_;
  const model::Instance& agent_;
  diag::DiagnosticEngine& diags_;
  std::string instructions_;
  std::vector<planner::Fluent> dynamic_;
  std::set<const model::Primitive*> missing_;
};

// `text` with every `what` replaced by `with`.
std::string replaced(const std::string& text, const std::string& what, const std::string& with) {
  std::string out;
  std::size_t from = 0;
  for (std::size_t at; (at = text.find(what, from)) != std::string::npos; from = at + what.size()) out += text.substr(from, at - from) + with;
  return out + text.substr(from);
}

class SimBackend final : public Backend {
 public:
  Output generate(const Input& in, const OptionValues& options, diag::DiagnosticEngine& diags) const override {
    const Json stream = Stream(in, options, diags).run();
    if (options.text("output") == "commands") return {stream.dump(2) + "\n", {}};
    const std::string title = fmt::format("{} for {}", in.problem.name, in.translation->agent->name);
    std::string page = replaced(page_template(), "@@TITLE@@", html_escaped(title));
    page = replaced(page, "@@COMMANDS@@", script_safe(stream.dump()));
    return {std::move(page), {{".commands.json", stream.dump(2) + "\n", "the simulator's command stream"}}};
  }
};

}  // namespace

void register_sim(Registry& r) {
  r.add({"sim", "simulator page",
         "a self-contained HTML page that draws the world in 3-D and plays the agent's schedule stage by stage, with a "
         "timeline; the command stream it plays is written beside it",
         ".html",
         {{"instructions", OptionSpec::Type::choice, "auto", {"auto", "sim", "val2", "english", "call"},
           "the instructions shown for each step: the agent's emit for that backend (auto: the first of sim, val2, "
           "english it has), or the call"},
          {"output", OptionSpec::Type::choice, "page", {"page", "commands"},
           "page: the HTML page, the command stream beside it (needs -o); commands: the command stream alone"}},
         [] { return std::make_unique<SimBackend>(); },
         {Document::program},
         {}});
}

}  // namespace aip::codegen
