// Plans executed again in perturbed worlds, after their proof or beside it.
#include "api/robust.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <optional>
#include <string>

#include "api/internal.h"
#include "api/plan_support.h"
#include "api/util.h"
#include "common/format.h"

namespace qtree::api {

using oracle::PhysicsOracle;

namespace {

// The worst of each margin: `worst` keeps, by name, the figure of least headroom.
void KeepWorst(const std::vector<MarginFigure>& figures, std::vector<MarginFigure>* worst) {
  for (const MarginFigure& f : figures) {
    auto it = std::find_if(worst->begin(), worst->end(), [&](const MarginFigure& w) { return w.name == f.name; });
    if (it == worst->end()) {
      worst->push_back(f);
    } else if (f.headroom < it->headroom) {
      *it = f;
    }
  }
}

// What refused a move in a perturbed world: its reason, whether it ran in physics, the margins
// past their limits.
std::string FailureOf(uint64_t seed, const taskplan::Answer& a, const std::vector<MarginFigure>* margins) {
  std::string text = Format("world %llu: %s", static_cast<unsigned long long>(seed), a.reason.c_str());
  text += margins != nullptr ? " (physics)" : " (before physics)";
  if (margins != nullptr) {
    for (const MarginFigure& f : *margins) {
      if (f.headroom < 0.0) text += Format(", %s %.3g against %.3g", f.name.c_str(), f.value, f.limit);
    }
  }
  return text;
}

// One perturbed world's execution of a plan: each move's answer and margins, up to the first
// refused.
struct WorldRun {
  std::vector<taskplan::Answer> answers;
  std::vector<std::optional<std::vector<MarginFigure>>> margins;  // absent: not run in physics
  double seconds = 0.0;
};

// The plan executed again, move after move, in one perturbed world until a move is refused.
WorldRun RunInWorld(const taskplan::Sequence& sequence, PhysicsOracle* world) {
  const Stopwatch clock;
  WorldRun run;
  taskplan::Sequence done;
  for (const std::string& object : sequence) {
    run.answers.push_back(world->AskMany({taskplan::Question{done, object}}).front());
    done.push_back(object);
    const motion::Margins* margins = world->MarginsOf(done);
    run.margins.push_back(margins != nullptr ? std::optional(MarginFiguresOf(*margins)) : std::nullopt);
    if (!run.answers.back().feasible) break;
  }
  run.seconds = clock.Seconds();
  return run;
}

}  // namespace

Worlds PerturbedWorlds(const Problem& problem, const PlanOptions& o) {
  Worlds worlds;
  const Scene* scene = problem.scene();
  if (o.robust == 0 || scene == nullptr || o.no_physics) return worlds;
  const motion::RelocationOptions relocation = MotionOptions(true, 0.0, o.adjudicate_band, o.reference_step);
  for (int j = 0; j < o.robust; ++j) {
    const uint64_t seed = o.world_seed + static_cast<uint64_t>(j);
    worlds.emplace_back(seed, std::make_shared<PhysicsOracle>(scene->Perturbed(seed).spec(), relocation, 1));
  }
  return worlds;
}

void JudgeInPerturbedWorlds(const PlanOptions& o, const Worlds& worlds, PlanResult* r, int threads) {
  if (worlds.empty() || !r->found || r->limited || r->steps.empty()) return;
  r->robust_worlds = static_cast<int>(worlds.size());
  r->world_seed = o.world_seed;
  std::vector<WorldRun> runs(worlds.size());
  std::vector<std::exception_ptr> errors(worlds.size());
  std::atomic<size_t> next{0};
  std::mutex told;
  auto work = [&] {
    for (size_t j = next++; j < worlds.size(); j = next++) {
      try {
        runs[j] = RunInWorld(r->sequence, worlds[j].second.get());
      } catch (...) {
        errors[j] = std::current_exception();
        continue;
      }
      const WorldRun& run = runs[j];
      const std::lock_guard<std::mutex> lock(told);
      Tell(o, "robust", Format("robust: world %zu/%zu (seed %llu): %s, %.1f s", j + 1, worlds.size(),
                               static_cast<unsigned long long>(worlds[j].first),
                               run.answers.back().feasible ? "every move held"
                                                           : ("refused " + r->sequence[run.answers.size() - 1]).c_str(),
                               run.seconds));
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min<int>(threads, static_cast<int>(worlds.size())); ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors) {
    if (e) std::rethrow_exception(e);
  }
  for (size_t j = 0; j < worlds.size(); ++j) {
    const WorldRun& run = runs[j];
    for (size_t i = 0; i < run.answers.size() && i < r->steps.size(); ++i) {
      PlanStep& step = r->steps[i];
      ++step.robust_worlds;
      if (run.margins[i]) KeepWorst(*run.margins[i], &step.robust_worst);
      if (run.answers[i].feasible) {
        ++step.robust_held;
      } else {
        step.robust_failures.push_back(FailureOf(worlds[j].first, run.answers[i], run.margins[i] ? &*run.margins[i] : nullptr));
      }
    }
    r->robust_plan_held += run.answers.size() == r->sequence.size() && run.answers.back().feasible;
  }
}


RobustAhead::RobustAhead(const Problem& problem, const PlanOptions& options)
    : options_(options), worlds_(PerturbedWorlds(problem, options)) {
  for (size_t j = 0; j < worlds_.size(); ++j) threads_.emplace_back([this, j] { Work(j); });
}

RobustAhead::~RobustAhead() { Stop(); }

void RobustAhead::Stop() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void RobustAhead::Offer(const taskplan::Sequence& candidate, size_t verified) {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    candidate_ = candidate;
    verified_ = std::min(verified, candidate.size());
  }
  changed_.notify_all();
}

void RobustAhead::Work(size_t world) {
  setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 10);
  taskplan::Sequence judging;  // the candidate this world judges, and how far it got
  size_t judged = 0;
  bool refused = false;
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || candidate_ != judging || (!refused && judged < verified_); });
    if (stop_) return;
    if (candidate_ != judging) {
      judging = candidate_;
      judged = 0;
      refused = false;
      continue;
    }
    const taskplan::Question q{taskplan::Sequence(judging.begin(), judging.begin() + static_cast<long>(judged)),
                               judging[judged]};
    lock.unlock();
    try {
      refused = !worlds_[world].second->AskMany({q}).front().feasible;
    } catch (...) {
      lock.lock();
      if (!failed_) failed_ = std::current_exception();
      return;
    }
    ++judged;
    lock.lock();
  }
}

void RobustAhead::Judge(PlanResult* r) {
  Stop();
  if (failed_) std::rethrow_exception(failed_);
  JudgeInPerturbedWorlds(options_, worlds_, r, options_.oracle_threads);
}

}  // namespace qtree::api
