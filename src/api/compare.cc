// The two layers of a scene asked the same questions (`scene analyze --compare`).
#include <nlohmann/json.hpp>

#include <memory>

#include "api/analyze.h"
#include "api/plan.h"
#include "api/plan_support.h"
#include "api/util.h"
#include "common/format.h"
#include "taskplan/compare.h"

namespace qtree::api {

using nlohmann::ordered_json;

LayerComparison CompareLayers(const Scene& scene, const PlanOptions& options) {
  PlanOptions o = options;
  o.count_optimal = false;
  o.Validate();
  const Limits limits(o);
  const Problem problem = Problem::OfScene(scene);
  o.no_physics = true;
  const std::shared_ptr<taskplan::FeasibilityOracle> kinematic = problem.MakeOracle(o);
  o.no_physics = false;
  const std::shared_ptr<taskplan::FeasibilityOracle> physics = OracleOf(problem, o);
  const SaveCacheOnUnwind keep(physics.get(), o.cache);
  const Stopwatch clock;
  double printed = -1.0;
  bool cheap_reported = false;
  const taskplan::Comparison c =
      taskplan::CompareOracles(kinematic.get(), physics.get(), kUnbounded, [&](const taskplan::CompareProgress& p) {
        if (o.quiet && !o.progress) return;
        const double t = clock.Seconds();
        const bool first_of_physics = p.cheap_done && !cheap_reported;
        if (!first_of_physics && t - printed < 1.0) return;  // at most a line a second
        printed = t;
        cheap_reported = cheap_reported || p.cheap_done;
        Progress e;
        e.stage = "compare";
        e.oracle_calls = p.questions;
        e.seconds = t;
        e.text = !p.cheap_done ? Format("  compare: kinematic analysis, %d questions  %.1f s", p.questions, t)
                               : Format("  compare: physics asked %d of %d questions, %d agree  %.1f s", p.compared,
                                        p.questions, p.agree, t);
        Tell(o, e);
      });
  if (!o.cache.empty()) physics->SaveCache(o.cache);
  LayerComparison r;
  r.source = scene.file();
  r.questions = c.questions;
  r.compared = c.compared;
  r.prefix_unreached = c.prefix_unreached;
  r.agree = c.agree;
  r.truncated = c.truncated;
  for (const taskplan::Disagreement& d : c.cheap_yes_expensive_no) {
    r.kinematic_yes_physics_no.push_back({d.prefix, d.object, d.cheap.reason, d.expensive.reason});
  }
  for (const taskplan::Disagreement& d : c.cheap_no_expensive_yes) {
    r.kinematic_no_physics_yes.push_back({d.prefix, d.object, d.cheap.reason, d.expensive.reason});
  }
  const double seconds = clock.Seconds();
  Tell(o, Progress::Done("compare", seconds,
                         Format("  compare: %d questions, %d asked of physics too, %.1f s", r.questions, r.compared, seconds),
                         r.questions));
  return r;
}

std::string LayerComparison::ToJson() const {
  auto cases = [](const std::vector<Case>& list) {
    ordered_json out = ordered_json::array();
    for (const Case& c : list) {
      out.push_back({{"after", c.prefix}, {"object", c.object}, {"kinematic", c.kinematic_reason.empty() ? "feasible" : c.kinematic_reason},
                     {"physics", c.physics_reason.empty() ? "feasible" : c.physics_reason}});
    }
    return out;
  };
  ordered_json j;
  j["source"] = source;
  j["questions"] = questions;
  j["compared"] = compared;
  j["prefix_unreached"] = prefix_unreached;
  j["agree"] = agree;
  j["disagreements"] = {{"kinematic_yes_physics_no", kinematic_yes_physics_no.size()},
                        {"kinematic_no_physics_yes", kinematic_no_physics_yes.size()}};
  j["relaxation_holds"] = relaxation_holds();
  j["kinematic_yes_physics_no"] = cases(kinematic_yes_physics_no);
  j["kinematic_no_physics_yes"] = cases(kinematic_no_physics_yes);
  j["truncated"] = truncated;
  return j.dump(2);
}

std::string LayerComparison::ToText() const {
  std::string t = Format("compared %d of %d questions in both layers (%d behind a prefix physics refused): %d agree\n",
                         compared, questions, prefix_unreached, agree);
  t += Format("  kinematic yes, physics no: %zu (harmless to the lazy proof)\n", kinematic_yes_physics_no.size());
  t += Format("  kinematic no, physics yes: %zu%s\n", kinematic_no_physics_yes.size(),
              relaxation_holds() ? "" : " (the lazy proof's assumption is broken on this scene)");
  for (const Case& c : kinematic_no_physics_yes) {
    t += "    " + c.object + " after " + (c.prefix.empty() ? std::string("nothing") : Joined(c.prefix, ", ")) +
         ": kinematic " + c.kinematic_reason + ", physics feasible\n";
  }
  return t;
}

}  // namespace qtree::api
