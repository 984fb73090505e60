// The english backend: a crew procedure in the style of space-operations procedures, at the
// level of detail the crewmember's skill calls for.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <numbers>
#include <optional>
#include <set>

#include <fmt/format.h>

#include "aip/codegen/english/english.hpp"
#include "aip/codegen/register.hpp"
#include "aip/codegen/trace.hpp"

namespace aip::codegen {

namespace {

// A quantity as a crewmember reads it: angles in degrees, lengths under a metre in millimetres.
std::string spoken_quantity(const model::Quantity& q) {
  using model::Dimension;
  switch (q.dimension) {
    case Dimension::angle: {
      // Whole turns are also said as turns: "1080° (3 turns)".
      const double degrees = std::round(q.si * 180.0 / std::numbers::pi * 10.0) / 10.0;
      const double turns = degrees / 360.0;
      if (std::abs(turns) >= 2.0 && turns == std::round(turns)) return fmt::format("{:g}° ({:g} turns)", degrees, turns);
      return fmt::format("{:g}°", degrees);
    }
    case Dimension::length:
      return std::abs(q.si) < 1.0 ? fmt::format("{:g} mm", std::round(q.si * 10000.0) / 10.0) : fmt::format("{:g} m", q.si);
    case Dimension::mass: return fmt::format("{:g} kg", q.si);
    case Dimension::force: return fmt::format("{:g} N", q.si);
    case Dimension::torque: return fmt::format("{:g} N·m", q.si);
    case Dimension::time: return fmt::format("{:g} s", q.si);
    case Dimension::none: break;
  }
  return fmt::format("{:g}", q.si);
}

}  // namespace

std::string spoken_value(const model::Value& v) {
  if (v.kind == model::Value::Kind::quantity) return spoken_quantity(v.quantity);
  if (v.kind == model::Value::Kind::boolean) return v.boolean ? "yes" : "no";
  return model::to_string(v);
}

namespace {

std::string capitalised(std::string s) {
  if (!s.empty() && s[0] >= 'a' && s[0] <= 'z') s[0] = static_cast<char>(s[0] - 'a' + 'A');
  return s;
}

// Words in lines of at most 96 columns, each line indented; a longer word has a line of its own.
std::string wrapped(const std::string& text, const std::string& indent) {
  constexpr std::size_t width = 96;
  std::string out, line;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t space = text.find(' ', i);
    const std::string word = text.substr(i, space == std::string::npos ? std::string::npos : space - i);
    i = space == std::string::npos ? text.size() : space + 1;
    if (word.empty()) continue;
    if (!line.empty() && indent.size() + line.size() + 1 + word.size() > width) {
      out += indent + line + "\n";
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
  }
  if (!line.empty()) out += indent + line + "\n";
  return out;
}

std::string upper(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return s;
}

// One numbered step of the procedure: a primitive (novice), a lowest-level task whose
// primitives are read as one, or a run of primitives on one object (expert).
struct Unit {
  int step = -1;               // plan step: the primitive, or the task
  std::vector<int> primitives; // in schedule order
  std::size_t first = 0, last = 0;  // stages
  const model::Instance* at = nullptr;  // the place to say it is done at, if no step goes there
};

// Steps in blocks by the higher-level task they serve (1., 1.1, 1.2 …).
struct Block {
  int owner = -1;  // plan step of the task, or -1: steps no task names
  std::vector<std::size_t> units;
};

class English {
 public:
  English(const Input& in, const OptionValues& o) : in_(in), d_(in.domain), p_(in.translation->plan), agent_(*in.translation->agent) {
    const std::string& level = o.text("level");
    if (level == "auto") {
      const model::Value* v = model::role_value(d_.model, agent_, model::Role::skill_level);
      expert_ = v && v->text == "expert";
    } else {
      expert_ = level == "expert";
    }
    trace_ = o.flag("trace");
  }

  std::string run() {
    build_units();
    follow_places();
    build_blocks();
    std::string out = header();
    out += "PROCEDURE\n\n";
    std::set<std::pair<const model::Hazard*, const model::Instance*>> stated;
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const Block& blk = blocks_[b];
      out += fmt::format("{}. {}\n\n", b + 1, upper(block_title(blk)));
      for (std::size_t k = 0; k < blk.units.size(); ++k) {
        const std::size_t i = blk.units[k];
        out += hazards(units_[i], stated);
        out += together(i);
        out += body(i);
      }
    }
    out += closeout(blocks_.size() + 1);
    out += fmt::format("END OF PROCEDURE\n");
    return out;
  }

 private:
  const planner::PlanStep& step(int s) const { return p_.steps[static_cast<std::size_t>(s)]; }

  // The name a person reads for a thing: its display name, else its name as words.
  std::string display(const model::Instance& o) const {
    const model::Value* v = model::role_value(d_.model, o, model::Role::display);
    if (v && v->kind == model::Value::Kind::string && !v->text.empty()) return v->text;
    std::string name = o.name;
    std::replace(name.begin(), name.end(), '-', ' ');
    return name;
  }

  std::string value_words(const model::Value& v) const {
    if (v.kind == model::Value::Kind::object && v.object) return display(*v.object);
    if (v.kind == model::Value::Kind::set) {
      std::string out;
      for (std::size_t k = 0; k < v.items.size(); ++k) out += (k ? ", " : "") + value_words(v.items[k]);
      return out;
    }
    return spoken_value(v);
  }

  std::string arg_text(const planner::Term& t) const {
    const model::Value* v = argument_value(d_, p_, t);
    return v ? value_words(*v) : planner::to_string(d_, p_, t);
  }

  std::vector<std::string> args(int s) const {
    std::vector<std::string> out;
    for (const planner::Term& t : step(s).args) out.push_back(arg_text(t));
    return out;
  }

  // The objects a step acts on.
  std::vector<const model::Instance*> objects(int s) const { return step_objects(d_, p_, step(s)); }

  // A place: a thing with no place of its own (docs/backends.md, "english").
  bool is_place(const model::Instance* o) const { return o && !model::role_value(d_.model, *o, model::Role::location); }

  // The patient of a primitive step: the object of its first argument.
  const model::Instance* patient(int s) const {
    if (step(s).args.empty()) return nullptr;
    const model::Value* v = argument_value(d_, p_, step(s).args.front());
    return v && v->kind == model::Value::Kind::object ? v->object : nullptr;
  }

  // What a model fact says in words: the phrase the model gives `o.property = value`, or nothing.
  std::string phrased(const model::Instance& o, const std::string& property, const model::Value& value) const {
    const model::Phrase* ph = o.phrase(property, value);
    if (!ph) return {};
    return model::phrase_text(*ph, o, display(o), value, [this](const model::Value& v) { return value_words(v); });
  }

  std::string effect_words(const planner::Effect& e) const {
    if (e.fluent.args.empty()) return {};
    const model::Value* who = argument_value(d_, p_, e.fluent.args[0]);
    const model::Value* what = argument_value(d_, p_, e.value);
    if (!who || who->kind != model::Value::Kind::object || !who->object || !what) return {};
    return phrased(*who->object, std::string(d_.symbols.name(e.fluent.attr)), *what);
  }

  // Novice: every primitive a step. Expert: the primitives of a task made only of primitives are
  // one step, the task; primitives no task names are one step per object they act on in a row
  // (going to a place joins the steps done there).
  void build_units() {
    const Hierarchy h(p_);
    std::map<int, std::size_t> unit_of;
    for (std::size_t stage = 0; stage < in_.translation->stages.size(); ++stage) {
      for (int s : in_.translation->stages[stage]) {
        int owner = s;
        const int parent = step(s).parent;
        if (expert_ && parent >= 0) {
          const auto& kids = h.children[static_cast<std::size_t>(parent)];
          if (std::all_of(kids.begin(), kids.end(), [&](int k) { return step(k).primitive != nullptr; })) owner = parent;
        }
        if (expert_ && parent < 0 && !units_.empty() && joins(units_.back(), s)) {
          units_.back().primitives.push_back(s);
          units_.back().last = stage;
          continue;
        }
        auto [it, fresh] = unit_of.try_emplace(owner, units_.size());
        if (fresh) units_.push_back({owner, {}, stage, stage, nullptr});
        Unit& u = units_[it->second];
        u.primitives.push_back(s);
        u.last = stage;
      }
    }
  }

  // Expert, primitives no task names: step s continues unit u when u is such a run too, and s
  // acts on what u's last step acted on, or on a part of it, its whole or another part of its
  // whole at the same place (the two screws of a cover, the two valves of a panel), or u so far
  // only went to a place.
  bool joins(const Unit& u, int s) const {
    const int last = u.primitives.back();
    if (step(u.step).primitive == nullptr || step(last).parent >= 0) return false;
    const model::Instance* before = patient(last);
    const model::Instance* now = patient(s);
    if (!now || is_place(now)) return false;
    if (before == now) return true;
    if (std::all_of(u.primitives.begin(), u.primitives.end(), [&](int k) { return is_place(patient(k)); })) return true;
    if (!before || is_place(before)) return false;
    const model::Instance* pb = whole(*before);
    const model::Instance* pn = whole(*now);
    const bool related = pb == now || pn == before || (pb && pb == pn);
    const model::Value* at_b = model::role_value(d_.model, *before, model::Role::location);
    const model::Value* at_n = model::role_value(d_.model, *now, model::Role::location);
    return related && at_b && at_n && *at_b == *at_n;
  }

  // The whole an object is a part of (the built-in `parent`), or nullptr.
  static const model::Instance* whole(const model::Instance& o) {
    auto it = o.values.find("parent");
    return it != o.values.end() && it->second.kind == model::Value::Kind::object ? it->second.object : nullptr;
  }

  // The places a step's arguments name.
  std::vector<const model::Instance*> places(int s) const {
    std::vector<const model::Instance*> out;
    for (const model::Instance* o : objects(s)) {
      if (is_place(o)) out.push_back(o);
    }
    return out;
  }

  // Whether the agent's own constraints on primitive `p` take its patient in hand (+1: they
  // set the property of role `holding` to a variable), let go of it (-1: to nil), or neither.
  int hand_effect(const model::Primitive* p) const {
    const std::optional<std::string_view> holding = d_.model.role(model::Role::holding);
    if (!p || !holding) return 0;
    for (const model::Characteristic* c : agent_.linearization) {
      for (const model::Constraint& k : c->constraints) {
        if (k.primitive != p) continue;
        for (const model::Condition& e : k.conditions.main_effects) {
          if (e.lhs.root.kind != model::Term::Kind::self || e.lhs.attrs.size() != 1 || e.lhs.attrs.front() != *holding) continue;
          if (e.rhs.root.kind == model::Term::Kind::variable) return 1;
          if (e.rhs.root.kind == model::Term::Kind::value && e.rhs.root.value.kind == model::Value::Kind::nil) return -1;
        }
      }
    }
    return 0;
  }

  // Where the crewmember is, followed through the steps: a step that only goes to the place the
  // crewmember is at already (two tasks that each start by going there) is not repeated, and a
  // step on an object at another place, not in hand, with no step going there (a plan made from
  // a goal), says where: "At the front of slot 3, grasp the failed board." An object's place is
  // its location (role `location`) as the steps' effects change it.
  void follow_places() {
    std::vector<Unit> kept;
    const model::Instance* here = nullptr;
    std::set<const model::Instance*> in_hand;
    std::map<const model::Instance*, const model::Instance*> placed;  // places the steps put objects at
    const std::optional<std::string_view> location_role = d_.model.role(model::Role::location);
    // An object's place: where a step put it, or its whole's (the built-in `parent`: a bolt
    // goes where its pump is carried; none while the whole is in hand), or its own at the start.
    auto place_of = [&](const model::Instance* o) -> const model::Instance* {
      for (int guard = 0; o && guard < 100; ++guard) {
        if (auto it = placed.find(o); it != placed.end()) return it->second;
        if (in_hand.count(o)) return nullptr;
        auto parent = o->values.find("parent");
        const bool whole = parent != o->values.end() && parent->second.kind == model::Value::Kind::object &&
                           parent->second.object && (placed.count(parent->second.object) || in_hand.count(parent->second.object));
        if (!whole) break;
        o = parent->second.object;
      }
      if (!o) return nullptr;
      const model::Value* at = model::role_value(d_.model, *o, model::Role::location);
      return at && at->kind == model::Value::Kind::object ? at->object : nullptr;
    };
    for (Unit& u : units_) {
      const bool only_goes = step(u.step).primitive && u.primitives.size() == 1 && is_place(patient(u.step)) &&
                             objects(u.step).size() == 1;
      if (only_goes && here == patient(u.step)) continue;
      const model::Instance* o = patient(u.primitives.front());
      if (o && !is_place(o) && !in_hand.count(o)) {
        const model::Instance* at = place_of(o);
        if (at && at != here && is_place(at)) {
          u.at = at;
          here = at;
        }
      }
      for (int s : u.primitives) {
        const int hand = hand_effect(step(s).primitive);
        if (hand > 0 && patient(s)) in_hand.insert(patient(s));
        if (hand < 0 && patient(s)) in_hand.erase(patient(s));
        for (const planner::Effect& e : step(s).effects) {
          if (!location_role || e.fluent.args.empty() || d_.symbols.name(e.fluent.attr) != *location_role) continue;
          const model::Value* who = argument_value(d_, p_, e.fluent.args[0]);
          const model::Value* where = argument_value(d_, p_, e.value);
          if (who && who->kind == model::Value::Kind::object && where && where->kind == model::Value::Kind::object) {
            placed[who->object] = where->object;
          }
        }
        const std::vector<const model::Instance*> ps = places(s);
        if (!ps.empty()) here = ps.back();
      }
      kept.push_back(std::move(u));
    }
    units_ = std::move(kept);
  }

  // A unit's block: the task above it (novice: a primitive's task; expert: a task's parent),
  // passing over tasks that have one subtask only; consecutive units of one block share it.
  void build_blocks() {
    const Hierarchy h(p_);
    for (std::size_t i = 0; i < units_.size(); ++i) {
      int b = step(units_[i].step).parent;
      while (b >= 0 && h.children[static_cast<std::size_t>(b)].size() == 1 && step(b).parent >= 0) b = step(b).parent;
      // Steps no task names are blocked by the object they work on.
      const bool same = !blocks_.empty() && blocks_.back().owner == b &&
                        (b >= 0 || worked_on(units_[blocks_.back().units.front()]) == worked_on(units_[i]));
      if (!same) blocks_.push_back({b, {}});
      blocks_.back().units.push_back(i);
    }
  }

  // The first object a unit works on that is not a place.
  const model::Instance* worked_on(const Unit& u) const {
    for (int s : u.primitives) {
      if (patient(s) && !is_place(patient(s))) return patient(s);
    }
    return nullptr;
  }

  // A task's own sentence (`emit english` in the task), else its name and patient as words.
  std::string task_sentence(const model::Task& t, const std::vector<std::string>& a) const {
    for (const model::Emit& e : t.emits) {
      if (e.target != "english") continue;
      std::string out;
      for (const std::string& line : fill(e, a)) out += (out.empty() ? "" : " ") + line;
      return out;
    }
    std::string name = t.name;
    std::replace(name.begin(), name.end(), '-', ' ');
    return capitalised(name) + (a.empty() ? "" : " " + a.front()) + ".";
  }

  std::string block_title(const Block& b) const {
    std::string t;
    if (b.owner >= 0) {
      t = step(b.owner).task ? task_sentence(*step(b.owner).task, args(b.owner)) : instruction(b.owner);
    } else {
      // Steps the planner chose for the goal: titled by what they work on.
      const model::Instance* o = worked_on(units_[b.units.front()]);
      t = o ? "Work on " + display(*o) : "Steps toward the objective";
    }
    if (!t.empty() && t.back() == '.') t.pop_back();
    return t;
  }

  // A sentence inside another: its first letter lower case, its full stop dropped.
  static std::string clause(std::string s) {
    if (!s.empty() && s.back() == '.') s.pop_back();
    if (s.size() > 1 && s[0] >= 'A' && s[0] <= 'Z' && !(s[1] >= 'A' && s[1] <= 'Z')) s[0] = static_cast<char>(s[0] - 'A' + 'a');
    return s;
  }

  std::string objective() const {
    const model::Problem& pr = in_.problem;
    if (pr.perform && pr.perform->task) {
      std::vector<std::string> a;
      for (const model::Path& path : pr.perform->args) {
        if (path.attrs.empty() && path.root.kind == model::Term::Kind::object && path.root.object) {
          a.push_back(display(*path.root.object));
        } else if (path.attrs.empty() && path.root.kind == model::Term::Kind::value) {
          a.push_back(value_words(path.root.value));
        } else {
          a.push_back(model::to_string(path));
        }
      }
      return task_sentence(*pr.perform->task, a);
    }
    std::vector<std::string> said;
    for (const model::Condition& c : pr.goal) {
      if (c.lhs.root.kind != model::Term::Kind::object || !c.lhs.root.object || c.lhs.attrs.size() != 1 || !c.rhs.attrs.empty()) continue;
      model::Value v;
      if (c.rhs.root.kind == model::Term::Kind::value) {
        v = c.rhs.root.value;
      } else if (c.rhs.root.kind == model::Term::Kind::object) {
        v.kind = model::Value::Kind::object;
        v.object = c.rhs.root.object;
      } else {
        continue;
      }
      const std::string w = phrased(*c.lhs.root.object, c.lhs.attrs.front(), v);
      if (!w.empty() && std::find(said.begin(), said.end(), w) == said.end()) said.push_back(w);
    }
    if (said.empty()) return "Reach the state the problem asks for.";
    std::string out = "At the end, ";
    for (std::size_t k = 0; k < said.size(); ++k) {
      out += (k == 0 ? "" : k + 1 == said.size() ? ", and " : ", ") + clause(said[k]);
    }
    return out + ".";
  }

  // The places the procedure works at, in the order first gone to.
  std::string location() const {
    std::vector<std::string> names;
    for (const Unit& u : units_) {
      std::vector<const model::Instance*> here;
      if (u.at) here.push_back(u.at);
      for (int s : u.primitives) {
        for (const model::Instance* o : places(s)) here.push_back(o);
      }
      for (const model::Instance* o : here) {
        const std::string w = display(*o);
        if (std::find(names.begin(), names.end(), w) == names.end()) names.push_back(w);
      }
    }
    std::string out;
    for (const std::string& w : names) out += "  " + capitalised(w) + "\n";
    return out.empty() ? "  Where the crewmember is\n" : out;
  }

  std::string duration() const {
    const model::Value* t = model::role_value(d_.model, agent_, model::Role::action_time);
    if (!t || t->kind != model::Value::Kind::quantity) return "not estimated: the agent gives no time per action (role 'action-time')";
    const double seconds = t->quantity.si * static_cast<double>(in_.translation->stages.size());
    const double minutes = std::max(5.0, std::ceil(seconds / 60.0 / 5.0) * 5.0);
    return fmt::format("{:g} minutes ({} actions at {} each)", minutes, in_.translation->stages.size(), spoken_value(*t));
  }

  // Whether `o` is a part the procedure brings: not seated in a mount (role `seated-in`) as the
  // procedure starts. The unit it replaces is in its mount then, and goes out; the spare comes
  // from its stowage. Read from the world as it starts, so a spare a variable of the procedure
  // stands for (bound at translation) counts as one named by the procedure. Without the role,
  // everything with a part number counts.
  bool brought(const model::Instance& o) const {
    if (!d_.model.role(model::Role::seated_in)) return true;
    const model::Value* seat = model::role_value(d_.model, o, model::Role::seated_in);
    return !seat || seat->kind != model::Value::Kind::object || !seat->object;
  }

  std::string header() {
    std::string title = objective();
    if (!in_.problem.perform) {
      title = in_.problem.name;
      std::replace(title.begin(), title.end(), '-', ' ');
    }
    if (!title.empty() && title.back() == '.') title.pop_back();
    std::string out = upper(title) + "\n\n";
    out += "OBJECTIVE:\n" + wrapped(objective(), "  ");
    out += "LOCATION:\n" + location();
    out += "DURATION:\n  " + duration() + "\n";
    out += fmt::format("CREW:\n  1 ({}: {})\n", expert_ ? "expert" : "novice",
                       expert_ ? "each task as one step" : "every action as a step");
    // Parts: what the procedure brings that has a part number; tools: what drives what it turns.
    std::string parts;
    std::vector<std::pair<std::string, std::vector<std::string>>> tools;  // a tool as set, and what it turns
    std::set<const model::Instance*> seen;
    for (const Unit& u : units_) {
      for (int s : u.primitives) {
        for (const model::Instance* o : objects(s)) {
          if (o->is_agent || !seen.insert(o).second) continue;
          const model::Value* pn = model::role_value(d_.model, *o, model::Role::part_number);
          if (pn && pn->kind == model::Value::Kind::string && !pn->text.empty() && brought(*o)) {
            std::string where;
            const model::Value* at = model::role_value(d_.model, *o, model::Role::location);
            if (at && at->kind == model::Value::Kind::object && at->object) where = ", at " + display(*at->object);
            std::string mass;
            const model::Value* kg = model::role_value(d_.model, *o, model::Role::mass);
            if (kg && kg->kind == model::Value::Kind::quantity) mass = ", " + spoken_value(*kg);
            parts += wrapped(fmt::format("{}, P/N {}{}{}", capitalised(display(*o)), pn->text, mass, where), "  ");
          }
          const model::Value* tool = model::role_value(d_.model, *o, model::Role::tool);
          if (tool && tool->kind == model::Value::Kind::string && !tool->text.empty()) {
            std::string line = capitalised(tool->text);
            const model::Value* tq = model::role_value(d_.model, *o, model::Role::torque_needed);
            if (tq && tq->kind == model::Value::Kind::quantity && tq->quantity.si > 0) line += ", set to " + spoken_value(*tq);
            auto it = std::find_if(tools.begin(), tools.end(), [&](const auto& t) { return t.first == line; });
            if (it == tools.end()) it = tools.insert(tools.end(), {line, {}});
            it->second.push_back(display(*o));
          }
        }
      }
    }
    out += "PARTS:\n" + (parts.empty() ? "  None\n" : parts);
    std::string tool_lines;
    for (const auto& [line, what] : tools) {
      std::string list;
      for (std::size_t k = 0; k < what.size(); ++k) list += (k == 0 ? "" : k + 1 == what.size() ? " and " : ", ") + what[k];
      tool_lines += wrapped(line + " (for " + list + ")", "  ");
    }
    out += "TOOLS AND MATERIALS:\n" + (tools.empty() ? "  None\n" : tool_lines);
    has_tools_ = !tools.empty();
    return out + "\n";
  }

  // Each hazard of an object before the first step that concerns it (docs/language.md,
  // "Hazards"): WARNING, CAUTION or NOTE with the model's own words, once per hazard and object.
  std::string hazards(const Unit& u, std::set<std::pair<const model::Hazard*, const model::Instance*>>& stated) const {
    std::string out;
    for (int s : u.primitives) {
      for (const StepHazard& h : step_hazards(d_, p_, step(s))) {
        if (!stated.insert({h.hazard, h.object}).second) continue;
        const std::string text = model::hazard_text(*h.hazard, *h.object, display(*h.object),
                                                    [this](const model::Value& v) { return value_words(v); });
        out += "    " + upper(std::string(model::to_string(h.hazard->level))) + "\n" + wrapped(capitalised(text), "      ") + "\n";
      }
    }
    return out;
  }

  std::string number(std::size_t i) const {
    const std::size_t b = block_of(i);
    const auto& us = blocks_[b].units;
    return fmt::format("{}.{}", b + 1, static_cast<std::size_t>(std::find(us.begin(), us.end(), i) - us.begin()) + 1);
  }

  std::size_t block_of(std::size_t i) const {
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      if (std::find(blocks_[b].units.begin(), blocks_[b].units.end(), i) != blocks_[b].units.end()) return b;
    }
    return 0;
  }

  // A NOTE before the first of the steps that may be done at the same time as step i.
  std::string together(std::size_t i) const {
    std::vector<std::size_t> with;
    for (std::size_t j = 0; j < units_.size(); ++j) {
      if (j != i && units_[j].first <= units_[i].last && units_[i].first <= units_[j].last) with.push_back(j);
    }
    if (with.empty() || with.front() < i) return {};
    std::string list = number(i);
    for (std::size_t k = 0; k < with.size(); ++k) list += (k + 1 == with.size() ? " and " : ", ") + number(with[k]);
    return fmt::format("    NOTE\n      Steps {} may be done at the same time ({}).\n\n", list,
                       with.size() == 1 ? "one with each hand" : "with the hands free");
  }

  std::string instruction(int s) const {
    const planner::PlanStep& st = step(s);
    if (st.primitive) {
      if (const model::Emit* e = find_emit(agent_, "english", st.primitive)) {
        std::string out;
        for (const std::string& line : fill(*e, args(s))) out += (out.empty() ? "" : " ") + line;
        return out;
      }
    }
    if (st.task) return task_sentence(*st.task, args(s));
    // A primitive the agent gives no words for: its name and arguments.
    std::string name = st.primitive ? st.primitive->name : st.name;
    std::replace(name.begin(), name.end(), '-', ' ');
    std::string out = capitalised(name);
    const std::vector<std::string> a = args(s);
    for (std::size_t k = 0; k < a.size(); ++k) out += (k ? ", " : " ") + a[k];
    return out + ".";
  }

  // A unit's words: its task's, its primitive's, or its primitives' joined (expert, a run).
  std::string unit_text(const Unit& u) const {
    if (u.at) return "At " + display(*u.at) + ", " + clause(unit_words(u)) + ".";
    return unit_words(u);
  }

  std::string unit_words(const Unit& u) const {
    if (step(u.step).task || u.primitives.size() == 1) return instruction(u.step);
    std::string out;
    for (std::size_t k = 0; k < u.primitives.size(); ++k) {
      std::string w = instruction(u.primitives[k]);
      if (!w.empty() && w.back() == '.') w.pop_back();
      out += k == 0 ? w : (k + 1 == u.primitives.size() ? ", then " : ", ") + clause(w);
    }
    return out + ".";
  }

  // Verification lines: what the step's main effects make true, in the model's phrases; a fact
  // the model gives no phrase is not read out (coordinates, bookkeeping).
  std::string checks(const Unit& u) const {
    std::string out;
    std::set<std::string> said;
    auto add = [&](int s) {
      for (const planner::Effect& e : step(s).effects) {
        if (!e.main) continue;
        const std::string w = effect_words(e);
        if (w.empty() || !said.insert(w).second) continue;
        out += wrapped("√ " + capitalised(w), "         ");
      }
    };
    if (step(u.step).task) add(u.step);
    for (int s : u.primitives) add(s);
    return out;
  }

  std::string body(std::size_t i) const {
    const Unit& u = units_[i];
    const std::string n = number(i);
    std::string out = wrapped(unit_text(u), std::string(3 + n.size(), ' '));
    out.replace(0, n.size() + 3, "  " + n + " ");  // the number in the first line's indent
    if (trace_) out.insert(out.size() - 1, fmt::format("   [{} {}]", step(u.step).name, position(in_.sources, origin(p_, u.step))));
    return out + checks(u) + "\n";
  }

  // The last block: stow what was used, report.
  std::string closeout(std::size_t n) const {
    std::string out = fmt::format("{}. CLOSEOUT\n\n", n);
    std::size_t k = 0;
    if (has_tools_) out += fmt::format("  {}.{} Stow the tools and materials listed above.\n\n", n, ++k);
    out += fmt::format("  {}.{} Check that nothing is left loose at the work site.\n\n", n, ++k);
    out += fmt::format("  {}.{} Report the task complete to the ground, with any part that did not fit or work.\n\n", n, ++k);
    return out;
  }

  const Input& in_;
  const planner::Domain& d_;
  const planner::Plan& p_;
  const model::Instance& agent_;
  bool expert_ = false;
  bool trace_ = false;
  bool has_tools_ = false;
  std::vector<Unit> units_;
  std::vector<Block> blocks_;
};

class EnglishBackend final : public Backend {
 public:
  Output generate(const Input& in, const OptionValues& options, diag::DiagnosticEngine& /*diags*/) const override {
    return {English(in, options).run(), {}};
  }
};

bool is_number(const std::string& w) {
  return !w.empty() && std::all_of(w.begin(), w.end(), [](char c) { return (c >= '0' && c <= '9') || c == '.' || c == '-'; }) &&
         std::any_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; });
}

// A unit after a number, spelt out.
const char* unit_word(const std::string& w) {
  static const std::map<std::string, const char*> units{
      {"mm", "millimetres"}, {"m", "metres"}, {"kg", "kilograms"}, {"N", "newtons"}, {"N·m", "newton metres"}, {"s", "seconds"}};
  auto it = units.find(w);
  return it == units.end() ? nullptr : it->second;
}

std::string spoken_line(std::string line) {
  // Traces, `[remove-1 file:line:col]`, are for the reader.
  if (auto open = line.find("   ["); open != std::string::npos) line.erase(open);
  std::vector<std::string> words;
  std::string w;
  for (char c : line + " ") {
    if (c == ' ' || c == '\t') {
      if (!w.empty()) words.push_back(w);
      w.clear();
    } else {
      w += c;
    }
  }
  if (words.empty()) return {};
  std::string out;
  bool first = true;
  for (std::size_t i = 0; i < words.size(); ++i) {
    std::string x = words[i];
    if (first && x.size() > 1 && x.back() == '.' && is_number(x.substr(0, x.size() - 1))) {
      x = "Step " + x;
    } else if (x == "√") {
      x = "Check:";
    } else if (const char* u = i > 0 && is_number(words[i - 1]) ? unit_word(x.back() == '.' || x.back() == ',' ? x.substr(0, x.size() - 1) : x) : nullptr) {
      const char last = x.back();
      x = u;
      if (last == '.' || last == ',') x += last;
    } else {
      // `board-7` and `attached-to` are read as words; degrees are said.
      const std::string degree = "°";
      for (std::size_t at; (at = x.find(degree)) != std::string::npos;) x.replace(at, degree.size(), " degrees");
      std::replace(x.begin(), x.end(), '-', ' ');
      std::replace(x.begin(), x.end(), '_', ' ');
      if (std::all_of(x.begin(), x.end(), [](unsigned char c) { return !std::islower(c); })) {
        std::transform(x.begin(), x.end(), x.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
        x = capitalised(x);
      }
    }
    out += (first ? "" : " ") + x;
    first = false;
  }
  const char end = out.back();
  if (end != '.' && end != ':' && end != '?' && end != '!') out += '.';
  return out;
}

}  // namespace

std::string speakable(const std::string& text) {
  std::string out, line;
  for (char c : text + "\n") {
    if (c != '\n') {
      line += c;
      continue;
    }
    std::string said = spoken_line(line);
    if (!said.empty()) out += said + "\n";
    line.clear();
  }
  return out;
}

void register_english(Registry& r) {
  r.add({"english", "English crew procedure",
         "numbered imperative steps with warnings, cautions, checks and concurrency, at the crewmember's skill level",
         ".txt",
         {{"level", OptionSpec::Type::choice, "auto", {"auto", "novice", "expert"},
           "detail: every action (novice) or each task as one step (expert); auto reads the agent's skill-level"},
          {"trace", OptionSpec::Type::flag, "no", {}, "end each step with its plan step and .aip line"}},
         [] { return std::make_unique<EnglishBackend>(); },
         {Document::program},
         spoken_value});
}

}  // namespace aip::codegen
