// Writers for the network file formats.
#include <algorithm>
#include <vector>

#include "aip/temporal/io/network_file.hpp"

namespace aip::temporal {

void write_gqr(std::ostream& out, const Network& net, std::string_view name) {
  out << (net.size() == 0 ? 0 : net.size() - 1);
  if (!name.empty()) out << " #" << name;
  out << '\n';
  for (NodeId i = 0; i < net.size(); ++i)
    for (NodeId j = i + 1; j < net.size(); ++j)
      if (!net.get(i, j).is_universal()) out << i << ' ' << j << ' ' << to_gqr(net.get(i, j)) << '\n';
  out << ".\n";
}

namespace {

bool is_integer(std::string_view name) {
  return !name.empty() && std::all_of(name.begin(), name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

}  // namespace

bool is_verdict_word(std::string_view word) {
  return word == "consistent" || word == "inconsistent" || word == "unknown";
}

// Constraints first, then the nodes in none. A lone integer on a file's first line would make it
// read as GQR, and a lone verdict word is refused as an answer, so an unconstrained node with a
// numeric or verdict name is written `3 [=] 3`, which adds the node and constrains nothing.
void write_named(std::ostream& out, const Network& net) {
  std::vector<bool> related(net.size(), false);
  for (NodeId i = 0; i < net.size(); ++i) {
    for (NodeId j = i + 1; j < net.size(); ++j) {
      if (net.get(i, j).is_universal()) continue;
      related[i] = related[j] = true;
      out << net.node(i).name << ' ' << to_string(net.get(i, j)) << ' ' << net.node(j).name << '\n';
    }
  }
  for (NodeId i = 0; i < net.size(); ++i) {
    if (related[i]) continue;
    const std::string& name = net.node(i).name;
    if (is_integer(name) || is_verdict_word(name)) out << name << " [=] " << name << '\n';
    else out << name << '\n';
  }
  out << ".\n";
}

void write_network(std::ostream& out, NetworkFormat format, const Network& net, std::string_view name) {
  if (format == NetworkFormat::gqr) write_gqr(out, net, name);
  else write_named(out, net);
}

}  // namespace aip::temporal
