// Moves judged in several worlds.
#include "taskplan/robust_gate.h"

#include <algorithm>
#include <cmath>

#include "common/error.h"
#include "common/format.h"

namespace qtree::taskplan {

RobustGate::RobustGate(FeasibilityOracle* nominal, std::vector<FeasibilityOracle*> worlds, double min_success)
    : nominal_(nominal), worlds_(std::move(worlds)), min_success_(min_success) {
  if (!(min_success >= 0.0 && min_success <= 1.0)) throw InputError("robust gate: min_success expected in [0, 1]");
  for (const FeasibilityOracle* w : worlds_) {
    if (w->Obstacles() != nominal->Obstacles() || w->Target() != nominal->Target()) {
      throw InputError("robust gate: a world names other objects than the nominal one");
    }
  }
}

std::string RobustGate::ContentHash() const {
  std::string h = Format("robust:%.17g:", min_success_) + nominal_->ContentHash();
  for (const FeasibilityOracle* w : worlds_) h += ":" + w->ContentHash();
  return h;
}

Answer RobustGate::DoAsk(const Sequence& relocated, const std::string& object) {
  return DoAskMany({Question{relocated, object}}).front();
}

std::vector<Answer> RobustGate::DoAskMany(const std::vector<Question>& questions) {
  std::vector<Answer> answers = nominal_->AskMany(questions);
  std::vector<Question> allowed;
  std::vector<size_t> where;
  for (size_t i = 0; i < questions.size(); ++i) {
    if (!answers[i].feasible) continue;
    allowed.push_back(questions[i]);
    where.push_back(i);
  }
  if (allowed.empty() || worlds_.empty()) return answers;
  // held among the worlds that reached the prefix (a world where a move before failed says
  // nothing of this one)
  std::vector<int> held(allowed.size(), 0), reached(allowed.size(), 0);
  for (FeasibilityOracle* w : worlds_) {
    const std::vector<Answer> there = w->AskMany(allowed);
    for (size_t k = 0; k < allowed.size(); ++k) {
      held[k] += there[k].feasible;
      reached[k] += there[k].feasible || there[k].reason != kPrefixInfeasible;
    }
  }
  const std::vector<std::string> obstacles = Obstacles();
  for (size_t k = 0; k < allowed.size(); ++k) {
    const int need = static_cast<int>(std::ceil(min_success_ * static_cast<double>(reached[k]) - 1e-9));
    if (reached[k] > 0 && held[k] >= need) continue;
    ++fragile_;
    Answer fragile;
    fragile.reason = kFragile;
    const Question& q = allowed[k];
    for (const std::string& o : obstacles) {
      if (o == q.object || std::find(q.relocated.begin(), q.relocated.end(), o) != q.relocated.end()) continue;
      fragile.blockers.push_back({o});
    }
    answers[where[k]] = fragile;
  }
  return answers;
}

}  // namespace qtree::taskplan
