// Planning: a plan by the blocker-guided search, by the lazy proof or by a Q-Tree training,
// with its certificate and the steps replayed.
#include "api/plan.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "api/internal.h"
#include "api/plan_support.h"
#include "api/robust.h"
#include "api/util.h"
#include "common/error.h"
#include "common/format.h"
#include "common/interrupt.h"
#include "common/json_position.h"
#include "oracle/physics_oracle.h"
#include "oracle/record_json.h"
#include "taskplan/lazy_search.h"
#include "taskplan/qtree.h"
#include "taskplan/robust_gate.h"
#include "taskplan/tree_dot.h"

namespace qtree::api {

using oracle::PhysicsOracle;

namespace {

// Where a cache file holds the answer to (prefix, object): its "feasible" value (line 1 when
// the file no longer says).
TextPosition PlaceOfCachedAnswer(const std::string& cache, const taskplan::Sequence& prefix, const std::string& object) {
  const std::string text = ReadFile(cache);
  try {
    const nlohmann::json j = nlohmann::json::parse(text);
    const nlohmann::json& answers = j.at("answers");
    for (size_t i = 0; i < answers.size(); ++i) {
      if (answers[i].at("sequence") == prefix && answers[i].at("object") == object) {
        const TextPosition p = PositionOfPointer(text, "/answers/" + std::to_string(i) + "/feasible");
        if (p.line > 0) return p;
      }
    }
  } catch (const std::exception&) {
  }
  return {1, 1};
}

// With a cache, the sequence about to be reported is asked again of a fresh oracle (no cache)
// on a synthetic problem (a scene's plan is replayed in physics by StepsOf anyway): an edited or
// stale cache cannot make a wrong plan look right.
void CheckWithoutCache(const Problem& problem, const PlanOptions& o, const taskplan::Sequence& sequence) {
  if (o.cache.empty() || !problem.synthetic() || sequence.empty()) return;
  std::shared_ptr<taskplan::FeasibilityOracle> live = problem.MakeOracle(o);
  for (size_t k = 0; k < sequence.size(); ++k) {
    const taskplan::Sequence prefix(sequence.begin(), sequence.begin() + k);
    if (!live->Ask(prefix, sequence[k]).feasible) {
      const TextPosition at = PlaceOfCachedAnswer(o.cache, prefix, sequence[k]);
      throw InputError({InputProblem{o.cache, at.line, at.column,
                                     "its answers contradict the oracle (" + sequence[k] + " after " +
                                         (prefix.empty() ? std::string("nothing") : Joined(prefix, ", ")) +
                                         " is refused): the cache is stale or was edited; remove it"}});
    }
  }
}

// Whether a sequence of this length is optimal by the certificate: true, false, or none when
// the certificate does not say.
std::optional<bool> OptimalFlag(bool found, size_t length, const taskplan::SearchResult& best) {
  if (!found) return false;
  if (!best.certificate.proven || !best.found) return std::nullopt;
  if (length < best.sequence.size()) return std::nullopt;  // a shorter sequence: the proof was wrong
  return length == best.sequence.size();
}

// The refusals among an oracle's answers, in the order they were asked.
std::vector<PlanResult::Refusal> RefusedOf(const std::vector<std::pair<taskplan::Question, taskplan::Answer>>& answered) {
  std::vector<PlanResult::Refusal> out;
  for (const auto& [q, a] : answered) {
    if (!a.feasible) out.push_back({q.relocated, q.object, a.reason, a.blockers});
  }
  return out;
}

// The search of a plan on a scene or a synthetic problem: its result and the steps replayed.
void Finish(const Problem& problem, taskplan::FeasibilityOracle* oracle, PlanResult* r) {
  r->source = problem.source();
  if (const Scene* s = problem.scene(); s != nullptr && s->spec().arm) r->arm = s->spec().arm->name;
  if (auto* physics = dynamic_cast<PhysicsOracle*>(oracle); physics != nullptr && r->found && !r->limited) {
    r->scene = problem.source();
    r->steps = StepsOf(physics, r->sequence);
  }
}

// The questions a search asked as Graphviz DOT (options.tree_depth levels), also drawn into
// options.tree when set.
std::string DrawSearch(const PlanOptions& o, const taskplan::FeasibilityOracle& oracle, const Sequence& plan,
                       const std::string& title) {
  taskplan::TreeDrawing d;
  d.max_depth = o.tree_depth;
  d.title = title;
  const std::string dot = taskplan::SearchDot(oracle.Answered(), plan, oracle.Target(), d);
  if (!o.tree.empty()) WriteTreePicture(dot, o.tree);
  return dot;
}

// What a search's result says, into a plan's.
void TakeSearch(const taskplan::SearchResult& s, const PlanOptions& o, PlanResult* r) {
  r->policy = "search";
  r->search = true;
  r->seed = o.seed;
  r->sequence = s.sequence;
  r->found = s.found;
  if (s.found && s.certificate.proven) r->optimal = true;
  r->no_solution = s.no_solution;
  r->certificate = s.certificate;
  r->oracle_calls = s.oracle_calls;
  r->rounds = s.rounds;
  r->named_objects = s.named_objects;
  r->count_optimal = o.count_optimal;
  r->optimal_sequences = s.optimal_count;
}

PlanResult PlanBySearch(const Problem& problem, const PlanOptions& o, taskplan::FeasibilityOracle* oracle) {
  const Stopwatch clock;
  const taskplan::SearchResult s = Certified(oracle, o, true, o.count_optimal);
  PlanResult r;
  r.tree_dot = DrawSearch(o, *oracle, s.sequence,
                          "blocker-guided search on " + problem.source() + ": " + std::to_string(s.oracle_calls) +
                              " questions; the plan in green, refusals in red");
  r.seconds = clock.Seconds();
  r.limited = CallLimitPassed();
  CheckWithoutCache(problem, o, s.sequence);
  if (!o.cache.empty()) oracle->SaveCache(o.cache);
  TakeSearch(s, o, &r);
  if (r.no_solution) r.explanation = taskplan::ExplainNoSolution(oracle->Answered(), oracle->Obstacles(), oracle->Target());
  r.refused = RefusedOf(oracle->Answered());
  Finish(problem, oracle, &r);
  return r;
}

// A lazy run's physics refusals in a plan's terms.
std::vector<PlanResult::Refusal> RefusalsOf(const std::vector<taskplan::LazyRefusal>& list) {
  std::vector<PlanResult::Refusal> out;
  for (const taskplan::LazyRefusal& x : list) out.push_back({x.prefix, x.object, x.answer.reason, x.answer.blockers});
  return out;
}

// A training explored on the kinematic layer, its final sequence executed in physics (and
// trained again past every physics refusal); judged against the lazy proof's optimum.
PlanResult TrainLazily(const Problem& problem, const PlanOptions& o, taskplan::FeasibilityOracle* physics,
                       const taskplan::QTreeOptions& options, const std::function<void(const taskplan::Progress&)>& show) {
  PlanOptions kinematic_options = o;
  kinematic_options.no_physics = true;
  const std::shared_ptr<taskplan::FeasibilityOracle> kinematic = problem.MakeOracle(kinematic_options);
  const Stopwatch clock;
  const taskplan::LazyTraining l = taskplan::LazyTrain(kinematic.get(), physics, options, 16, show);
  PlanResult r;
  r.seconds = clock.Seconds();
  r.limited = CallLimitPassed();
  const taskplan::LazyResult best = taskplan::LazySearch(kinematic.get(), physics, {});
  if (!o.cache.empty()) physics->SaveCache(o.cache);
  const taskplan::TrainingResult& t = l.training;
  r.policy = o.policy;
  r.seed = o.seed;
  r.lazy = true;
  r.sequence = t.sequence;
  r.found = t.found && l.verified;
  if (r.found && best.proven) r.optimal = t.sequence.size() == best.sequence.size();
  if (!r.found) r.optimal = false;
  r.episodes = t.episodes;
  r.oracle_calls = t.oracle_calls;
  r.first_optimal_episode = best.proven ? t.FirstOptimalEpisode(static_cast<int>(best.sequence.size())) : -1;
  r.converged = t.converged;
  if (r.limited) r.stopped = t.stopped;
  r.tree_nodes = t.tree_nodes;
  r.final_epsilon = t.final_epsilon;
  r.qbar_final = t.qbar.empty() ? 0.0 : t.qbar.back();
  r.optimum = best.sequence;
  r.optimum_certificate = best.search.certificate;
  r.optimum_certificate.proven = best.proven;
  if (best.proven) r.optimum_certificate.assumptions.push_back(taskplan::kRelaxationAssumption);
  r.optimum_search_calls = best.search.oracle_calls;
  r.physics_calls = physics->computed_calls();
  r.kinematic_calls = kinematic->computed_calls();
  r.verifications = l.trainings;
  r.physics_refusals = RefusalsOf(l.refusals);
  Finish(problem, physics, &r);
  return r;
}

PlanResult PlanByTraining(const Problem& problem, const PlanOptions& o, taskplan::FeasibilityOracle* oracle) {
  const taskplan::QTreeOptions options = TrainingOptionsOf(o);
  Tell(o, "plan", Format("plan: policy %s, seed %llu, Ep_max %d, beta %g", o.policy.c_str(),
                          static_cast<unsigned long long>(o.seed), options.max_episodes, options.beta));
  const Stopwatch clock;
  auto show = [&](const taskplan::Progress& t) {
    Progress p;
    p.stage = "training";
    p.episode = t.episode;
    p.oracle_calls = t.oracle_calls;
    p.epsilon = t.epsilon;
    p.qbar = t.qbar;
    p.seconds = clock.Seconds();
    p.text = Format("  episode %5d  oracle calls %5d  eps %.4f  Qbar %10.3f  %.2f s", t.episode, t.oracle_calls,
                    t.epsilon, t.qbar, p.seconds);
    Tell(o, p);
  };
  if (o.lazy && problem.scene() != nullptr && !o.no_physics) return TrainLazily(problem, o, oracle, options, show);
  taskplan::QTree tree(oracle, options);
  const taskplan::TrainingResult t = tree.Train(show);
  taskplan::TreeDrawing d;
  d.max_depth = o.tree_depth;
  d.title = "Q-Tree of " + o.policy + " (seed " + std::to_string(o.seed) + ") on " + problem.source() + ": " +
            std::to_string(t.tree_nodes) + " nodes after " + std::to_string(t.episodes) +
            " episodes; Eq. 19's branch in green, refused edges in red";
  PlanResult r;
  // drawn when asked, or for the result when the call is within its limits (the drawing asks
  // the oracle again for the refusals' reasons: past a limit that would stop the call)
  if (!o.tree.empty() || !CallLimitPassed()) r.tree_dot = taskplan::QTreeDot(tree, oracle, d);
  if (!o.tree.empty()) WriteTreePicture(r.tree_dot, o.tree);
  r.seconds = clock.Seconds();
  r.limited = CallLimitPassed();  // a partial result: the tree as the limit left it
  // the certified optimum, for 1st* and the optimality flag: on the same oracle after training,
  // so that the training's call count stays its own and its answers are reused
  const taskplan::SearchResult best = Certified(oracle, o, true);
  CheckWithoutCache(problem, o, t.sequence);
  CheckWithoutCache(problem, o, best.sequence);
  if (!o.cache.empty()) oracle->SaveCache(o.cache);
  const bool proven = best.certificate.proven && best.found;
  r.policy = o.policy;
  r.seed = o.seed;
  r.sequence = t.sequence;
  r.found = t.found;
  r.optimal = OptimalFlag(t.found, t.sequence.size(), best);
  r.episodes = t.episodes;
  r.oracle_calls = t.oracle_calls;
  r.first_optimal_episode = proven ? t.FirstOptimalEpisode(static_cast<int>(best.sequence.size())) : -1;
  r.converged = t.converged;
  if (r.limited) r.stopped = t.stopped.empty() ? best.certificate.stopped : t.stopped;
  r.tree_nodes = t.tree_nodes;
  r.final_epsilon = t.final_epsilon;
  r.qbar_final = t.qbar.empty() ? 0.0 : t.qbar.back();
  r.optimum = best.sequence;
  r.optimum_certificate = best.certificate;
  r.optimum_search_calls = best.oracle_calls;
  Finish(problem, oracle, &r);
  return r;
}

}  // namespace

motion::Margins WorstHeldMargins(const taskplan::FeasibilityOracle& oracle) {
  if (const auto* physics = dynamic_cast<const PhysicsOracle*>(&oracle)) return physics->WorstHeldMargins();
  // another oracle answering with physics (Dask's): the margins its workers sent with their answers
  motion::Margins worst;
  const nlohmann::json extra = oracle.Extra();
  if (!extra.is_object() || !extra.contains("margins") || !extra["margins"].is_array()) return worst;
  for (const nlohmann::json& j : extra["margins"]) {
    taskplan::Sequence sequence;
    motion::Margins m;
    if (!oracle::MarginsFromJson(j, &sequence, &m) || !m.held) continue;
    worst = motion::WorseOf(worst, m);
  }
  return worst;
}

std::vector<PlanStep> StepsOf(PhysicsOracle* oracle, const taskplan::Sequence& sequence) {
  std::vector<PlanStep> steps;
  for (size_t k = 1; k <= sequence.size(); ++k) {
    std::string why;
    if (!oracle->ShowStateAfter(taskplan::Sequence(sequence.begin(), sequence.begin() + k), &why)) {
      throw InputError("the planned sequence does not replay in physics (" + why +
                       "); with --cache, the cache is stale or was edited: remove it");
    }
    const taskplan::Sequence prefix(sequence.begin(), sequence.begin() + k);
    PlanStep step;
    step.object = sequence[k - 1];
    if (const motion::Margins* m = oracle->MarginsOf(prefix)) {
      step.margins = MarginFiguresOf(*m);
      step.adjudicated = m->adjudicated;
    }
    for (const auto& [name, p] : motion::ObjectPositions(oracle->world(), oracle->scene())) {
      step.positions.push_back(
          {name, {Micro(p[0]), Micro(p[1]), Micro(p[2])}});
    }
    steps.push_back(std::move(step));
  }
  return steps;
}

// The plan before its moves are judged in perturbed worlds (`worlds`: with min_success, the
// candidate plans' moves are judged in them too).
PlanResult PlanUnjudged(const Problem& problem, const PlanOptions& options, const Worlds& worlds);

PlanResult Plan(const Problem& problem, const PlanOptions& options) {
  options.Validate();
  const Worlds worlds = PerturbedWorlds(problem, options);
  PlanResult r = PlanUnjudged(problem, options, worlds);
  JudgeInPerturbedWorlds(options, worlds, &r, options.oracle_threads);
  return r;
}


PlanResult PlanUnjudged(const Problem& problem, const PlanOptions& options, const Worlds& worlds) {
  CheckTreeOutput(options.tree);
  const Limits limits(options);
  std::shared_ptr<taskplan::FeasibilityOracle> oracle = OracleOf(problem, options);
  const SaveCacheOnUnwind keep(oracle.get(), options.cache);
  if (taskplan::ParsePolicy(options.policy) == taskplan::Policy::kSearch) {
    if (UsesLazyProof(problem, options)) {
      Tell(options, "plan", "plan: blocker-guided search on the kinematic layer, verified in physics");
      if (options.min_success > 0.0) {
        std::vector<taskplan::FeasibilityOracle*> each;
        for (const auto& w : worlds) each.push_back(w.second.get());
        taskplan::RobustGate gate(oracle.get(), each, options.min_success);
        return PlanLazily(problem, options, oracle.get(), &gate);
      }
      return PlanLazily(problem, options, oracle.get());
    }
    Tell(options, "plan", "plan: blocker-guided search");
    return PlanBySearch(problem, options, oracle.get());
  }
  return PlanByTraining(problem, options, oracle.get());
}

PlanResult PlanLazily(const Problem& problem, const PlanOptions& o, taskplan::FeasibilityOracle* physics,
                      taskplan::FeasibilityOracle* verifier,
                      const std::function<void(const taskplan::Sequence&, size_t)>& on_verified) {
  PlanOptions kinematic_options = o;
  kinematic_options.no_physics = true;
  const std::shared_ptr<taskplan::FeasibilityOracle> kinematic = problem.MakeOracle(kinematic_options);
  const Stopwatch clock;
  taskplan::LazyOptions lazy;
  lazy.search.lookahead = o.lookahead;
  lazy.search.count_optimal = o.count_optimal;
  lazy.on_verified = on_verified;
  const taskplan::LazyResult l = taskplan::LazySearch(kinematic.get(), verifier ? verifier : physics, lazy,
                                                      [&](const taskplan::SearchProgress& s) {
    Tell(o, SearchRound(s, clock.Seconds(), "kinematic calls"));
  });
  PlanResult r;
  r.tree_dot = DrawSearch(o, *kinematic, l.sequence,
                          "lazy search on " + problem.source() + ": " + std::to_string(l.search.oracle_calls) +
                              " kinematic questions, the plan (green) verified in physics; refusals in red");
  r.seconds = clock.Seconds();
  r.limited = CallLimitPassed();
  if (!o.cache.empty()) physics->SaveCache(o.cache);
  TakeSearch(l.search, o, &r);
  r.lazy = true;
  r.sequence = l.sequence;
  r.found = l.found;
  r.optimal = l.proven ? std::optional<bool>(true) : std::nullopt;
  r.certificate.proven = l.proven || (l.search.no_solution && l.search.certificate.proven);
  if (r.certificate.proven) {
    r.certificate.assumptions.push_back(taskplan::kRelaxationAssumption);
    if (verifier != nullptr) {
      r.certificate.assumptions.push_back(Format("every_move_holds_in_%g_of_the_%d_perturbed_worlds", o.min_success, o.robust));
    }
  } else {
    r.certificate.method.clear();
  }
  if (!l.stopped.empty()) r.certificate.stopped = l.stopped;
  r.physics_calls = l.expensive_calls;
  r.physics_audit_calls = l.audit_calls;
  r.kinematic_calls = l.cheap_calls;
  r.verifications = l.verifications;
  r.physics_refusals = RefusalsOf(l.refusals);
  for (const taskplan::LazyRefusal& x : l.contradictions) r.contradictions.push_back({x.prefix, x.object, "", {}});
  r.refused = RefusedOf(kinematic->Answered());
  for (const PlanResult::Refusal& x : r.physics_refusals) r.refused.push_back(x);
  if (r.no_solution) {
    std::vector<std::pair<taskplan::Question, taskplan::Answer>> answered = kinematic->Answered();
    for (const taskplan::LazyRefusal& x : l.refusals) answered.push_back({{x.prefix, x.object}, x.answer});
    r.explanation = taskplan::ExplainNoSolution(answered, kinematic->Obstacles(), kinematic->Target());
  }
  Tell(o, Progress::Done("lazy", r.seconds,
                         Format("  lazy: %d candidate plans verified in physics, %d physics calls (%d refused), %d audit, "
                                "%d kinematic calls, %.2f s",
                                l.verifications, l.expensive_calls, static_cast<int>(l.refusals.size()), l.audit_calls,
                                l.cheap_calls, r.seconds),
                         l.cheap_calls));
  Finish(problem, physics, &r);
  return r;
}

}  // namespace qtree::api
