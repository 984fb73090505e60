// The roles' names and the types their properties must have.
#include "aip/model/roles.hpp"

#include "aip/model/model.hpp"

namespace aip::model {

namespace {

struct RoleInfo {
  std::string_view name;
  Type::Kind kind;
  Dimension dimension;
  std::string_view type_text;
};

constexpr std::array<RoleInfo, role_count> infos{{
    {"location", Type::Kind::object, Dimension::none, "an object (a place)"},
    {"coordinates", Type::Kind::position, Dimension::none, "a position"},
    {"reach", Type::Kind::quantity, Dimension::length, "a length"},
    {"arms", Type::Kind::number, Dimension::none, "a number"},
    {"hands", Type::Kind::number, Dimension::none, "a number"},
    {"hands-needed", Type::Kind::number, Dimension::none, "a number"},
    {"payload", Type::Kind::quantity, Dimension::mass, "a mass"},
    {"mass", Type::Kind::quantity, Dimension::mass, "a mass"},
    {"holding", Type::Kind::object, Dimension::none, "an object"},
    {"skill-level", Type::Kind::symbol, Dimension::none, "a symbol"},
    {"base", Type::Kind::position, Dimension::none, "a position"},
    {"heading", Type::Kind::quantity, Dimension::angle, "an angle"},
    {"shoulder-height", Type::Kind::quantity, Dimension::length, "a length"},
    {"display", Type::Kind::string, Dimension::none, "a string"},
    {"part-number", Type::Kind::string, Dimension::none, "a string"},
    {"tool", Type::Kind::string, Dimension::none, "a string"},
    {"torque-needed", Type::Kind::quantity, Dimension::torque, "a torque"},
    {"action-time", Type::Kind::quantity, Dimension::time, "a time"},
    {"approach-direction", Type::Kind::symbol, Dimension::none, "a symbol"},
    {"stowage", Type::Kind::object, Dimension::none, "an object (a place)"},
    {"size", Type::Kind::quantity, Dimension::length, "a length"},
    {"seated-in", Type::Kind::object, Dimension::none, "an object (a mount)"},
}};

const RoleInfo& info(Role r) { return infos[static_cast<std::size_t>(r)]; }

}  // namespace

std::string_view role_name(Role r) { return info(r).name; }

std::optional<Role> role_named(std::string_view name) {
  for (std::size_t i = 0; i < role_count; ++i) {
    if (infos[i].name == name) return static_cast<Role>(i);
  }
  return std::nullopt;
}

std::string role_names() {
  std::string out;
  for (const RoleInfo& i : infos) out += (out.empty() ? "" : ", ") + std::string(i.name);
  return out;
}

bool role_accepts(Role r, const Type& t) {
  const RoleInfo& i = info(r);
  if (t.is_set || t.kind != i.kind) return false;
  return i.kind != Type::Kind::quantity || t.dimension == i.dimension;
}

std::string_view role_type_text(Role r) { return info(r).type_text; }

const Value* role_value(const Model& m, const Instance& o, Role r) {
  const std::optional<std::string_view> name = m.role(r);
  if (!name) return nullptr;
  auto it = o.values.find(std::string(*name));
  return it == o.values.end() ? nullptr : &it->second;
}

}  // namespace aip::model
