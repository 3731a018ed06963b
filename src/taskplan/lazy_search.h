// The lazy planner: searches and proves on a cheap oracle (the kinematic layer), asks the
// expensive one (physics) only for the moves of the sequence it is about to return, and plans
// again with what physics refused.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "taskplan/blocker_search.h"
#include "taskplan/oracle.h"
#include "taskplan/qtree.h"

namespace qtree::taskplan {

// A move the expensive oracle refused although the cheap one allowed it.
struct LazyRefusal {
  Sequence prefix;
  std::string object;
  Answer answer;  // the expensive oracle's
};

// What the lazy planner found and what its proof rests on.
struct LazyResult {
  SearchResult search;     // the last search, on the cheap answers corrected by the refusals
  Sequence sequence;       // every move verified by the expensive oracle after exactly its prefix
  bool found = false;      // a verified sequence reaches the target
  bool proven = false;     // no feasible sequence is shorter (under `assumptions`)
  std::vector<std::string> assumptions;  // the search's, and that the cheap oracle relaxes the expensive one
  std::vector<LazyRefusal> refusals;     // met on the way, in order
  // Audit: the target asked of the expensive oracle after each shorter prefix of the sequence;
  // a feasible answer there contradicts the relaxation (the cheap oracle refused what the
  // expensive one allows) and the optimum is then not proven.
  std::vector<LazyRefusal> contradictions;  // (prefix, target, the expensive oracle's yes)
  int audit_calls = 0;     // distinct audit questions the expensive oracle computed
  int verifications = 0;   // sequences sent to the expensive oracle
  int cheap_calls = 0;     // distinct questions the cheap oracle computed
  int expensive_calls = 0; // distinct questions the expensive oracle computed
  std::string stopped;     // a budget that ended it early, or ""
};

// The assumption the lazy proof adds to the search's.
constexpr const char* kRelaxationAssumption = "physics_refuses_what_kinematics_refuses";

// Options: the search's, and the most sequences verified before giving up.
struct LazyOptions {
  SearchOptions search;
  int max_verifications = 64;
  bool audit = true;  // ask the target after every shorter prefix of the verified sequence
  // hears each candidate sequence each time one more of its moves is verified (the count)
  std::function<void(const Sequence&, size_t)> on_verified;
};

// Plans on `cheap` and verifies on `expensive` (both not owned; the same objects): each round
// the blocker-guided search runs on the cheap answers with the expensive oracle's refusals put
// in their place; its sequence is asked of the expensive oracle move by move; a refusal goes
// back as knowledge and the search runs again. The optimum is proven when the last search
// proved it on answers that allow at least what the expensive oracle allows, which holds when
// the cheap oracle refuses no move the expensive one would allow.
LazyResult LazySearch(FeasibilityOracle* cheap, FeasibilityOracle* expensive, const LazyOptions& options,
                      const std::function<void(const SearchProgress&)>& progress = {});

// A Q-Tree training explored on the cheap oracle, its final sequence executed by the expensive
// one move by move; a refusal goes back as that question's answer and the training runs again
// from scratch with the same seed.
struct LazyTraining {
  TrainingResult training;  // the last training, on the cheap answers corrected by the refusals
  bool verified = false;    // its sequence reaches the target and every move of it was executed
  std::vector<LazyRefusal> refusals;
  int trainings = 0;
  int cheap_calls = 0;      // distinct questions the cheap oracle computed
  int expensive_calls = 0;  // distinct questions the expensive oracle computed
};

LazyTraining LazyTrain(FeasibilityOracle* cheap, FeasibilityOracle* expensive, const QTreeOptions& options,
                       int max_trainings = 16, const std::function<void(const Progress&)>& progress = {});

}  // namespace qtree::taskplan
