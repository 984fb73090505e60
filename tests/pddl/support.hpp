// Loading PDDL text or the shared benchmark suite for the tests, with diagnostics at hand.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "aip/diag/render.hpp"
#include "aip/pddl/pddl.hpp"
#include "aip/pddl/validate.hpp"
#include "aip/statespace/ground.hpp"
#include "aip/statespace/search.hpp"

namespace aip::pddl::testing {

struct Loaded {
  diag::SourceManager sources;
  diag::DiagnosticEngine diags;
  std::optional<Task> task;

  [[nodiscard]] std::string listing() const {
    std::ostringstream out;
    diag::render_text(out, sources, diags.diagnostics());
    return out.str();
  }
};

/// Four rooms, doors between them given by the problem, a light in each: the searches' small task.
inline const char* const kHallDomain = R"(
(define (domain hall)
  (:requirements :strips :typing)
  (:types room)
  (:predicates (at ?r - room) (door ?a ?b - room) (lit ?r - room))
  (:action go :parameters (?a ?b - room) :precondition (and (at ?a) (door ?a ?b)) :effect (and (at ?b) (not (at ?a))))
  (:action light :parameters (?r - room) :precondition (at ?r) :effect (lit ?r)))
)";

/// A hall problem starting in r1, with `doors` among the initial facts.
inline std::string hall_problem(const std::string& doors, const std::string& goal) {
  return "(define (problem h) (:domain hall) (:objects r1 r2 r3 r4 - room) (:init (at r1) " + doors + ") (:goal " +
         goal + "))";
}

inline std::unique_ptr<Loaded> load_text(const std::string& domain, const std::string& problem) {
  auto l = std::make_unique<Loaded>();
  auto d = l->sources.add("domain.pddl", domain);
  auto p = l->sources.add("problem.pddl", problem);
  l->task = load_task(l->sources, d, p, l->diags);
  return l;
}

inline std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// The benchmark suite beside the repository (../shared/pddl), or empty if it is absent.
inline std::filesystem::path suite_dir() {
  std::filesystem::path dir = std::filesystem::path(AIP_SOURCE_DIR) / ".." / "shared" / "pddl";
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path{};
}

inline std::unique_ptr<Loaded> load_files(const std::filesystem::path& domain, const std::filesystem::path& problem) {
  auto l = std::make_unique<Loaded>();
  auto d = l->sources.add(domain.string(), read_file(domain));
  auto p = l->sources.add(problem.string(), read_file(problem));
  l->task = load_task(l->sources, d, p, l->diags);
  return l;
}

/// The grounded task, without limits.
inline statespace::GroundTask ground(const Task& t) {
  return statespace::ground(t, std::chrono::steady_clock::time_point::max(), 1'000'000).task;
}

/// Searches with default options (no time limit) after grounding.
inline statespace::SearchResult solve(const Task& t, statespace::GroundTask& g,
                                      statespace::SearchOptions o = {}) {
  g = statespace::ground(t, std::chrono::steady_clock::time_point::max(), 1'000'000).task;
  return statespace::search(g, o);
}

/// The plan as validator steps, through the IPC text and back (as `aipc pddl validate` reads it).
inline bool plan_is_valid(Loaded& l, const statespace::GroundTask& g, const std::vector<statespace::ActionId>& plan) {
  std::vector<std::string> names;
  for (statespace::ActionId a : plan) names.push_back(g.name(*l.task, a));
  auto f = l.sources.add("plan.txt", write_plan(names));
  auto steps = read_plan(l.sources, f, l.diags);
  if (!steps) return false;
  return validate(*l.task, *steps, {f, 0, 1}, l.diags);
}

inline bool plan_is_valid(Loaded& l, const statespace::GroundTask& g, const statespace::SearchResult& r) {
  return plan_is_valid(l, g, r.plan);
}

}  // namespace aip::pddl::testing
