// Physical dimensions and units of .aip quantities; values are kept in SI units.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace aip::model {

enum class Dimension : std::uint8_t { none, mass, length, force, angle, time, torque };

[[nodiscard]] std::string_view to_string(Dimension d);
/// The dimension named as a type: `mass`, `length`, … (nullopt for other names).
[[nodiscard]] std::optional<Dimension> dimension_named(std::string_view type_name);

struct Unit {
  Dimension dimension;
  double to_si;  ///< multiply a value in this unit to get SI
};

/// The unit written after a number (`kg`, `cm`, `deg`, …).
[[nodiscard]] std::optional<Unit> unit_named(std::string_view name);
/// The names of the units of `d` (every unit if none is given), in the order of the unit table.
[[nodiscard]] std::vector<std::string> unit_names(std::optional<Dimension> d = std::nullopt);
/// The SI unit of a dimension (`kg`, `m`, `N`, `rad`, `s`, `Nm`), empty for none.
[[nodiscard]] std::string_view si_unit(Dimension d);

}  // namespace aip::model
