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

// Another library's hand: `pick`, `drop` and `haul` instead of grasp, release and carry-to,
// `in-hand` for what it holds and `park-spot` for where a thing may be set down. A one-handed
// body twists a knob while the plan holds a lid: translation sets the lid down with the
// library's own primitives, found from their constraints.
const char* const own_hand = R"(
characteristic place { xyz : position
  role coordinates = xyz
}
characteristic thing { spot : place = nil  xyz : position  park-spot : place = nil  taken : bool = no
  role location = spot
  role coordinates = xyz
  role stowage = park-spot
  on pick()   { main-effects { self.taken = yes } }
  on drop()   { preconditions { self.taken = yes }  main-effects { self.taken = no } }
  on haul(P?) { subgoals { self.taken = yes }  main-effects { self.spot = P?  self.xyz = P?.xyz } }
}
characteristic body { limbs : number = 1  span : length = 2 m  spot : place = nil  in-hand : thing = nil
  role arms = limbs
  role reach = span
  role holding = in-hand
  on pick(O?)     { preconditions { self.in-hand = nil }  main-effects { self.in-hand = O? } }
  on drop(O?)     { preconditions { self.in-hand = O? }  main-effects { self.in-hand = nil } }
  on haul(O?, P?) { preconditions { self.in-hand = O? }  side-effects { self.spot = P? } }
  on twist(O?)    { preconditions { self.in-hand = nil } }
}
primitive pick(O? : thing)
primitive drop(O? : thing)
primitive haul(O? : thing, P? : place)
primitive twist(O? : thing)
object bench : place { xyz = (0 m, 0 m, 0 m) }
object shelf : place { xyz = (0.5 m, 0 m, 0 m) }
object lid : thing { spot = bench  xyz = (0 m, 0 m, 0 m)  park-spot = shelf }
object knob : thing { spot = bench  xyz = (0.1 m, 0 m, 0 m) }
agent hand : body { can { pick, drop, haul, twist } }
task hold-and-twist() {
  take : pick(lid)
  turn : twist(knob)
  let  : drop(lid)
  take [<, m] turn
  turn [<, m] let
}
problem twist-under-lid { perform hold-and-twist() }
)";

TEST(TranslateRoles, ALibrarysOwnHandSetsAThingDownThroughItsRoles) {
  auto t = translate_text(own_hand, "twist-under-lid", "hand");
  ASSERT_TRUE(t->result.accepted) << t->reasons();
  EXPECT_EQ(testing::inserted_steps(*t), (std::vector<std::string>{"haul lid shelf", "drop lid", "pick lid", "haul lid bench"}));
  // Without a stowage the one hand is full when the knob is twisted.
  std::string none = own_hand;
  none.replace(none.find("  park-spot = shelf"), std::string("  park-spot = shelf").size(), "");
  auto full = translate_text(none, "twist-under-lid", "hand");
  EXPECT_FALSE(full->result.accepted);
  EXPECT_TRUE(full->says("self.in-hand = nil fails")) << full->reasons();
}

}  // namespace
}  // namespace aip::translate
