// The unit table.
#include "aip/model/units.hpp"

#include <array>
#include <numbers>
#include <utility>

namespace aip::model {

namespace {
struct NamedUnit {
  std::string_view name;
  Unit unit;
};
constexpr std::array<NamedUnit, 16> units = {{
    {"kg", {Dimension::mass, 1.0}},       {"g", {Dimension::mass, 1e-3}},
    {"m", {Dimension::length, 1.0}},      {"cm", {Dimension::length, 1e-2}},
    {"mm", {Dimension::length, 1e-3}},    {"km", {Dimension::length, 1e3}},
    {"N", {Dimension::force, 1.0}},       {"kN", {Dimension::force, 1e3}},
    {"rad", {Dimension::angle, 1.0}},     {"deg", {Dimension::angle, std::numbers::pi / 180.0}},
    {"s", {Dimension::time, 1.0}},        {"ms", {Dimension::time, 1e-3}},
    {"min", {Dimension::time, 60.0}},     {"h", {Dimension::time, 3600.0}},
    {"Nm", {Dimension::torque, 1.0}},     {"mNm", {Dimension::torque, 1e-3}},
}};
}  // namespace

std::string_view to_string(Dimension d) {
  switch (d) {
    case Dimension::none: return "number";
    case Dimension::mass: return "mass";
    case Dimension::length: return "length";
    case Dimension::force: return "force";
    case Dimension::angle: return "angle";
    case Dimension::time: return "time";
    case Dimension::torque: return "torque";
  }
  return "number";
}

std::optional<Dimension> dimension_named(std::string_view n) {
  for (Dimension d : {Dimension::mass, Dimension::length, Dimension::force, Dimension::angle, Dimension::time,
                      Dimension::torque}) {
    if (to_string(d) == n) return d;
  }
  return std::nullopt;
}

std::optional<Unit> unit_named(std::string_view name) {
  for (const NamedUnit& u : units)
    if (u.name == name) return u.unit;
  return std::nullopt;
}

std::vector<std::string> unit_names(std::optional<Dimension> d) {
  std::vector<std::string> out;
  for (const NamedUnit& u : units)
    if (!d || u.unit.dimension == *d) out.emplace_back(u.name);
  return out;
}

std::string_view si_unit(Dimension d) {
  switch (d) {
    case Dimension::none: return "";
    case Dimension::mass: return "kg";
    case Dimension::length: return "m";
    case Dimension::force: return "N";
    case Dimension::angle: return "rad";
    case Dimension::time: return "s";
    case Dimension::torque: return "Nm";
  }
  return "";
}

}  // namespace aip::model
