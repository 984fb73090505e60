// The unit table of docs/language.md: every unit's dimension and factor to SI, the dimension
// names used as types, and the SI unit each dimension prints with.
#include <gtest/gtest.h>

#include <numbers>
#include <string_view>

#include "aip/model/units.hpp"

namespace aip::model {
namespace {

struct UnitRow {
  std::string_view name;
  Dimension dimension;
  double to_si;
};

// The table of the language reference, row by row.
constexpr UnitRow documented_units[] = {
    {"kg", Dimension::mass, 1.0},       {"g", Dimension::mass, 1e-3},
    {"m", Dimension::length, 1.0},      {"cm", Dimension::length, 1e-2},
    {"mm", Dimension::length, 1e-3},    {"km", Dimension::length, 1e3},
    {"N", Dimension::force, 1.0},       {"kN", Dimension::force, 1e3},
    {"rad", Dimension::angle, 1.0},     {"deg", Dimension::angle, std::numbers::pi / 180.0},
    {"s", Dimension::time, 1.0},        {"ms", Dimension::time, 1e-3},
    {"min", Dimension::time, 60.0},     {"h", Dimension::time, 3600.0},
    {"Nm", Dimension::torque, 1.0},
};

TEST(Units, EveryDocumentedUnitHasItsDimensionAndFactor) {
  for (const UnitRow& row : documented_units) {
    SCOPED_TRACE(row.name);
    auto u = unit_named(row.name);
    ASSERT_TRUE(u.has_value());
    EXPECT_EQ(u->dimension, row.dimension);
    EXPECT_DOUBLE_EQ(u->to_si, row.to_si);
  }
}

TEST(Units, ConversionsToSi) {
  EXPECT_DOUBLE_EQ(2.5 * unit_named("kg")->to_si, 2.5);
  EXPECT_DOUBLE_EQ(5 * unit_named("cm")->to_si, 0.05);
  EXPECT_DOUBLE_EQ(90 * unit_named("deg")->to_si, std::numbers::pi / 2);
  EXPECT_DOUBLE_EQ(1 * unit_named("min")->to_si, 60.0);
  EXPECT_DOUBLE_EQ(400 * unit_named("g")->to_si, 0.4);
  EXPECT_DOUBLE_EQ(2 * unit_named("h")->to_si, 7200.0);
}

TEST(Units, UnknownUnitsAreRefused) {
  for (std::string_view name : {"", "KG", "Kg", "meter", "metre", "lb", "inch", "sec", "degrees", "n", "M", "nm"}) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(unit_named(name).has_value());
  }
}

TEST(Units, DimensionsNamedAsTypes) {
  EXPECT_EQ(dimension_named("mass"), Dimension::mass);
  EXPECT_EQ(dimension_named("length"), Dimension::length);
  EXPECT_EQ(dimension_named("force"), Dimension::force);
  EXPECT_EQ(dimension_named("angle"), Dimension::angle);
  EXPECT_EQ(dimension_named("time"), Dimension::time);
  EXPECT_EQ(dimension_named("torque"), Dimension::torque);
  // `number` is a basic type of its own, not a dimension; units are not type names.
  for (std::string_view name : {"number", "none", "kg", "m", "Mass", "distance", "bool", ""}) {
    SCOPED_TRACE(name);
    EXPECT_FALSE(dimension_named(name).has_value());
  }
}

TEST(Units, SiUnitOfEachDimension) {
  EXPECT_EQ(si_unit(Dimension::none), "");
  EXPECT_EQ(si_unit(Dimension::mass), "kg");
  EXPECT_EQ(si_unit(Dimension::length), "m");
  EXPECT_EQ(si_unit(Dimension::force), "N");
  EXPECT_EQ(si_unit(Dimension::angle), "rad");
  EXPECT_EQ(si_unit(Dimension::time), "s");
  EXPECT_EQ(si_unit(Dimension::torque), "Nm");
}

TEST(Units, SiUnitsAreUnitsOfFactorOne) {
  for (Dimension d : {Dimension::mass, Dimension::length, Dimension::force, Dimension::angle, Dimension::time,
                      Dimension::torque}) {
    SCOPED_TRACE(to_string(d));
    auto u = unit_named(si_unit(d));
    ASSERT_TRUE(u.has_value());
    EXPECT_EQ(u->dimension, d);
    EXPECT_DOUBLE_EQ(u->to_si, 1.0);
    EXPECT_EQ(dimension_named(to_string(d)), d);  // the name printed is the name parsed
  }
  EXPECT_EQ(to_string(Dimension::none), "number");
}

}  // namespace
}  // namespace aip::model
