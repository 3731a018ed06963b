// A plan's JSON and text.
#include "api/plan_result.h"

#include <nlohmann/json.hpp>

#include "api/plan_support.h"
#include "api/util.h"
#include "common/format.h"

namespace qtree::api {

using nlohmann::ordered_json;
namespace {

// Refused moves as JSON: where, which object, and (when it says) why and its blockers.
ordered_json RefusalsJson(const std::vector<PlanResult::Refusal>& list) {
  ordered_json out = ordered_json::array();
  for (const PlanResult::Refusal& x : list) {
    ordered_json e = {{"after", x.prefix}, {"object", x.object}};
    if (!x.reason.empty()) e["reason"] = x.reason, e["blockers"] = x.blockers;
    out.push_back(e);
  }
  return out;
}

ordered_json ExplanationJson(const taskplan::NoSolutionExplanation& e) {
  ordered_json reqs = ordered_json::array();
  for (const taskplan::Requirement& q : e.requirements) {
    ordered_json r = {{"object", q.object}};
    if (!q.after.empty()) r["after"] = q.after;
    r["waits_for_one_of"] = q.alternatives;
    reqs.push_back(r);
  }
  return {{"requirements", reqs}, {"move_by_hand", e.by_hand}};
}

}  // namespace

ordered_json StepsJson(const std::vector<PlanStep>& steps) {
  ordered_json out = ordered_json::array();
  for (const PlanStep& s : steps) {
    ordered_json positions;
    for (const auto& [name, p] : s.positions) positions[name] = p;
    ordered_json step = {{"object", s.object}, {"positions", positions}};
    if (!s.margins.empty()) step["margins"] = MarginsJson(s.margins);
    if (s.adjudicated) step["adjudicated"] = true;
    if (s.robust_worlds > 0) {
      step["robust"] = {{"worlds", s.robust_worlds}, {"held", s.robust_held}, {"failures", s.robust_failures},
                        {"worst_margins", MarginsJson(s.robust_worst)}};
    }
    out.push_back(std::move(step));
  }
  return out;
}


std::string PlanResult::ToJson() const {
  ordered_json j;
  j["source"] = source;
  j["policy"] = policy;
  if (search) {
    j["sequence"] = sequence;
    j["found"] = found;
    j["optimal"] = OptionalJson(optimal);
    j["no_solution"] = no_solution;
    j["certificate"] = CertificateJson(certificate);
    j["oracle_calls"] = oracle_calls;
    j["rounds"] = rounds;
    j["named_objects"] = named_objects;
    if (count_optimal) {
      j["optimal_sequences"] = optimal_sequences > 0 ? ordered_json(optimal_sequences) : ordered_json(nullptr);
    }
    if (explanation.found) j["no_solution_explanation"] = ExplanationJson(explanation);
    j["refused"] = RefusalsJson(refused);
    if (lazy) {
      j["proof"] = "lazy";
      j["physics_calls"] = physics_calls;
      j["kinematic_calls"] = kinematic_calls;
      j["physics_audit_calls"] = physics_audit_calls;
      j["verifications"] = verifications;
      j["physics_refusals"] = RefusalsJson(physics_refusals);
      j["relaxation_contradictions"] = RefusalsJson(contradictions);
    }
  } else {
    j["seed"] = seed;
    j["sequence"] = sequence;
    j["found"] = found;
    j["optimal"] = OptionalJson(optimal);
    j["episodes"] = episodes;
    j["oracle_calls"] = oracle_calls;
    j["first_optimal_episode"] = first_optimal_episode;
    j["converged"] = converged;
    j["stopped"] = limited ? ordered_json(stopped) : ordered_json(nullptr);
    j["tree_nodes"] = tree_nodes;
    j["final_epsilon"] = final_epsilon;
    j["qbar_final"] = qbar_final;
    j["optimum"] = {{"sequence", optimum},
                    {"level", optimum.size()},
                    {"certificate", CertificateJson(optimum_certificate)},
                    {"search_oracle_calls", optimum_search_calls}};
    if (lazy) {
      j["lazy"] = {{"physics_calls", physics_calls}, {"kinematic_calls", kinematic_calls},
                   {"trainings", verifications}, {"physics_refusals", RefusalsJson(physics_refusals)}};
    }
  }
  if (!arm.empty()) j["arm"] = arm;
  if (robust_worlds > 0) {
    j["robust"] = {{"worlds", robust_worlds}, {"world_seed", world_seed}, {"plan_held", robust_plan_held}};
  }
  if (!scene.empty()) {
    j["scene"] = scene;
    j["steps"] = StepsJson(steps);
  }
  j["timing"] = {{search ? "search_seconds" : "train_seconds", seconds}};
  return j.dump(2);
}

std::string PlanResult::WorldSeeds() const {
  const auto first = static_cast<unsigned long long>(world_seed);
  if (robust_worlds == 1) return Format("seed %llu", first);
  return Format("seeds %llu-%llu", first, first + static_cast<unsigned long long>(robust_worlds) - 1);
}

std::string PlanResult::RobustText() const {
  if (robust_worlds == 0) return "";
  std::string t = Format("robust: in %d perturbed world%s (%s) the plan held in %d;", robust_worlds,
                         robust_worlds == 1 ? "" : "s", WorldSeeds().c_str(), robust_plan_held);
  for (const PlanStep& s : steps) t += Format(" %s %d/%d", s.object.c_str(), s.robust_held, s.robust_worlds);
  t += "\n";
  for (const PlanStep& s : steps) {
    for (const std::string& f : s.robust_failures) t += "  " + s.object + " refused in " + f + "\n";
  }
  return t;
}

std::string PlanResult::ToText() const {
  const std::string seq = Joined(sequence, " -> ");
  std::string t;
  if (search) {
    const char* verdict = !found ? (no_solution ? "  (no sequence reaches the target)" : "  (not found)")
                          : certificate.proven ? "  (optimal, proven)"
                                               : "  (optimality not proven)";
    t += Format("sequence: %s%s\n", seq.empty() ? "(none)" : seq.c_str(), verdict);
    if (!arm.empty()) t += "for the arm " + arm + "\n";
    t += explanation.ToText();
    t += Format("oracle calls %d in %d rounds, proof: %s%s%s, %.3f s\n", oracle_calls, rounds,
                certificate.proven ? certificate.method.c_str() : "none",
                certificate.assumptions.empty() ? "" : " assuming ", Joined(certificate.assumptions, " and ").c_str(),
                seconds);
    if (count_optimal && optimal_sequences > 0) {
      t += Format("optimal sequences: %lld (every feasible prefix one shorter asked for the target)\n",
                  static_cast<long long>(optimal_sequences));
    }
    for (const std::string& v : certificate.violations) t += "  assumption broken: " + v + "\n";
    if (lazy) {
      t += Format("lazy proof: %d physics calls to verify %d candidate plan%s (%zu refused in physics), %d audit, "
                  "%d kinematic calls\n", physics_calls, verifications, verifications == 1 ? "" : "s",
                  physics_refusals.size(), physics_audit_calls, kinematic_calls);
      for (const Refusal& x : physics_refusals) {
        t += "  refused in physics: " + x.object + " after " + (x.prefix.empty() ? std::string("nothing") : Joined(x.prefix, ", ")) +
             " (" + x.reason + ")\n";
      }
      for (const Refusal& x : contradictions) {
        t += "  not proven: physics allows " + x.object + " after " +
             (x.prefix.empty() ? std::string("nothing") : Joined(x.prefix, ", ")) + ", which the kinematic layer refused\n";
      }
    }
    if (!certificate.stopped.empty()) t += "  stopped: " + certificate.stopped + "\n";
    return t + RobustText();
  }
  const char* verdict = !found ? "  (target not reached)"
                        : !optimal ? "  (optimality unknown)"
                        : *optimal ? "  (optimal)"
                                   : "  (not optimal)";
  t += Format("sequence: %s%s\n", seq.empty() ? "(none)" : seq.c_str(), verdict);
  if (!arm.empty()) t += "for the arm " + arm + "\n";
  t += Format("episodes %d, oracle calls %d, 1st* %d, %s, tree nodes %d, %.3f s\n", episodes, oracle_calls,
              first_optimal_episode,
              limited ? ("stopped: " + stopped).c_str() : converged ? "steady state" : "stopped at Ep_max", tree_nodes,
              seconds);
  return t;
}

Outcome PlanResult::outcome() const {
  if (limited) return Outcome::kLimitReached;
  return found ? Outcome::kFound : Outcome::kNotFound;
}

}  // namespace qtree::api
