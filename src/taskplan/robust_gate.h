// One oracle judging each move in several worlds: a move the nominal oracle allows is asked of
// every perturbed world's oracle too, and refused as fragile when it holds in too few of them.
#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "taskplan/oracle.h"

namespace qtree::taskplan {

// The reason of a move the nominal world allows and too few perturbed worlds do.
inline constexpr const char* kFragile = "fragile";

// A question goes to `nominal`; its refusal is the answer. A move it allows goes to each oracle
// of `worlds` (the same objects, other physics) and is allowed when it holds in at least
// `min_success` of those that reached its prefix (a share, 0 .. 1; a world where a move before
// it failed says nothing of it); else (or when none reached it) it is refused as kFragile, its blockers every
// other object not yet relocated alone (what moving one of them changes, no answer foresees: the
// weakest sound claim). The oracles must outlive this one; their caches and counts are kept.
class RobustGate : public FeasibilityOracle {
 public:
  RobustGate(FeasibilityOracle* nominal, std::vector<FeasibilityOracle*> worlds, double min_success);

  std::vector<std::string> Obstacles() const override { return nominal_->Obstacles(); }
  std::string Target() const override { return nominal_->Target(); }
  std::string ContentHash() const override;

  // Moves the nominal oracle allowed and the gate refused as fragile.
  int fragile() const { return fragile_; }

 protected:
  Answer DoAsk(const Sequence& relocated, const std::string& object) override;
  std::vector<Answer> DoAskMany(const std::vector<Question>& questions) override;

 private:
  FeasibilityOracle* nominal_;
  std::vector<FeasibilityOracle*> worlds_;
  double min_success_;
  std::atomic<int> fragile_{0};
};

}  // namespace qtree::taskplan
