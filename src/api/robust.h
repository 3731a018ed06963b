// The plan executed again in perturbed worlds of its scene (PlanOptions::robust): each move's
// k / K, what refused it, its margins at their worst; and the same begun while the plan is
// still being verified (RobustAhead, the main job's).
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "api/options.h"
#include "api/plan_result.h"
#include "api/problem.h"
#include "oracle/physics_oracle.h"
#include "taskplan/oracle.h"

namespace qtree::api {

// The physics oracles of the perturbed worlds (PlanOptions::robust), their seeds.
using Worlds = std::vector<std::pair<uint64_t, std::shared_ptr<oracle::PhysicsOracle>>>;

// The worlds options.robust asks for (seeds world_seed, world_seed + 1, ...): none on a problem
// that is no scene, or without physics.
Worlds PerturbedWorlds(const Problem& problem, const PlanOptions& options);

// The plan executed again in each world (answers a world already gave are its cache's), up to
// `threads` worlds at once; the steps tell, world after world in seed order, how many reached
// each move and held it. The same answers whatever the threads.
void JudgeInPerturbedWorlds(const PlanOptions& options, const Worlds& worlds, PlanResult* r, int threads);

// The perturbed worlds judging each move of the candidate plan as soon as physics verified it,
// a thread a world at nice 10 (the verification keeps its core); Judge then asks them only what
// is left. A candidate that changes is judged from its first move (the prefixes it shares with
// the one before are the worlds' caches).
class RobustAhead {
 public:
  RobustAhead(const Problem& problem, const PlanOptions& options);  // options.robust worlds (0: none)
  ~RobustAhead();  // stops the threads after the move each is judging
  RobustAhead(const RobustAhead&) = delete;
  RobustAhead& operator=(const RobustAhead&) = delete;

  // The candidate plan, its first `verified` moves verified in physics.
  void Offer(const taskplan::Sequence& candidate, size_t verified);
  // Stops the threads, then judges r's plan in every world (JudgeInPerturbedWorlds, the
  // options' oracle_threads at once). Throws what a thread met.
  void Judge(PlanResult* r);

 private:
  void Work(size_t world);
  void Stop();

  PlanOptions options_;
  Worlds worlds_;
  std::mutex mutex_;
  std::condition_variable changed_;
  taskplan::Sequence candidate_;  // guarded by mutex_
  size_t verified_ = 0;
  bool stop_ = false;
  std::exception_ptr failed_;
  std::vector<std::thread> threads_;
};

}  // namespace qtree::api
