// The successor generator: applicable actions by counting, for each atom true in a state, the
// actions it is a precondition of; and applying an action to a state in place.
#pragma once

#include <algorithm>
#include <vector>

#include "aip/statespace/ground.hpp"
#include "aip/statespace/state.hpp"

namespace aip::statespace::detail {

class Successors {
 public:
  explicit Successors(const GroundTask& task) : task_(task), pre_of_(task.atoms.size()), count_(task.actions.size(), 0) {
    for (ActionId a = 0; a < task.actions.size(); ++a) {
      if (task.actions[a].pre.empty()) no_pre_.push_back(a);
      for (AtomId p : task.actions[a].pre) pre_of_[p].push_back(a);
    }
  }

  /// The actions applicable in `s`, in increasing id order.
  void applicable(const Word* s, std::vector<ActionId>& out) {
    out.clear();
    touched_.clear();
    for_each_atom(s, words_for(task_.atoms.size()), [&](AtomId p) {
      for (ActionId a : pre_of_[p]) {
        if (count_[a]++ == 0) touched_.push_back(a);
        if (count_[a] == task_.actions[a].pre.size() && none_true(task_.actions[a].pre_not, s)) out.push_back(a);
      }
    });
    for (ActionId a : touched_) count_[a] = 0;
    for (ActionId a : no_pre_) {
      if (none_true(task_.actions[a].pre_not, s)) out.push_back(a);
    }
    std::sort(out.begin(), out.end());
  }

  /// Deletes, then adds (an atom both deleted and added holds after).
  void apply(ActionId a, Word* s) const {
    for (AtomId p : task_.actions[a].del) reset(s, p);
    for (AtomId p : task_.actions[a].add) set(s, p);
  }

 private:
  static bool none_true(const std::vector<AtomId>& atoms, const Word* s) {
    for (AtomId p : atoms) {
      if (test(s, p)) return false;
    }
    return true;
  }

  const GroundTask& task_;
  std::vector<std::vector<ActionId>> pre_of_;
  std::vector<ActionId> no_pre_;
  std::vector<std::uint32_t> count_;
  std::vector<ActionId> touched_;
};

}  // namespace aip::statespace::detail
