// A library that names the engine's properties its own way keeps translation's checks through
// its roles; one that binds no role a check needs is told the check is not made.
#include <gtest/gtest.h>

#include "translate/support.hpp"

namespace aip::translate {
namespace {

using testing::translate_text;

// No stdlib: a place has an `xyz`, a thing a `spot`, the agent `limbs` and a `span`. `Gap` is
// the distance between the two spots.
std::string library(const std::string& gap, bool roles) {
  const std::string r = roles ? "" : "#";
  return R"(
characteristic place { xyz : position
)" + r + R"(  role coordinates = xyz
}
characteristic thing { spot : place = nil  needs : number = 1
)" + r + R"(  role location = spot
)" + r + R"(  role hands-needed = needs
}
characteristic body { limbs : number = 2  span : length = 0.5 m  spot : place = nil
)" + r + R"(  role arms = limbs
)" + r + R"(  role reach = span
}
primitive twist(O? : thing)
object here : place { xyz = (0 m, 0 m, 0 m) }
object there : place { xyz = ()" + gap + R"(, 0 m, 0 m) }
object a : thing { spot = here }
object b : thing { spot = there }
agent hands : body { can { twist } }
task twist-both(X? : thing, Y? : thing) { one : twist(X?)  two : twist(Y?) }
problem both { perform twist-both(a, b) }
)";
}

TEST(TranslateRoles, RenamedPropertiesKeepTheReachCheckBetweenTwoHands) {
  auto near = translate_text(library("0.3 m", true), "both", "hands");
  ASSERT_TRUE(near->result.accepted) << near->reasons();
  EXPECT_EQ(near->result.capacity, 2);
  EXPECT_EQ(near->result.stages.size(), 1U);  // both hands at once: 0.3 m apart, within 0.5 m
  EXPECT_TRUE(near->result.unchecked.empty());
  auto far = translate_text(library("2 m", true), "both", "hands");
  ASSERT_TRUE(far->result.accepted) << far->reasons();
  EXPECT_EQ(far->result.stages.size(), 2U);  // 2 m apart: one after the other
}

TEST(TranslateRoles, ALibraryWithoutTheRolesIsToldWhichChecksAreNotMade) {
  auto t = translate_text(library("2 m", false), "both", "hands");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  EXPECT_EQ(t->result.capacity, 1);  // the arms are not known: one is assumed
  ASSERT_FALSE(t->result.unchecked.empty());
  EXPECT_NE(t->result.unchecked.front().find("no property plays role 'arms'"), std::string::npos)
      << t->result.unchecked.front();
}

}  // namespace
}  // namespace aip::translate
