// Task instances as the planner sees them: a higher-level task expanded into the hierarchy of
// its subtasks down to primitive leaves, every condition and effect compiled to literals over
// one variable space, and the whole hierarchy in one temporal network (a child lies within its
// parent: [s, d, f, =]; siblings as the task's links say), closed by path consistency.
//
// A leaf's conditions and effects are the functional constraints of its patient: of the
// object's characteristics when the patient is bound to an object, of the variable's
// characteristic otherwise (the paper's pattern matching of Fig. 2: instantiating a variable to
// an object or to a characteristic adds that object's or characteristic's constraints).
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "aip/model/model.hpp"
#include "aip/planner/term.hpp"
#include "aip/temporal/network.hpp"
#include "aip/temporal/path_consistency.hpp"

namespace aip::planner {

/// Interned symbols and constants of one model, shared by everything planned over it.
class Domain {
 public:
  explicit Domain(const model::Model& model);

  const model::Model& model;
  SymbolTable symbols;
  ConstantPool constants;

  /// The characteristics that declare a property of this name (its own declarations).
  [[nodiscard]] const std::vector<const model::Characteristic*>& declaring(std::string_view attr) const;

  /// Per object that has parts (the language's `parts`), its parts at any depth, each once:
  /// what goes where the whole is carried. Found once, with the domain.
  [[nodiscard]] const std::unordered_map<ConstId, std::vector<ConstId>>& parts() const { return parts_; }

 private:
  std::unordered_map<std::string, std::vector<const model::Characteristic*>> declaring_;
  std::unordered_map<ConstId, std::vector<ConstId>> parts_;
};

struct VarInfo {
  std::string name;  ///< as written, with the labels of the subtasks it is local to: `take.Slot`
  const model::Characteristic* restriction = nullptr;  ///< what its object must have, if known
  bool derived = false;  ///< holds the value read from a path (`Slot?.observation-pt`)
};

/// The variables of one expansion (or, later, of one plan).
struct VarSpace {
  std::vector<VarInfo> vars;
  VarId fresh(std::string name, const model::Characteristic* restriction = nullptr) {
    vars.push_back({std::move(name), restriction, false});
    return static_cast<VarId>(vars.size() - 1);
  }
};

/// One object a quantified condition ranges over, and the ways the condition can hold for it:
/// `cases[0]` is its body; each later case is one way its range fails (a condition of the range
/// false, or a path of it through nil). Each case is a conjunction of literals.
struct QuantifiedMember {
  const model::Instance* object = nullptr;
  std::vector<std::vector<Literal>> cases;
};

/// A quantified condition (`forall`) of a node, compiled for every object of its characteristic
/// the model declares (the plan keeps those of its world). `outer` and `self` are the terms the
/// scope gives it, which the independent checker reads it with.
struct Quantified {
  const model::Forall* origin = nullptr;
  std::vector<std::pair<std::string, Term>> outer;
  std::optional<Term> self;
  std::vector<QuantifiedMember> members;
};

/// One node of an expansion: the task itself (node 0), a higher-level subtask or a primitive.
struct ExpansionNode {
  std::string label;  ///< dotted path of subtask labels from the root; the root's is empty
  int parent = -1;
  const model::Task* task = nullptr;            ///< a higher-level task, or
  const model::Primitive* primitive = nullptr;  ///< a primitive (a leaf)
  const model::Subtask* subtask = nullptr;      ///< the subtask of the parent it instantiates; null for the root
  std::vector<Term> args;
  std::vector<Literal> subgoals;       ///< may be achieved by inserting steps
  std::vector<Literal> preconditions;  ///< must hold already: never subgoaled
  std::vector<Effect> effects;         ///< leaves only
  std::vector<Quantified> quantified;  ///< quantified subgoals and preconditions
  std::vector<int> children;
  std::vector<const model::Constraint*> constraints;  ///< leaves: the functional constraints applied
};

struct Expansion {
  VarSpace vars;
  std::vector<ExpansionNode> nodes;
  temporal::Network network;  ///< over nodes, closed; consistent unless `error` is set
  std::string error;          ///< why the expansion is unusable (too large, inconsistent)
  /// Set with `error` when a limit stopped the expansion (its size, the time limit, an
  /// interrupt) rather than the task itself: which limit, as an `unknown` answer names it.
  std::string limit;
  [[nodiscard]] std::vector<int> leaves() const;
};

struct ExpansionLimits {
  /// Nodes of one expansion, checked as each is added and so before the network over them is
  /// allocated (a dense matrix: 2 bytes per pair, 128 MiB at 5,000 nodes, whose capacity
  /// rounds up to 8,192). The planner passes its step limit: a larger expansion cannot be
  /// placed in a plan anyway.
  std::size_t max_nodes = 5'000;
  /// Read while the hierarchy's network is closed (path consistency over thousands of nodes
  /// takes minutes); may be null. Must outlive the call.
  const temporal::Stop* stop = nullptr;
};

/// Expands `task` with its parameters bound to `args` (a variable term for a free parameter;
/// the restriction of each fresh variable comes from its declared type and, failing that, from
/// the one characteristic that declares an attribute read on it).
/// `prebound` binds variables of the task's scopes to objects by their dotted names (`New`,
/// `put.Front`): the planner binds the variable an action's patient is to the object whose
/// constraints give the effect it needs.
[[nodiscard]] Expansion expand(Domain& domain, const model::Task& task, const std::vector<std::optional<ConstId>>& args,
                               const ExpansionLimits& limits = {}, const std::map<std::string, ConstId>& prebound = {});

/// One primitive as an expansion of a single leaf (node 0).
[[nodiscard]] Expansion expand_primitive(Domain& domain, const model::Primitive& p,
                                         const std::vector<std::optional<ConstId>>& args);

/// Compiles the conditions of one scope; `names` maps its variables to terms, and a variable not
/// in it becomes a fresh variable of `vars` (and is added).
[[nodiscard]] std::vector<Literal> compile_conditions(Domain& d, VarSpace& vars, std::map<std::string, Term>& names,
                                                      const std::vector<model::Condition>& conditions,
                                                      const Term& self = {});

/// The same for one condition, which must outlive the literals (they point at it).
[[nodiscard]] std::vector<Literal> compile_condition(Domain& d, VarSpace& vars, std::map<std::string, Term>& names,
                                                     const model::Condition& condition, const Term& self = {});

/// Compiles `f` in a scope whose variables `names` gives (and `self`, in a constraint): its body
/// and the negations of its range for every object of its characteristic (quantified.cpp).
[[nodiscard]] Quantified compile_forall(Domain& d, VarSpace& vars, const std::map<std::string, Term>& names,
                                        std::optional<Term> self, const model::Forall& f);

/// The task's constraints as seen from outside (paper §2.2, task abstraction): the conditions
/// of its nodes not established inside the group, and the effects that reach past it.
struct Abstraction {
  std::vector<Literal> subgoals;
  std::vector<Literal> preconditions;
  std::vector<Effect> main_effects;
  std::vector<Effect> side_effects;
  /// For each abstracted condition and effect, the label of the node it comes from.
  std::vector<std::string> subgoal_from, precondition_from, main_from, side_from;
  /// For each abstracted effect, the node and the index of the effect in it.
  std::vector<std::pair<int, int>> main_at, side_at;
  /// The direct subtasks that can start / finish the task (labels), from its own network.
  std::vector<std::string> begin_set, end_set;
};

[[nodiscard]] Abstraction abstract(const Domain& d, const Expansion& e);

/// `attr(arg) op value` in the language's own notation: `O?.attached-p = yes`.
[[nodiscard]] std::string to_string(const Domain& d, const VarSpace& vs, const Term& t);
[[nodiscard]] std::string to_string(const Domain& d, const VarSpace& vs, const Literal& l);
[[nodiscard]] std::string to_string(const Domain& d, const VarSpace& vs, const Effect& e);

/// The abstraction of every task of the model at its declared parameter types, as text: what
/// `aipc dump --model` prints after the model.
[[nodiscard]] std::string dump_abstractions(const model::Model& model);

}  // namespace aip::planner
