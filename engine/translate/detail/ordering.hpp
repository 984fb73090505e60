// Orderings in stages, as both methods build them: which primitives can be the next stage,
// whether a stage can be, adding one to an ordering and taking it off again, the failures seen
// on the way, and the agent's plan made of the ordering found.
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "aip/translate/detail/simulation.hpp"
#include "aip/translate/detail/step_model.hpp"
#include "aip/translate/translate.hpp"

namespace aip::translate::detail {

/// A mobile agent's arrival at the place a stage is worked from (docs/translation.md,
/// "Refinement for a mobile agent").
struct Arrival {
  planner::ConstId place = 0;
  bool move = false;  ///< a move translation inserts; false: the agent's first place
};

/// An ordering as it is built: its stages and the world after them. Primitives are named by
/// their index in `PlanModel::primitives`.
struct Progress {
  explicit Progress(const planner::State& base) : world(base) {}
  std::vector<char> scheduled;             ///< per primitive index
  std::vector<int> pending;                ///< per primitive index: unscheduled steps that cannot follow it
  std::vector<int> remaining;              ///< per plan step: unscheduled primitives under it
  std::vector<std::pair<int, int>> span;   ///< per plan step
  std::vector<std::vector<int>> arms;      ///< per primitive index: the arms it is done with
  std::map<planner::ConstId, int> last_arm;  ///< per object: the arm that last worked on it
  Overlay world;
  Ordering stages;
  std::vector<std::optional<Arrival>> arrivals;  ///< per stage
  std::vector<std::vector<Inserted>> inserted;   ///< per stage: the steps inserted before it
  /// The objects translation has set down at their stowage, each with the place it is taken
  /// back to before the next step on it (docs/translation.md, "Setting a held object down").
  std::map<planner::ConstId, planner::ConstId> stowed;
  std::size_t done = 0;
};

/// What `OrderingSearch::apply` changed, for `revert`.
struct Undo {
  std::vector<int> stage;
  std::vector<std::pair<int, std::pair<int, int>>> spans;
  std::vector<std::pair<planner::ConstId, std::optional<int>>> last_arms;
  std::vector<std::pair<planner::ConstId, std::optional<planner::ConstId>>> stowed;
  std::size_t journal = 0;
};

/// Where a failure was met, for `note_failure`: the stage count of the partial ordering it
/// was met on and its rank among those of that stage count. The closure method's depth-first
/// enumeration passes them so that the failures kept are those a breadth-first one would meet
/// first; failures of equal rank keep the order they are noted in.
struct FailureRank {
  std::size_t level = 0;
  std::uint64_t visit = 0;
  friend bool operator<(const FailureRank& a, const FailureRank& b) {
    return a.level != b.level ? a.level < b.level : a.visit < b.visit;
  }
};

/// The machinery both methods share. It reads `network` (the agent-dependent network, pruned
/// before the search starts) as it stands.
class OrderingSearch {
 public:
  OrderingSearch(const PlanModel& m, const Simulation& sim, const temporal::Network& network,
                 const planner::State& initial);

  [[nodiscard]] const PlanModel& model() const { return m_; }
  /// The plan step of primitive index `a`.
  [[nodiscard]] int primitive(int a) const { return m_.primitives[static_cast<std::size_t>(a)]; }
  [[nodiscard]] temporal::Relation rel(int x, int y) const;

  /// The empty ordering.
  [[nodiscard]] Progress start() const;

  /// The primitives that may be in the next stage: those whose steps that cannot follow them
  /// are done, or few enough to share the stage with them.
  [[nodiscard]] std::vector<int> available(const Progress& p) const;

  /// The unscheduled primitives that cannot follow `a`: they must share its stage.
  [[nodiscard]] std::vector<int> partners(const Progress& p, int a) const;

  /// Whether `stage` (primitive indices) can be the next stage; nullopt if it can. `draft`
  /// receives the arms each of its steps is done with and what they write.
  [[nodiscard]] std::optional<Failure> check_stage(const Progress& p, const std::vector<int>& stage,
                                                   StageDraft* draft = nullptr) const;

  /// Adds `stage` to the ordering as `check_stage` drafted it on `p`; with an undo record, as
  /// the depth-first search needs. Returns the failure of a constraint that the stage settles,
  /// if one fails.
  std::optional<Failure> apply(Progress& p, const std::vector<int>& stage, const StageDraft& draft, Undo* undo);

  /// Takes the stage `u` recorded off the ordering.
  void revert(Progress& p, Undo& u);

  /// The goal, once every primitive is done.
  [[nodiscard]] std::optional<Failure> goal_holds(const Progress& p) const { return sim_.goal_holds(p.world); }

  /// Keeps the deepest failures seen, the first (by rank, then as noted) of each message: the
  /// reasons given when no ordering is found.
  void note_failure(const Progress& p, const Failure& f, FailureRank rank = {});

  /// The schedule: the stages, each step on the arms the search chose, the spans of every step
  /// and the writes of each stage replayed.
  void accept(const Progress& p, AgentPlan& out) const;

  /// No ordering: the failures that got furthest become the rejections.
  void reject(AgentPlan& out);

  /// After a search that rejected the agent (not one a limit stopped): true if a second one
  /// may set held objects down (the agent can set down one the plan acts on), and then the
  /// switch to it, with the rejections and failures seen forgotten. The first search inserts
  /// only moves, so a plan that needs no set-down keeps the ordering it has without them.
  [[nodiscard]] bool retry_with_set_down(AgentPlan& out);

 private:
  void insert_steps(const Progress& p, AgentPlan& out, std::vector<std::vector<std::vector<StateWrite>>>& inserted) const;
  [[nodiscard]] std::optional<Failure> check_moves(const Overlay& world, const std::vector<int>& steps, StageDraft& d) const;
  [[nodiscard]] std::optional<Failure> check_in(const Overlay& world, const std::vector<int>& steps,
                                                const std::vector<std::pair<int, int>>& span,
                                                const std::map<planner::ConstId, int>& last_arm, StageDraft& d) const;
  void play(Overlay& world, const Inserted& in, Journal* journal) const;
  [[nodiscard]] std::optional<Failure> check_world(const Progress& p, const std::vector<int>& steps,
                                                   const std::vector<planner::ConstId>& set_down, StageDraft& d) const;
  [[nodiscard]] std::optional<Failure> check_with_stowage(const Progress& p, const std::vector<int>& steps, StageDraft& d) const;
  // True if `y` cannot be in a later stage than `x`.
  [[nodiscard]] bool cannot_follow(int x, int y) const;

  const PlanModel& m_;
  const Simulation& sim_;
  const temporal::Network& network_;
  const planner::State& initial_;
  std::vector<std::vector<int>> blocks_;       ///< per primitive b: the primitives a that b cannot follow
  std::vector<std::vector<int>> blockers_;     ///< per primitive a: the primitives b that cannot follow it
  std::vector<std::vector<int>> constraints_;  ///< per plan step: the steps whose relation stages settle late
  Journal journal_;
  // A failure kept, with where it was met: its rank and then the order it was noted in.
  struct Kept {
    Failure failure;
    FailureRank rank;
    std::uint64_t noted = 0;
    [[nodiscard]] bool before(const Kept& o) const {
      return rank < o.rank || (!(o.rank < rank) && noted < o.noted);
    }
  };
  std::size_t deepest_ = 0;
  std::uint64_t noted_ = 0;
  std::vector<Kept> failures_;
  std::vector<Kept> simultaneous_;
  bool set_down_ = false;
};

/// Records that a limit stopped the search, as a rejection of kind `limit`.
void limit_reached(AgentPlan& out, std::string what);

}  // namespace aip::translate::detail
