// What a long call tells while it works: one event for each line the command line prints.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <utility>

namespace qtree::api {

// One progress event. The figures a stage does not have stay 0; `text` is the line as
// `qtree` prints it on stderr.
struct Progress {
  // "plan" (what is about to run), "training", "search", "lazy" (the lazy proof's physics),
  // "analyze", "compare", "bench", "calls" (the motion layer's wall times by outcome), "grip"
  std::string stage;
  bool done = false;               // the stage's last event
  int episode = 0;                 // training: episodes so far
  int oracle_calls = 0;            // questions computed so far (the kinematic layer's when lazy)
  double epsilon = 0.0;            // training: the policy's epsilon
  double qbar = 0.0;               // training: Qbar (Eq. 10)
  int round = 0;                   // search: batches of questions so far
  int lower_bound = 0;             // search: the optimum's proven lower bound, or the level searched
  bool breadth_first = false;      // search: lower_bound is a breadth-first level
  int64_t prefixes = 0;            // analyze: prefixes expanded
  int64_t feasible_sequences = 0;  // analyze: feasible sequences counted
  int best_level = 0;              // analyze: the shortest feasible sequence so far (0: none yet)
  double seconds = 0.0;            // since the stage began
  std::string text;                // the line printed

  // A stage's last event: its figures beyond these are set after.
  static Progress Done(std::string stage, double seconds, std::string text, int oracle_calls = 0) {
    Progress p;
    p.stage = std::move(stage);
    p.done = true;
    p.seconds = seconds;
    p.text = std::move(text);
    p.oracle_calls = oracle_calls;
    return p;
  }
};

// Hears a call's progress events, on the calling thread, in order.
using ProgressFn = std::function<void(const Progress&)>;

}  // namespace qtree::api
