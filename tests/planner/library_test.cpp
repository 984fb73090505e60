// The operator library under a deadline: it makes one task variant per object that can be a
// patient, so with thousands of objects it reads the deadline before each expansion.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>

#include "aip/planner/detail/bindings.hpp"
#include "aip/planner/detail/library.hpp"
#include "aip/planner/world.hpp"
#include "planner/load.hpp"

namespace aip::planner::detail {
namespace {

// Operators that give board-7 a location, counted by visiting them.
int givers_of_location(Domain& d, const World& w, const temporal::Stop* stop, std::string* limit) {
  Library lib(d, w, ExpansionLimits{5'000, stop});
  Bindings b(d);
  b.reset(w.vars);
  Literal l;
  l.fluent.attr = d.symbols.intern("location");
  l.fluent.args.push_back(Term::constant(d.constants.object(d.model.instance("board-7"))));
  l.value = Term::constant(d.constants.object(d.model.instance("trash-bag")));
  int n = 0;
  lib.visit_givers(l, b, [&](const Operator*, int) {
    ++n;
    return true;
  });
  *limit = lib.limit();
  return n;
}

TEST(Library, AStopThatIsDueLeavesTheListAndNamesTheLimit) {
  auto l = testing::load_file("examples/replace-pcb.aip");
  Domain d(l->model);
  const World w = make_world(d, *l->model.problem("replace-board-7"));
  std::string limit;
  const temporal::Stop none;
  EXPECT_GT(givers_of_location(d, w, &none, &limit), 0);
  EXPECT_EQ(limit, "");
  const std::atomic<bool> raised{true};
  const temporal::Stop interrupted(std::chrono::milliseconds{0}, &raised);
  EXPECT_EQ(givers_of_location(d, w, &interrupted, &limit), 0);
  EXPECT_EQ(limit, "interrupted");
}

}  // namespace
}  // namespace aip::planner::detail
