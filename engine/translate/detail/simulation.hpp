// Functional simulation: the world as the agent's plan changes it, stage by stage ("virtual
// copies" of the objects, paper §3.3), with the agent's per-arm state; whether a stage's steps
// can be done together as it starts, and what they write.
// Internal to engine/translate: the headers of detail/ are not part of the public API.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "aip/translate/detail/step_model.hpp"
#include "aip/translate/physical.hpp"

namespace aip::translate::detail {

/// A value written over the initial state, and the plan step whose effect it is.
struct Write {
  planner::ConstId value = 0;
  int writer = -1;
};

/// The old writes an `Overlay::set` replaced, for undo.
using Journal = std::vector<std::pair<planner::Fluent, std::optional<Write>>>;

/// The world as a translation simulates it: the initial state and the writes of the steps done.
/// The closure method keeps one per partial ordering (tens of thousands at once), so a write is
/// keyed by a fluent packed into plain integers (an attribute of at most two arguments, as every
/// fluent of a translation is) rather than by a `Fluent` and its argument vector: one allocation
/// per write instead of two, which is what releasing them all costs when a search stops.
class Overlay {
 public:
  explicit Overlay(const planner::State& base) : base_(&base) {}
  [[nodiscard]] std::optional<planner::ConstId> get(const planner::Fluent& f) const {
    if (const Write* w = find(f)) return w->value;
    return base_->get(f);
  }
  /// The step that last wrote `f`, or -1 if its value is the initial state's.
  [[nodiscard]] int writer(const planner::Fluent& f) const {
    const Write* w = find(f);
    return w ? w->writer : -1;
  }
  /// Sets `f`; with a journal, the old write is kept for undo.
  void set(const planner::Fluent& f, Write w, Journal* journal) {
    if (journal) {
      const Write* old = find(f);
      journal->emplace_back(f, old ? std::optional<Write>(*old) : std::nullopt);
    }
    if (const std::optional<Key> k = key(f)) packed_[*k] = w;
    else other_[f] = w;
  }
  /// Undoes the sets journalled after `mark`.
  void undo(Journal& journal, std::size_t mark) {
    while (journal.size() > mark) {
      auto& [f, old] = journal.back();
      if (const std::optional<Key> k = key(f)) {
        if (old) packed_[*k] = *old;
        else packed_.erase(*k);
      } else if (old) {
        other_[f] = *old;
      } else {
        other_.erase(f);
      }
      journal.pop_back();
    }
  }

 private:
  // `attr(a0)` or `attr(a0, a1)` with constant or variable arguments, in plain integers.
  struct Key {
    planner::Symbol attr = 0;
    std::uint32_t a0 = 0, a1 = 0;
    std::uint8_t shape = 0;  ///< the arity, and a bit per argument that is a variable
    friend bool operator==(const Key&, const Key&) = default;
  };
  struct KeyHash {
    std::size_t operator()(const Key& k) const noexcept {
      std::uint64_t h = (static_cast<std::uint64_t>(k.attr) << 40U) ^ (static_cast<std::uint64_t>(k.shape) << 32U);
      h ^= static_cast<std::uint64_t>(k.a0) * 0x9E3779B97F4A7C15ULL;
      h ^= (static_cast<std::uint64_t>(k.a1) + 0x632BE59BD9B4E019ULL) * 0xC2B2AE3D27D4EB4FULL;
      return static_cast<std::size_t>(h ^ (h >> 29U));
    }
  };
  static std::optional<Key> key(const planner::Fluent& f) {
    if (f.args.size() > 2) return std::nullopt;
    Key k;
    k.attr = f.attr;
    k.shape = static_cast<std::uint8_t>(f.args.size());
    if (!f.args.empty()) {
      k.a0 = f.args[0].id;
      if (f.args[0].is_var()) k.shape |= 4U;
    }
    if (f.args.size() > 1) {
      k.a1 = f.args[1].id;
      if (f.args[1].is_var()) k.shape |= 8U;
    }
    return k;
  }
  [[nodiscard]] const Write* find(const planner::Fluent& f) const {
    if (const std::optional<Key> k = key(f)) {
      auto it = packed_.find(*k);
      return it == packed_.end() ? nullptr : &it->second;
    }
    auto it = other_.find(f);
    return it == other_.end() ? nullptr : &it->second;
  }

  const planner::State* base_;
  std::unordered_map<Key, Write, KeyHash> packed_;
  std::unordered_map<planner::Fluent, Write, planner::FluentHash> other_;  ///< fluents of more arguments
};

/// Ground fluents and the values written to them.
using Writes = std::vector<std::pair<planner::Fluent, planner::ConstId>>;

/// A failed attempt to extend an ordering: what failed, for the rejection.
struct Failure {
  Rejection::Kind kind = Rejection::Kind::functional;
  int step = -1, other = -1;
  std::string message;
  const model::Condition* condition = nullptr;
  bool reason = true;  ///< false: a stage the search should not have built, no reason to give

  static Failure not_ready(int step = -1) { return {Rejection::Kind::functional, step, -1, {}, nullptr, false}; }
};

/// A step translation inserts before a stage (a set-down's carry and release, a take-up's grasp
/// and carry back: docs/translation.md, "Setting a held object down"), as its check found it.
struct Inserted {
  int step = -1;  ///< a step of `PlanModel::inserted`, by its index in the model
  std::vector<int> arms;
  Writes writes;
  /// As for a stage: the place a mobile agent goes to before it, and whether that is a move.
  std::optional<planner::ConstId> arrival;
  bool move = false;
};

/// A stage as its check found it: per step, the arms it is done with and what it writes.
struct StageDraft {
  std::vector<std::vector<int>> arms;
  std::vector<Writes> writes;
  /// A mobile agent elsewhere: the place it goes to as the stage starts (where the stage is
  /// worked from), and whether translation inserts its move there (false: where it first works,
  /// the agent's starting place unknown).
  std::optional<planner::ConstId> arrival;
  bool move = false;
  /// The steps inserted before it, in order, and the objects they set down (with the place each
  /// is taken back to) or take up again (nullopt).
  std::vector<Inserted> inserted;
  std::vector<std::pair<planner::ConstId, std::optional<planner::ConstId>>> stowing;
};

/// The agent's plan simulated over the world. Every check reads the world as a stage starts.
class Simulation {
 public:
  /// The domain's constant pool grows by the points that carried parts move to.
  Simulation(planner::Domain& d, const PlanModel& m) : d_(d), m_(m) {}

  /// Whether the agent can do steps x and y at the same time where it and their objects are:
  /// not if one moves the agent, nor if their objects are farther apart than it reaches.
  [[nodiscard]] std::optional<Failure> apart(const Overlay& world, int x, int y) const;

  /// Whether `steps` (plan steps, primitives) can be one stage as it starts in `world`: every
  /// higher-level step not yet started (by `span`) keeps its conditions as it starts with them,
  /// each step's conditions hold on arms of its own (the arm that last worked on its object,
  /// by `last_arm`, tried first), no step undoes another's condition and no two write different
  /// values to one fluent. `draft` receives the arms each step is done with and its writes.
  [[nodiscard]] std::optional<Failure> stage_holds(const Overlay& world, const std::vector<int>& steps,
                                                   const std::vector<std::pair<int, int>>& span,
                                                   const std::map<planner::ConstId, int>& last_arm,
                                                   StageDraft* draft) const;

  /// Where a stage of `steps` is worked from, as it starts in `world`: the place of the first
  /// step's object that has one (a carry starts where its object is); nullopt if none has.
  [[nodiscard]] std::optional<planner::ConstId> work_place(const Overlay& world, const std::vector<int>& steps) const;

  /// Where the agent is in `world` (its `location`), if that is a place.
  [[nodiscard]] std::optional<planner::ConstId> agent_place(const Overlay& world) const;

  /// Whether the agent can be at place `to` while keeping what it holds in `world`: every held
  /// object but those in `carried` (they go with it) within its reach of `to`. `mover` is the
  /// step that moves it there, -1 for a move translation inserts before `before`.
  [[nodiscard]] std::optional<Failure> keeps_hold(const Overlay& world, planner::ConstId to, int mover, int before,
                                                  const std::vector<planner::ConstId>& carried) const;

  /// What the agent's arms hold in `world`, each object once.
  [[nodiscard]] std::vector<planner::ConstId> held(const Overlay& world) const;

  /// Where object `o` is in `world` (its `location`), if that is a place.
  [[nodiscard]] std::optional<planner::ConstId> place_of_object(const Overlay& world, planner::ConstId o) const;

  /// An object or value as failures name it.
  [[nodiscard]] std::string value_text(std::optional<planner::ConstId> v) const;

  /// Whether the agent works from place `at` on something at place `on`: the same place, or
  /// their points within its reach of each other.
  [[nodiscard]] bool within_reach(planner::ConstId at, planner::ConstId on) const;

  /// What step `s` writes when done with `arms`, its values read in `world` as the stage starts.
  /// A whole's parts go where it is carried: a write of its place or point moves them too.
  [[nodiscard]] Writes effects(const Overlay& world, int s, const std::vector<int>& arms) const;

  /// The goal, once every primitive is done.
  [[nodiscard]] std::optional<Failure> goal_holds(const Overlay& world) const;

 private:
  struct View;

  [[nodiscard]] std::optional<Failure> conditions_hold(const Overlay& world, int s, const Writes* extra, int arm) const;
  [[nodiscard]] std::vector<int> arm_preference(const std::map<planner::ConstId, int>& last_arm, int s) const;
  [[nodiscard]] std::optional<planner::ConstId> place_of(const Overlay& world, int s) const;
  [[nodiscard]] planner::Fluent hop(const RootedPath& p, std::size_t i, planner::ConstId at, int arm) const;
  [[nodiscard]] std::optional<planner::ConstId> view_path(const View& v, const RootedPath& p, std::size_t count,
                                                          int arm) const;
  [[nodiscard]] std::string fluent_text(const planner::Fluent& f) const;
  [[nodiscard]] planner::Fluent holding_fluent(int arm) const;

  [[nodiscard]] std::optional<double> distance(planner::ConstId a, planner::ConstId b) const;
  [[nodiscard]] std::string distance_text(planner::ConstId a, planner::ConstId b) const;
  void carry_parts(const Overlay& world, Writes& out) const;

  planner::Domain& d_;
  const PlanModel& m_;
};

}  // namespace aip::translate::detail
