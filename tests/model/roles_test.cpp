// Roles: `role ROLE = PROPERTY` binds the property the engine reads by a meaning; a wrong role,
// a property of the wrong type or two properties for one role are diagnostics.
#include <gtest/gtest.h>

#include "model/analysed.hpp"

namespace aip::model {
namespace {

using testing::Analysed;

TEST(Roles, ARoleBindsAPropertyOfAnyNameAndIsReadThroughTheModel) {
  Analysed a(
      "characteristic body { span : length  limbs : number = 2\n"
      "  role reach = span\n  role arms = limbs }\n"
      "characteristic big-body : body { role reach = span }\n"
      "agent r : body { span = 1 m }\n");
  EXPECT_EQ(a.messages(), "");
  ASSERT_TRUE(a.model.role(Role::reach));
  EXPECT_EQ(*a.model.role(Role::reach), "span");
  EXPECT_EQ(*a.model.role(Role::arms), "limbs");
  EXPECT_FALSE(a.model.role(Role::location));
  const Value* v = role_value(a.model, *a.model.instance("r"), Role::reach);
  ASSERT_NE(v, nullptr);
  EXPECT_DOUBLE_EQ(v->quantity.si, 1.0);
}

TEST(Roles, AnUnknownRoleAWrongTypeAndTwoPropertiesForOneRoleAreErrors) {
  Analysed a(
      "characteristic body { span : length  width : length  tag : symbol\n"
      "  role raech = span\n"
      "  role mass = tag\n"
      "  role reach = span\n"
      "  role reach = width }\n");
  EXPECT_EQ(a.ids(), (std::vector<std::string>{"sema_unknown_role", "sema_role_type", "sema_role_conflict"})) << a.messages();
  EXPECT_NE(a.messages().find("unknown role 'raech'; the roles are location, coordinates, reach"), std::string::npos);
  EXPECT_NE(a.messages().find("role 'mass' needs a mass, but 'tag' is symbol"), std::string::npos) << a.messages();
  EXPECT_NE(a.messages().find("role 'reach' cannot be 'width': it is 'span' already"), std::string::npos);
  EXPECT_EQ(*a.model.role(Role::reach), "span");
}

TEST(Roles, ARoleNeedsAPropertyTheCharacteristicHasAndBelongsInACharacteristic) {
  Analysed a(
      "characteristic body { span : length  role reach = spam }\n"
      "agent r : body { role reach = span }\n");
  EXPECT_EQ(a.ids(), (std::vector<std::string>{"sema_unknown_property", "sema_member_not_allowed"})) << a.messages();
}

TEST(Roles, APropertyNamedRoleIsStillAProperty) {
  Analysed a("characteristic job { role : symbol = lead  role skill-level = role }\nobject o : job { role = crew }\n");
  EXPECT_EQ(a.messages(), "");
  EXPECT_EQ(*a.model.role(Role::skill_level), "role");
}

}  // namespace
}  // namespace aip::model
