// Two oracles answering as one: the expensive one asked only what the cheap one allows.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "taskplan/oracle.h"

namespace qtree::taskplan {

// A question goes to `cheap` first; its refusal is the answer (reason and blockers), and only
// a move it allows goes to `expensive`, whose answer is then the answer. So the answers are the
// expensive oracle's wherever it refuses at least what the cheap one refuses (the relaxation
// the lazy proof assumes, which `CompareOracles` measures). A prefix the cheap oracle cannot
// reach is no refusal of the move: such a question goes to `expensive` as it is. Both oracles
// must outlive this one; their own caches and counts are kept.
class GatedOracle : public FeasibilityOracle {
 public:
  GatedOracle(FeasibilityOracle* cheap, FeasibilityOracle* expensive);

  std::vector<std::string> Obstacles() const override { return expensive_->Obstacles(); }
  std::string Target() const override { return expensive_->Target(); }
  std::string ContentHash() const override { return "gated:" + cheap_->ContentHash() + ":" + expensive_->ContentHash(); }

  // Questions answered by the cheap oracle's refusal, never asked of the expensive one.
  int cheap_refusals() const { return cheap_refusals_; }
  // Questions asked of the expensive oracle (through its cache).
  int expensive_asked() const { return expensive_asked_; }
  // Of them, questions behind a prefix the cheap oracle did not reach.
  int cheap_unreached() const { return cheap_unreached_; }

 protected:
  Answer DoAsk(const Sequence& relocated, const std::string& object) override;
  std::vector<Answer> DoAskMany(const std::vector<Question>& questions) override;

 private:
  FeasibilityOracle* cheap_;
  FeasibilityOracle* expensive_;
  std::atomic<int> cheap_refusals_{0}, expensive_asked_{0}, cheap_unreached_{0};
};

}  // namespace qtree::taskplan
