// The exhaustive analysis of a problem (the optimum, xi*, xi, xi_t of Eq. 7) and the comparison
// of a scene's two layers.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "api/options.h"
#include "api/plan.h"
#include "api/problem.h"
#include "api/scene.h"

namespace qtree::api {

// The exhaustive analysis: the optimum, how many sequences are optimal (xi*) and feasible (xi)
// of xi_t (Eq. 7), by sets on a set-dependent oracle, else by enumeration.
struct AnalysisResult {
  std::string source;
  size_t obstacles = 0;
  std::string method;                // "sets" or "enumeration"
  std::string oracle;                // what the counts rest on: physics, kinematic, synthetic, custom
  std::optional<bool> solvable;      // none: cut short before any sequence reached the target
  Sequence optimal;                  // a shortest feasible sequence, target last
  int optimal_level = 0;
  std::optional<long double> optimal_sequences;  // xi* (none: out of reach)
  std::optional<long double> feasible_sequences; // xi (none: out of reach)
  double xi_t = 0.0;
  std::optional<long double> oracle_calls;       // none: out of reach
  bool truncated = false;
  std::string count_out_of_reach;    // sets: why the count is out of reach
  std::optional<Certificate> certificate;  // sets: the certified search's
  // enumeration: answers that broke monotonicity (refused after a prefix extending one where
  // it was feasible), and the first few
  std::optional<int64_t> monotonicity_violations;
  std::vector<std::string> violation_examples;
  std::string stopped;               // the limit that cut it, or ""
  bool limited = false;
  // with physics: "lazy" (physics asked only what the kinematic layer allows, its refusals
  // taken as physics's, assuming the relaxation) or "physics" (every question asked of physics)
  std::string proof;
  int physics_questions = 0;         // lazy: questions asked of physics
  int kinematic_refusals = 0;        // lazy: questions the kinematic layer refused
  int kinematic_unreached = 0;       // lazy: of physics's, behind a prefix the kinematic layer refused
  // with physics: per quantity, the feasible move that came closest to its limit
  std::vector<MarginFigure> worst_margins;
  int adjudicated = 0;               // with physics: moves judged again at the reference fidelity

  // Each field: visit(name, member, help): the Python attributes come from it.
  template <class V>
  static void Fields(V& v) {
    v("source", &AnalysisResult::source, "the problem's file or label");
    v("obstacles", &AnalysisResult::obstacles, "obstacles of the problem");
    v("method", &AnalysisResult::method, "sets or enumeration");
    v("oracle", &AnalysisResult::oracle, "what the counts rest on: physics, kinematic, synthetic, custom");
    v("solvable", &AnalysisResult::solvable, "None: cut short before any sequence reached the target");
    v("optimal", &AnalysisResult::optimal, "a shortest feasible sequence, target last");
    v("optimal_level", &AnalysisResult::optimal_level, "its length");
    v("optimal_sequences", &AnalysisResult::optimal_sequences, "xi* (None: out of reach)");
    v("feasible_sequences", &AnalysisResult::feasible_sequences, "xi (None: out of reach)");
    v("xi_t", &AnalysisResult::xi_t, "xi_t of Eq. 7: every sequence");
    v("oracle_calls", &AnalysisResult::oracle_calls, "questions asked (None: out of reach)");
    v("truncated", &AnalysisResult::truncated, "the enumeration was cut");
    v("count_out_of_reach", &AnalysisResult::count_out_of_reach, "sets: why the count is out of reach");
    v("certificate", &AnalysisResult::certificate, "sets: the certified search's");
    v("monotonicity_violations", &AnalysisResult::monotonicity_violations, "enumeration: answers that broke monotonicity");
    v("violation_examples", &AnalysisResult::violation_examples, "the first few of them");
    v("stopped", &AnalysisResult::stopped, "the limit that cut it, or ''");
    v("limited", &AnalysisResult::limited, "cut by a limit: partial");
    v("proof", &AnalysisResult::proof, "with physics: lazy or physics");
    v("physics_questions", &AnalysisResult::physics_questions, "lazy: questions asked of physics");
    v("kinematic_refusals", &AnalysisResult::kinematic_refusals, "lazy: questions the kinematic layer refused");
    v("kinematic_unreached", &AnalysisResult::kinematic_unreached, "lazy: of physics's, behind a prefix the kinematic layer refused");
    v("worst_margins", &AnalysisResult::worst_margins, "with physics: per quantity, the feasible move closest to its limit");
    v("adjudicated", &AnalysisResult::adjudicated, "with physics: moves judged again at the reference fidelity");
  }

  std::string ToJson() const;  // `qtree analyze --json`
  std::string ToText() const;  // `qtree analyze`
  Outcome outcome() const;

 private:
  // A count over xi_t as JSON (null when out of reach).
  nlohmann::ordered_json RatioJson(const std::optional<long double>& count) const;
};

AnalysisResult Analyze(const Problem& problem, const PlanOptions& options);

// The two layers of a scene asked the same questions (`scene analyze --compare`): the lazy
// proof assumes physics refuses every move the kinematic layer refuses.
struct LayerComparison {
  std::string source;
  int questions = 0;          // the kinematic layer's exhaustive analysis asked these
  int compared = 0;           // also asked of physics (their prefix executed in physics)
  int prefix_unreached = 0;   // physics refused a step of their prefix
  int agree = 0;
  struct Case {
    Sequence prefix;
    std::string object, kinematic_reason, physics_reason;
  };
  std::vector<Case> kinematic_yes_physics_no;  // expected, harmless to the proof
  std::vector<Case> kinematic_no_physics_yes;  // breaks the lazy proof's assumption
  bool truncated = false;

  std::string ToJson() const;
  std::string ToText() const;
  // The relaxation holds on every question compared.
  bool relaxation_holds() const { return kinematic_no_physics_yes.empty(); }
};

LayerComparison CompareLayers(const Scene& scene, const PlanOptions& options);

}  // namespace qtree::api
