// Comparing two oracles over the same questions.
#include "taskplan/compare.h"

#include <algorithm>
#include <map>
#include <set>

#include "common/error.h"
#include "taskplan/exact_solver.h"

namespace qtree::taskplan {

namespace {

// Forwards to an oracle and keeps every question that reached it, in order.
class RecordingOracle : public FeasibilityOracle {
 public:
  explicit RecordingOracle(FeasibilityOracle* inner) : inner_(inner) {}
  std::vector<std::string> Obstacles() const override { return inner_->Obstacles(); }
  std::string Target() const override { return inner_->Target(); }
  std::string ContentHash() const override { return inner_->ContentHash(); }
  bool SetDependent() const override { return false; }  // enumerate: every prefix, in order
  std::vector<std::pair<Question, Answer>> asked;

 protected:
  Answer DoAsk(const Sequence& s, const std::string& o) override {
    Answer a = inner_->Ask(s, o);
    asked.push_back({{s, o}, a});
    return a;
  }
  std::vector<Answer> DoAskMany(const std::vector<Question>& q) override {
    std::vector<Answer> a = inner_->AskMany(q);
    for (size_t i = 0; i < q.size(); ++i) asked.push_back({q[i], a[i]});
    return a;
  }

 private:
  FeasibilityOracle* inner_;
};

}  // namespace

Comparison CompareOracles(FeasibilityOracle* cheap, FeasibilityOracle* expensive, int64_t limit,
                          const std::function<void(const CompareProgress&)>& progress) {
  if (cheap->Obstacles() != expensive->Obstacles() || cheap->Target() != expensive->Target()) {
    throw InputError("compare: the two oracles name different objects");
  }
  RecordingOracle recording(cheap);
  const ScenarioAnalysis x = AnalyzeExhaustive(&recording, limit, [&](const AnalysisProgress&) {
    if (progress) progress(CompareProgress{false, static_cast<int>(recording.asked.size()), 0, 0});
  });
  Comparison c;
  c.truncated = x.truncated;
  c.questions = static_cast<int>(recording.asked.size());
  auto report = [&] {
    if (progress) progress(CompareProgress{true, c.questions, c.compared, c.agree});
  };
  report();
  // by prefix length, then prefix: a prefix's own steps are answered before its questions
  std::map<Sequence, std::vector<size_t>> by_prefix;
  for (size_t i = 0; i < recording.asked.size(); ++i) by_prefix[recording.asked[i].first.relocated].push_back(i);
  std::vector<Sequence> prefixes;
  for (const auto& [p, _] : by_prefix) prefixes.push_back(p);
  std::stable_sort(prefixes.begin(), prefixes.end(),
                   [](const Sequence& a, const Sequence& b) { return a.size() < b.size(); });
  std::set<Sequence> reached = {{}};  // prefixes every step of which the expensive oracle executed
  for (const Sequence& p : prefixes) {
    const std::vector<size_t>& indices = by_prefix[p];
    if (reached.count(p) == 0) {
      c.prefix_unreached += static_cast<int>(indices.size());
      continue;
    }
    std::vector<Question> batch;
    for (size_t i : indices) batch.push_back(recording.asked[i].first);
    const std::vector<Answer> answers = expensive->AskMany(batch);
    for (size_t k = 0; k < indices.size(); ++k) {
      const auto& [q, mine] = recording.asked[indices[k]];
      const Answer& theirs = answers[k];
      ++c.compared;
      if (theirs.feasible) {
        Sequence next = p;
        next.push_back(q.object);
        reached.insert(next);
      }
      if (mine.feasible == theirs.feasible) {
        ++c.agree;
      } else {
        (mine.feasible ? c.cheap_yes_expensive_no : c.cheap_no_expensive_yes).push_back({p, q.object, mine, theirs});
      }
    }
    report();
  }
  return c;
}

}  // namespace qtree::taskplan
