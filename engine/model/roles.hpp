// Roles: the properties the engine reads by their meaning (where an object is, an agent's reach,
// its arms ...), bound to a library's own names by `role ROLE = PROPERTY` members.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "aip/diag/source.hpp"

namespace aip::model {

struct Characteristic;
struct Instance;
struct Type;
struct Value;
class Model;

/// The engine's vocabulary. Translation and the backends name no property: they ask the model
/// which property plays a role (`Model::role`).
enum class Role : std::uint8_t {
  location,         ///< object: the place a thing (an object, a mobile agent) is at
  coordinates,      ///< position: where a thing or a place is, in the world's frame
  reach,            ///< length: how far the agent reaches from its shoulder
  arms,             ///< number: arms that act at the same time
  hands,            ///< number: hands that close on one object together
  hands_needed,     ///< number: hands an object needs
  payload,          ///< mass: what one arm carries
  mass,             ///< mass: an object's
  holding,          ///< object: what an arm holds
  skill_level,      ///< symbol: how detailed a procedure for the agent is
  base,             ///< position: a fixed agent's mount, in the world's frame
  heading,          ///< angle: the mount's turn about the vertical (the base frame's x axis)
  shoulder_height,  ///< length: the shoulder above the mount, the centre of the reach
  display,          ///< string: the name a person reads for a thing ("the failed board")
  part_number,      ///< string: a part's number, as the PARTS list of a crew procedure gives it
  tool,             ///< string: the tool that drives an object (a fastener's wrench)
  torque_needed,    ///< torque: the torque it takes to turn an object
  action_time,      ///< time: how long one action takes the agent, on average
  approach_direction,  ///< symbol: the side a thing opens toward, the one a hand comes from
  stowage,          ///< object: the place a thing may be set down at while it is not worked on
  size,             ///< length: a thing's largest dimension, the simulator draws it by
  seated_in,        ///< object: the mount a thing is seated in, nil when out (what a procedure installs)
};
inline constexpr std::size_t role_count = 22;

/// `hands-needed`: the name a role is written with.
[[nodiscard]] std::string_view role_name(Role r);
[[nodiscard]] std::optional<Role> role_named(std::string_view name);
/// Every role's name, comma-separated, for diagnostics.
[[nodiscard]] std::string role_names();
/// True if a property of type `t` can play `r`; `role_type_text` says what it needs.
[[nodiscard]] bool role_accepts(Role r, const Type& t);
[[nodiscard]] std::string_view role_type_text(Role r);

/// A role bound by a `role` member.
struct RoleBinding {
  std::string property;
  const Characteristic* in = nullptr;
  diag::SourceRange where;
};

using RoleTable = std::array<std::optional<RoleBinding>, role_count>;

/// The value `o` has for the property that plays `r` in `m`: null when no property plays it or
/// `o` gives it no value.
[[nodiscard]] const Value* role_value(const Model& m, const Instance& o, Role r);

}  // namespace aip::model
