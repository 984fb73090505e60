// h_add by a Dijkstra-like exploration with a bucket queue (unit costs give integer costs);
// h_FF by marking best supporters back from the goal.
#include "aip/statespace/relaxed.hpp"

namespace aip::statespace {

namespace {

constexpr ActionId no_action = ~ActionId{0};

}  // namespace

RelaxedHeuristic::RelaxedHeuristic(const GroundTask& task, HeuristicKind kind)
    : task_(task),
      kind_(kind),
      pre_of_(task.atoms.size()),
      atom_cost_(task.atoms.size()),
      supporter_(task.atoms.size()),
      unmet_(task.actions.size()),
      action_cost_(task.actions.size()),
      marked_(task.actions.size(), 0) {
  for (ActionId a = 0; a < task.actions.size(); ++a) {
    if (task.actions[a].pre.empty()) no_pre_.push_back(a);
    for (AtomId p : task.actions[a].pre) pre_of_[p].push_back(a);
  }
}

void RelaxedHeuristic::explore(const Word* s) {
  std::fill(atom_cost_.begin(), atom_cost_.end(), dead_end);
  std::fill(supporter_.begin(), supporter_.end(), no_action);
  for (ActionId a = 0; a < task_.actions.size(); ++a) {
    unmet_[a] = static_cast<std::uint32_t>(task_.actions[a].pre.size());
    action_cost_[a] = 1;
  }
  for (auto& b : buckets_) b.clear();
  if (buckets_.empty()) buckets_.resize(1);
  for_each_atom(s, words_for(task_.atoms.size()), [&](AtomId p) {
    atom_cost_[p] = 0;
    buckets_[0].push_back(p);
  });
  auto reach = [&](ActionId a) {
    const std::int64_t c = action_cost_[a];
    for (AtomId q : task_.actions[a].add) {
      if (c < atom_cost_[q]) {
        atom_cost_[q] = c;
        supporter_[q] = a;
        if (buckets_.size() <= static_cast<std::size_t>(c)) buckets_.resize(static_cast<std::size_t>(c) + 1);
        buckets_[static_cast<std::size_t>(c)].push_back(q);
      }
    }
  };
  for (ActionId a : no_pre_) reach(a);
  // Goals reached so far: the exploration stops once every goal atom is settled.
  std::size_t goals_left = task_.goal.size();
  for (std::size_t c = 0; c < buckets_.size() && goals_left > 0; ++c) {
    for (std::size_t i = 0; i < buckets_[c].size(); ++i) {
      AtomId p = buckets_[c][i];
      if (atom_cost_[p] != static_cast<std::int64_t>(c)) continue;  // settled cheaper before
      for (ActionId a : pre_of_[p]) {
        action_cost_[a] += static_cast<std::int64_t>(c);
        if (--unmet_[a] == 0) reach(a);
      }
    }
    for (AtomId g : task_.goal) {
      if (atom_cost_[g] == static_cast<std::int64_t>(c)) --goals_left;
    }
  }
}

void RelaxedHeuristic::mark(AtomId p, const Word* s, std::vector<ActionId>* preferred, std::int64_t& count) {
  const ActionId a = supporter_[p];
  if (a == no_action || marked_[a] == epoch_) return;  // true in s, or already in the plan
  marked_[a] = epoch_;
  ++count;
  bool applicable = true;
  for (AtomId q : task_.actions[a].pre) {
    applicable = applicable && test(s, q);
    mark(q, s, preferred, count);
  }
  if (applicable && preferred != nullptr) preferred->push_back(a);
}

std::int64_t RelaxedHeuristic::evaluate(const Word* s, std::vector<ActionId>* preferred) {
  explore(s);
  std::int64_t sum = 0;
  for (AtomId g : task_.goal) {
    if (atom_cost_[g] == dead_end) return dead_end;
    sum += atom_cost_[g];
  }
  if (kind_ == HeuristicKind::add && preferred == nullptr) return sum;
  if (++epoch_ == 0) {
    std::fill(marked_.begin(), marked_.end(), 0);
    epoch_ = 1;
  }
  std::int64_t count = 0;
  for (AtomId g : task_.goal) mark(g, s, preferred, count);
  return kind_ == HeuristicKind::add ? sum : count;
}

}  // namespace aip::statespace
