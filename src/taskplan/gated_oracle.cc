// The expensive oracle asked only what the cheap one allows.
#include "taskplan/gated_oracle.h"

#include "common/error.h"

namespace qtree::taskplan {

GatedOracle::GatedOracle(FeasibilityOracle* cheap, FeasibilityOracle* expensive)
    : cheap_(cheap), expensive_(expensive) {
  if (cheap->Obstacles() != expensive->Obstacles() || cheap->Target() != expensive->Target()) {
    throw InputError("gated oracle: the two oracles name different objects");
  }
}

Answer GatedOracle::DoAsk(const Sequence& relocated, const std::string& object) {
  return DoAskMany({Question{relocated, object}}).front();
}

std::vector<Answer> GatedOracle::DoAskMany(const std::vector<Question>& questions) {
  std::vector<Answer> answers = cheap_->AskMany(questions);
  std::vector<Question> passed;
  std::vector<size_t> where;
  for (size_t i = 0; i < questions.size(); ++i) {
    const bool unreached = !answers[i].feasible && answers[i].reason == kPrefixInfeasible;
    if (answers[i].feasible || unreached) {
      passed.push_back(questions[i]);
      where.push_back(i);
      if (unreached) ++cheap_unreached_;
    } else {
      ++cheap_refusals_;
    }
  }
  if (passed.empty()) return answers;
  expensive_asked_ += static_cast<int>(passed.size());
  const std::vector<Answer> expensive = expensive_->AskMany(passed);
  for (size_t k = 0; k < passed.size(); ++k) answers[where[k]] = expensive[k];
  return answers;
}

}  // namespace qtree::taskplan
