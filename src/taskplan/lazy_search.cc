// The lazy planner.
#include "taskplan/lazy_search.h"

#include <map>
#include <memory>
#include <utility>

#include "common/error.h"

namespace qtree::taskplan {

namespace {

// The cheap oracle's answers with the expensive oracle's refusals in their place (a fresh one
// each round: its cache is its own, the cheap oracle's cache serves the rest).
class CorrectedOracle : public FeasibilityOracle {
 public:
  CorrectedOracle(FeasibilityOracle* cheap, const std::map<std::pair<Sequence, std::string>, Answer>* corrections)
      : cheap_(cheap), corrections_(corrections) {}
  std::vector<std::string> Obstacles() const override { return cheap_->Obstacles(); }
  std::string Target() const override { return cheap_->Target(); }
  std::string ContentHash() const override { return cheap_->ContentHash() + "+corrected"; }
  bool AssumptionsByConstruction() const override { return false; }

 protected:
  Answer DoAsk(const Sequence& relocated, const std::string& object) override {
    auto it = corrections_->find({relocated, object});
    return it != corrections_->end() ? it->second : cheap_->Ask(relocated, object);
  }
  std::vector<Answer> DoAskMany(const std::vector<Question>& questions) override {
    // the questions without a correction go to the cheap oracle as one batch
    std::vector<Answer> out(questions.size());
    std::vector<Question> rest;
    std::vector<size_t> where;
    for (size_t i = 0; i < questions.size(); ++i) {
      auto it = corrections_->find({questions[i].relocated, questions[i].object});
      if (it != corrections_->end()) {
        out[i] = it->second;
      } else {
        rest.push_back(questions[i]);
        where.push_back(i);
      }
    }
    const std::vector<Answer> answers = cheap_->AskMany(rest);
    for (size_t k = 0; k < where.size(); ++k) out[where[k]] = answers[k];
    return out;
  }

 private:
  FeasibilityOracle* cheap_;
  const std::map<std::pair<Sequence, std::string>, Answer>* corrections_;
};

}  // namespace

LazyResult LazySearch(FeasibilityOracle* cheap, FeasibilityOracle* expensive, const LazyOptions& options,
                      const std::function<void(const SearchProgress&)>& progress) {
  if (cheap->Obstacles() != expensive->Obstacles() || cheap->Target() != expensive->Target()) {
    throw InputError("lazy search: the two oracles name different objects");
  }
  const int cheap_before = cheap->computed_calls(), expensive_before = expensive->computed_calls();
  std::map<std::pair<Sequence, std::string>, Answer> corrections;
  LazyResult r;
  for (;;) {
    CorrectedOracle corrected(cheap, &corrections);
    r.search = BlockerSearch(&corrected, options.search, progress);
    if (!r.search.found || !r.search.certificate.stopped.empty()) break;
    if (r.verifications == options.max_verifications) {
      r.stopped = "verification budget (" + std::to_string(options.max_verifications) + ")";
      break;
    }
    // verify the sequence move by move, each after exactly its prefix
    ++r.verifications;
    bool verified = true;
    for (size_t k = 0; k < r.search.sequence.size(); ++k) {
      const Sequence prefix(r.search.sequence.begin(), r.search.sequence.begin() + k);
      const std::string& object = r.search.sequence[k];
      const Answer a = expensive->Ask(prefix, object);
      if (a.feasible) {
        if (options.on_verified) options.on_verified(r.search.sequence, k + 1);
        continue;
      }
      corrections[{prefix, object}] = a;
      r.refusals.push_back({prefix, object, a});
      verified = false;
      break;
    }
    if (verified) {
      r.sequence = r.search.sequence;
      r.found = true;
      break;
    }
  }
  r.expensive_calls = expensive->computed_calls() - expensive_before;
  // the audit: would the target have gone earlier in physics than the cheap layer said?
  if (r.found && options.audit) {
    // the questions are independent: one batch, which an oracle may answer in parallel
    std::vector<Question> audit;
    for (size_t k = 0; k + 1 < r.sequence.size(); ++k) {
      audit.push_back({Sequence(r.sequence.begin(), r.sequence.begin() + k), expensive->Target()});
    }
    const std::vector<Answer> answers = expensive->AskMany(audit);
    for (size_t k = 0; k < audit.size(); ++k) {
      if (answers[k].feasible) r.contradictions.push_back({audit[k].relocated, audit[k].object, answers[k]});
    }
    r.audit_calls = expensive->computed_calls() - expensive_before - r.expensive_calls;
  }
  r.proven = r.found && r.search.certificate.proven && r.contradictions.empty();
  if (r.proven) {
    r.assumptions = r.search.certificate.assumptions;
    r.assumptions.push_back(kRelaxationAssumption);
  }
  if (r.stopped.empty()) r.stopped = r.search.certificate.stopped;
  r.cheap_calls = cheap->computed_calls() - cheap_before;
  return r;
}

LazyTraining LazyTrain(FeasibilityOracle* cheap, FeasibilityOracle* expensive, const QTreeOptions& options,
                       int max_trainings, const std::function<void(const Progress&)>& progress) {
  if (cheap->Obstacles() != expensive->Obstacles() || cheap->Target() != expensive->Target()) {
    throw InputError("lazy training: the two oracles name different objects");
  }
  const int cheap_before = cheap->computed_calls(), expensive_before = expensive->computed_calls();
  std::map<std::pair<Sequence, std::string>, Answer> corrections;
  LazyTraining r;
  while (r.trainings < max_trainings) {
    CorrectedOracle corrected(cheap, &corrections);
    QTree tree(&corrected, options);
    r.training = tree.Train(progress);
    ++r.trainings;
    if (!r.training.found || !r.training.stopped.empty()) break;
    bool refused = false;
    for (size_t k = 0; k < r.training.sequence.size() && !refused; ++k) {
      const Sequence prefix(r.training.sequence.begin(), r.training.sequence.begin() + k);
      const Answer a = expensive->Ask(prefix, r.training.sequence[k]);
      if (a.feasible) continue;
      corrections[{prefix, r.training.sequence[k]}] = a;
      r.refusals.push_back({prefix, r.training.sequence[k], a});
      refused = true;
    }
    if (!refused) {
      r.verified = true;
      break;
    }
  }
  r.cheap_calls = cheap->computed_calls() - cheap_before;
  r.expensive_calls = expensive->computed_calls() - expensive_before;
  return r;
}

}  // namespace qtree::taskplan
