// Uses the installed library: the paper's Fig. 5 inference through an assertion network, and the
// compilation finding the installed standard library.
#include <filesystem>
#include <iostream>

#include <aip/aip.hpp>
#include <aip/temporal/assertions.hpp>

int main() {
  using namespace aip::temporal;
  AssertionNetwork net;
  NodeId t1 = net.node("task1"), t2 = net.node("task2"), t3 = net.node("task3");
  net.add(t1, t2, Base::starts);
  net.add(t2, t3, Base::overlaps);
  std::cout << "aip " << aip::version << ": task1 " << to_string(net.query(t1, t3)) << " task3\n";
  const aip::Compilation c;
  std::cout << "data: " << c.options().data_root << "\n";
  const bool stdlib = std::filesystem::is_regular_file(std::filesystem::path(c.options().data_root) / "stdlib" / "primitives.aip");
  return net.query(t1, t3) == (Relation(Base::before) | Base::meets | Base::overlaps) && stdlib ? 0 : 1;
}
