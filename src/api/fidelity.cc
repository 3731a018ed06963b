// The fidelity study: the same physics questions at a ladder of fidelities.
#include "api/fidelity.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>

#include <nlohmann/json.hpp>

#include "api/internal.h"
#include "api/plan_support.h"
#include "api/plan.h"
#include "api/problem.h"
#include "api/util.h"
#include "common/error.h"
#include "common/files.h"
#include "common/format.h"
#include "common/interrupt.h"
#include "oracle/physics_oracle.h"

namespace qtree::api {

namespace {

namespace fs = std::filesystem;
using nlohmann::ordered_json;

// A cache file of this process's own in the temporary folder, removed (with its lock) at the end.
class ScratchCache {
 public:
  ScratchCache() {
    static std::atomic<int> next{0};
    path_ = (fs::temp_directory_path() /
             ("qtree_fidelity_" + std::to_string(::getpid()) + "_" + std::to_string(next++) + ".json"))
                .string();
  }
  ~ScratchCache() {
    std::error_code ec;
    fs::remove(path_, ec);
    fs::remove(path_ + ".lock", ec);
  }
  ScratchCache(const ScratchCache&) = delete;
  ScratchCache& operator=(const ScratchCache&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The questions a cache file's physics oracle answered, shortest prefix first.
std::vector<taskplan::Question> QuestionsOf(const std::string& cache) {
  const nlohmann::json j = nlohmann::json::parse(ReadFile(cache));
  std::vector<taskplan::Question> out;
  for (const nlohmann::json& a : j.at("answers")) {
    out.push_back({a.at("sequence").get<std::vector<std::string>>(), a.at("object").get<std::string>()});
  }
  std::stable_sort(out.begin(), out.end(), [](const taskplan::Question& a, const taskplan::Question& b) {
    return a.relocated.size() < b.relocated.size();
  });
  return out;
}

// The scene with other physics.
scene::SceneSpec WithPhysics(const scene::SceneSpec& s, const scene::PhysicsSpec& physics) {
  scene::SceneSpec out = s;
  out.physics = physics;
  return out;
}

// One rung's answers and margins to `questions` (grouped by prefix length, so that each prefix
// is reached from the one before).
struct RungAnswers {
  std::vector<taskplan::Answer> answers;
  std::vector<std::vector<MarginFigure>> margins;
};
RungAnswers Ask(oracle::PhysicsOracle* oracle, const std::vector<taskplan::Question>& questions) {
  RungAnswers out;
  for (size_t begin = 0; begin < questions.size();) {
    size_t end = begin;
    while (end < questions.size() && questions[end].relocated.size() == questions[begin].relocated.size()) ++end;
    const std::vector<taskplan::Question> level(questions.begin() + static_cast<long>(begin),
                                                questions.begin() + static_cast<long>(end));
    for (taskplan::Answer& a : oracle->AskMany(level)) out.answers.push_back(std::move(a));
    begin = end;
  }
  for (const taskplan::Question& q : questions) {
    taskplan::Sequence asked = q.relocated;
    asked.push_back(q.object);
    const motion::Margins* m = oracle->MarginsOf(asked);
    out.margins.push_back(m != nullptr ? MarginFiguresOf(*m) : std::vector<MarginFigure>{});
  }
  return out;
}

// The trends of one question's margins over the rungs (`steps`: how many are step rungs).
std::vector<FidelityTrend> TrendsOf(const std::vector<RungAnswers>& rungs, size_t index, size_t steps) {
  std::map<std::string, FidelityTrend> by_name;
  std::vector<std::string> order;
  for (size_t k = 0; k < rungs.size(); ++k) {
    for (const MarginFigure& m : rungs[k].margins[index]) {
      auto [it, fresh] = by_name.try_emplace(m.name);
      if (fresh) {
        order.push_back(m.name);
        it->second.name = m.name;
        it->second.values.assign(rungs.size(), std::numeric_limits<double>::quiet_NaN());
        it->second.limit = m.limit;
        it->second.at_least = m.at_least;
      }
      it->second.values[k] = m.value;
    }
  }
  std::vector<FidelityTrend> out;
  for (const std::string& name : order) {
    FidelityTrend t = by_name.at(name);
    Extrapolate(&t, steps);
    out.push_back(std::move(t));
  }
  return out;
}

std::string StepText(double timestep) { return Format("%g ms", 1e3 * timestep); }

}  // namespace

void Extrapolate(FidelityTrend* t, size_t steps) {
  if (steps < 3) return;
  const double f1 = t->values[steps - 3], f2 = t->values[steps - 2], f3 = t->values[steps - 1];
  if (!std::isfinite(f1) || !std::isfinite(f2) || !std::isfinite(f3)) return;
  const double d1 = f1 - f2, d2 = f2 - f3;
  if (d1 == 0.0 || d2 == 0.0 || d1 * d2 < 0.0 || std::abs(d2) >= std::abs(d1)) return;
  t->monotone = true;
  t->order = std::log2(d1 / d2);
  // the error at h/4 is d2 / (2^p - 1) past f3, in the direction the values move
  t->extrapolated = f3 - d2 / (std::pow(2.0, t->order) - 1.0);
}

namespace {

// The questions the production fidelity's lazy analysis (or plan) asked of physics; its
// answers stay in `cache`.
std::vector<taskplan::Question> QuestionsAsked(const Scene& scene, const FidelityOptions& options,
                                               const std::string& cache) {
  PlanOptions production;
  production.cache = cache;
  production.quiet = true;
  production.oracle_threads = options.oracle_threads;
  production.adjudicate_band = options.adjudicate_band;
  production.reference_step = options.reference_step;
  production.progress = options.progress;  // the analysis's own events too, when heard
  Progress p;
  p.stage = "fidelity";
  p.text = Format("fidelity: the %s at the scene's physics (%s)", options.plan ? "plan" : "lazy analysis",
                  StepText(scene.spec().physics.timestep).c_str());
  Tell(options.progress, options.quiet, p);
  if (options.plan) {
    Plan(Problem::OfScene(scene), production);
  } else {
    Analyze(Problem::OfScene(scene), production);
  }
  std::vector<taskplan::Question> questions = QuestionsOf(cache);
  if (questions.empty()) throw InputError(scene.file() + ": no question was asked of physics: nothing to study");
  return questions;
}

// The ladder: the scene's step, halved down to `finest` (or `finest` alone after it, with
// `ends_only`), then the reference at the finest.
std::vector<scene::PhysicsSpec> Ladder(const scene::PhysicsSpec& production, double finest, bool ends_only) {
  std::vector<scene::PhysicsSpec> ladder;
  for (double h = production.timestep; h >= finest * (1.0 - 1e-9); h *= 0.5) {
    scene::PhysicsSpec rung = production;
    rung.timestep = h;
    if (ends_only && h != production.timestep) rung.timestep = finest;
    ladder.push_back(rung);
    if (ends_only && h != production.timestep) break;
  }
  ladder.push_back(production.AtReference(ladder.back().timestep));
  return ladder;
}

// One rung: its physics, its answers' count and largest slip, its time.
FidelityRung RungOf(const scene::PhysicsSpec& physics, const RungAnswers& answers, double seconds) {
  FidelityRung rung;
  rung.timestep = physics.timestep;
  rung.noslip_iterations = physics.noslip_iterations;
  rung.tolerance = physics.tolerance;
  rung.seconds = seconds;
  for (size_t i = 0; i < answers.answers.size(); ++i) {
    if (!answers.answers[i].feasible) continue;
    ++rung.feasible;
    for (const MarginFigure& m : answers.margins[i]) {
      if (m.name == "slip_mm") rung.max_slip_mm = std::max(rung.max_slip_mm, m.value);
    }
  }
  return rung;
}

// Each question's verdicts along the ladder against the reference (the last rung), counted
// into `r`'s rungs and flips.
void JudgeAlongTheLadder(const std::vector<taskplan::Question>& questions, const std::vector<RungAnswers>& answers,
                         size_t steps, FidelityResult* r) {
  const size_t reference = answers.size() - 1;
  for (size_t i = 0; i < questions.size(); ++i) {
    FidelityQuestion q;
    q.prefix = questions[i].relocated;
    q.object = questions[i].object;
    for (size_t k = 0; k < answers.size(); ++k) {
      q.feasible.push_back(answers[k].answers[i].feasible);
      q.reason.push_back(answers[k].answers[i].reason);
      if (q.feasible[k] != answers[reference].answers[i].feasible) ++r->rungs[k].differs;
    }
    const long held = std::count(q.feasible.begin(), q.feasible.end(), true);
    q.flips = held != 0 && held != static_cast<long>(answers.size());
    q.unadjudicated = q.feasible.front() != q.feasible.back();
    q.trends = TrendsOf(answers, i, steps);
    r->flips += q.flips;
    r->unadjudicated_flips += q.unadjudicated;
    r->questions.push_back(std::move(q));
  }
}

}  // namespace

FidelityResult StudyFidelity(const Scene& scene, const FidelityOptions& options) {
  options.Validate();
  const scene::SceneSpec& s = scene.spec();
  if (options.finest > s.physics.timestep) {
    throw InputError(Format("--finest: %g s is coarser than the scene's step (%g s)", options.finest, s.physics.timestep));
  }
  const ScratchCache cache;
  const Stopwatch clock;
  const std::vector<taskplan::Question> questions = QuestionsAsked(scene, options, cache.path());
  const std::vector<scene::PhysicsSpec> ladder = Ladder(s.physics, options.finest, options.ends_only);
  FidelityResult r;
  r.scene = scene.file();
  r.questions_from = options.plan ? "plan" : "analysis";
  std::vector<RungAnswers> answers;
  for (size_t k = 0; k < ladder.size(); ++k) {
    const Stopwatch rung_clock;
    // the production rung with the production's options (its cache's key), the finer ones plain
    motion::RelocationOptions relocation;
    relocation.adjudicate_band = k == 0 ? options.adjudicate_band : 0.0;
    relocation.reference_timestep = options.reference_step;
    oracle::PhysicsOracle oracle(WithPhysics(s, ladder[k]), relocation, options.oracle_threads);
    if (k == 0) oracle.LoadCache(cache.path());  // production: the answers the analysis computed
    answers.push_back(Ask(&oracle, questions));
    r.rungs.push_back(RungOf(ladder[k], answers.back(), rung_clock.Seconds()));
    Progress p;
    p.stage = "fidelity";
    p.round = static_cast<int>(k + 1);
    p.oracle_calls = static_cast<int>(questions.size());
    p.done = k + 1 == ladder.size();
    p.seconds = clock.Seconds();
    p.text = Format("fidelity: rung %zu/%zu, step %s%s: %zu questions, %d feasible, %.1f s (%.1f s in all)", k + 1,
                    ladder.size(), StepText(ladder[k].timestep).c_str(), k + 1 == ladder.size() ? " (reference)" : "",
                    questions.size(), r.rungs.back().feasible, r.rungs.back().seconds, p.seconds);
    Tell(options.progress, options.quiet, p);
  }
  JudgeAlongTheLadder(questions, answers, ladder.size() - 1, &r);
  return r;
}

std::string FidelityResult::ToJson() const {
  ordered_json j;
  j["scene"] = scene;
  j["questions_from"] = questions_from;
  j["questions"] = questions.size();
  j["flips"] = flips;
  j["unadjudicated_flips"] = unadjudicated_flips;
  j["rungs"] = ordered_json::array();
  for (const FidelityRung& g : rungs) {
    j["rungs"].push_back({{"timestep", g.timestep}, {"noslip_iterations", g.noslip_iterations},
                          {"tolerance", g.tolerance}, {"feasible", g.feasible}, {"differs_from_reference", g.differs},
                          {"max_slip_mm", g.max_slip_mm}});
  }
  j["answers"] = ordered_json::array();
  for (const FidelityQuestion& q : questions) {
    ordered_json a = {{"prefix", q.prefix}, {"object", q.object}, {"feasible", q.feasible}, {"reason", q.reason},
                      {"flips", q.flips}};
    ordered_json trends = ordered_json::object();
    for (const FidelityTrend& t : q.trends) {
      ordered_json values = ordered_json::array();
      for (double v : t.values) values.push_back(std::isfinite(v) ? ordered_json(v) : ordered_json(nullptr));
      ordered_json one = {{"values", values}, {t.at_least ? "at_least" : "limit", t.limit}};
      if (t.monotone) {
        one["order"] = std::round(t.order * 1e3) / 1e3;
        one["extrapolated"] = std::round(t.extrapolated * 1e3) / 1e3;
      }
      trends[t.name] = std::move(one);
    }
    a["margins"] = std::move(trends);
    j["answers"].push_back(std::move(a));
  }
  return j.dump(2);
}

std::string FidelityResult::ToText() const {
  std::string t = Format("fidelity of %s: %zu physics questions of the %s\n", scene.c_str(), questions.size(),
                         questions_from == "plan" ? "plan" : "lazy analysis");
  t += "  rung  step      no-slip  tolerance  feasible  max slip [mm]  differ from the reference\n";
  for (size_t k = 0; k < rungs.size(); ++k) {
    const FidelityRung& g = rungs[k];
    t += Format("  %-4zu  %-8s  %7d  %9.0e  %8d  %13.2f  %d%s\n", k + 1, StepText(g.timestep).c_str(),
                g.noslip_iterations, g.tolerance, g.feasible, g.max_slip_mm, g.differs,
                k == 0 ? "  (production)" : k + 1 == rungs.size() ? "  (reference)" : "");
  }
  t += Format("flips along the ladder: %d; production answers otherwise than the reference: %d\n", flips,
              unadjudicated_flips);
  for (const FidelityQuestion& q : questions) {
    if (!q.flips) continue;
    std::string verdicts;
    for (size_t k = 0; k < q.feasible.size(); ++k) {
      verdicts += (k ? ", " : "") + (q.feasible[k] ? std::string("feasible") : q.reason[k]);
    }
    t += "  " + q.object + (q.prefix.empty() ? "" : " after " + Joined(q.prefix, ", ")) + ": " + verdicts + "\n";
    for (const FidelityTrend& m : q.trends) {
      if (m.name != "slip_mm" && m.name != "hand_turn_deg" && m.name != "place_error_mm" &&
          m.name != "others_moved_mm" && m.name != "placed_tilt_deg") {
        continue;
      }
      std::string values;
      for (double v : m.values) values += (values.empty() ? "" : " / ") + (std::isfinite(v) ? Format("%.2f", v) : "-");
      t += "      " + m.name + " " + values + Format(" (limit %g", m.limit);
      if (m.monotone) t += Format("; order %.2f, extrapolated %.2f", m.order, m.extrapolated);
      t += ")\n";
    }
  }
  return t;
}

}  // namespace qtree::api
